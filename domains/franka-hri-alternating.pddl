;;; franka-hri-alternating — the reference's BOUNDED human games (REFERENCE-SEMANTICS.md
;;; §2.6), for quasar's ALTERNATING turn model with a human bound K (`--turns alternating
;;; --human-bound 3`, the reference's HUMAN_INT_BND):
;;;
;;;   from (s, k) the robot's action is executed (k unchanged), or, while k > 0, the human
;;;   intervenes instead with one human action whose precondition holds in s, applied to s
;;;   (k - 1).
;;;
;;; Identical to franka-hri.pddl (see there for the robot actions, costs and parameters)
;;; except for human-move: there is no robot action in the human's step, so the
;;; reactive file's "checked in t" tricks do not apply. Instead:
;;;  (not (to-obj ?b))   §2.6: rule 2.3.2 in its to-obj part — the box the robot is heading
;;;                      to is protected (in the reactive file this came from checking
;;;                      (on ?b ?l1) after the robot's grasp; here the robot does not act);
;;;  no conditional effect: with the box protected the robot can never be left heading to
;;;                      an empty spot;
;;;  rule 2.3.4 only in s (there is no release in this step).
;;; Reproduces the bounded tests' edge counts: 2113 (problem.pddl), 28701 (problem_arch.pddl
;;; with --fact support(l0) --fact support(l1) --fact top(l2)).

;;; quasar-also-named: bounded_dynamic_franka_box_world
;;;   (the reference's names for this domain: its problem files, used unchanged, name them;
;;;   quasar then raises no name-mismatch warning. A comment, so other planners ignore it.)

(define (domain franka-hri-alternating)
  (:requirements :strips :typing :negative-preconditions :equality
                 :universal-preconditions :disjunctive-preconditions
                 :conditional-effects :action-costs)

  (:types
    box location - object
    general_loc ee_loc - location
    box_loc - general_loc
    hbox_loc - box_loc)            ; human-region locations are also box locations

  ;; else: the robot's home pose and a place where boxes may start; ee: the end effector.
  (:constants else - general_loc ee - ee_loc)

  (:predicates
    (holding ?l - general_loc)     ; gripper holds a box (which one: on ?b ee), robot at ?l
    (ready ?l - general_loc)       ; gripper empty, robot at ?l
    (to-obj ?b - box)              ; gripper empty, robot at box ?b, about to grasp it
    (on ?b - box ?l - location)
    (support ?l - location)        ; arch experiments only (static)
    (top ?l - location))           ; arch experiments only (static)

  (:functions (total-cost) - number
              (weight) - number)

  ;; Robot moves from where it is to box ?b, wherever ?b is (also at else; also ?l1 = ?l2,
  ;; right after releasing ?b at ?l1). Cost (§3): the box's location ?l2 decides; a box at
  ;; else is priced by the robot's source ?l1 (§9.6 quirk), and transit ?b else else costs 1.
  (:action transit
    :parameters (?b - box ?l1 - general_loc ?l2 - general_loc)
    :precondition (and (ready ?l1) (on ?b ?l2))
    :effect (and (to-obj ?b) (not (ready ?l1))
                 (when (or (and (box_loc ?l2) (not (hbox_loc ?l2)))
                           (and (= ?l2 else) (box_loc ?l1) (not (hbox_loc ?l1))))
                       (increase (total-cost) (weight)))
                 (when (not (or (and (box_loc ?l2) (not (hbox_loc ?l2)))
                                (and (= ?l2 else) (box_loc ?l1) (not (hbox_loc ?l1)))))
                       (increase (total-cost) 1))))

  ;; Cost: f in the robot region, 1 in the human region and at else (§3: grasp b else -> 1).
  (:action grasp
    :parameters (?b - box ?l - general_loc)
    :precondition (and (to-obj ?b) (on ?b ?l))
    :effect (and (holding ?l) (on ?b ee) (not (to-obj ?b)) (not (on ?b ?l))
                 (when (and (box_loc ?l) (not (hbox_loc ?l))) (increase (total-cost) (weight)))
                 (when (not (and (box_loc ?l) (not (hbox_loc ?l)))) (increase (total-cost) 1))))

  ;; Carry the held box to ?l2.
  ;;  (not (= ?l1 ?l2))  — the reference's grounding drops the no-op transfer b l l (§1.2).
  ;;  destination free   — §2.2: a transfer's destination must not hold another box.
  ;; Cost: by the destination ?l2.
  (:action transfer
    :parameters (?b - box ?l1 - general_loc ?l2 - box_loc)
    :precondition (and (holding ?l1) (on ?b ee) (not (= ?l1 ?l2))
                       (forall (?x - box) (not (on ?x ?l2))))
    :effect (and (holding ?l2) (not (holding ?l1))
                 (when (not (hbox_loc ?l2)) (increase (total-cost) (weight)))
                 (when (hbox_loc ?l2) (increase (total-cost) 1))))

  ;; Put the held box down where the robot is; the robot is then ready there.
  ;;  destination free   — §2.2: a release's location must not hold another box.
  ;; Cost: by the location.
  (:action release
    :parameters (?b - box ?l - box_loc)
    :precondition (and (holding ?l) (on ?b ee)
                       (forall (?x - box) (not (on ?x ?l))))
    :effect (and (ready ?l) (on ?b ?l) (not (holding ?l)) (not (on ?b ee))
                 (when (not (hbox_loc ?l)) (increase (total-cost) (weight)))
                 (when (hbox_loc ?l) (increase (total-cost) 1))))

  ;; The human moves a box within the human region, instead of the robot's action.
  ;;  (on ?b ?l1)         rule 2.3.1: only a box lying in the human region.
  ;;  (not (to-obj ?b))   rule 2.3.2 (to-obj part): not the box the robot is heading to.
  ;;  (not (= ?l1 ?l2))   the reference drops the no-op human-move b l l (§1.2).
  ;;  destination free    rule 2.3.3.
  ;;  (not (top ?l2)), support clause: rule 2.3.4 (in s; no robot release in this step).
  (:action human-move
    :parameters (?b - box ?l1 - hbox_loc ?l2 - hbox_loc)
    :precondition (and (on ?b ?l1) (not (to-obj ?b)) (not (= ?l1 ?l2))
                       (forall (?x - box) (not (on ?x ?l2)))
                       (not (top ?l2))
                       (imply (support ?l1)
                              (forall (?x - box ?t - location)
                                      (imply (top ?t) (not (on ?x ?t))))))
    :effect (and (on ?b ?l2) (not (on ?b ?l1))))
)
