;;; franka-hri-aria — the ARIA LAB physical demo's rules (IROS'23 Fig. 1/4), as the
;;; reference's demo branch ran them (REFERENCE-SEMANTICS.md §9.12). Same turn model and
;;; rules as franka-hri.pddl (reactive; see that file for the derivation of every
;;; precondition), with two changes:
;;;
;;;  1. The human only moves boxes "to its left": human-move ?b ?l1 ?l2 needs
;;;     (name-before ?l2 ?l1), i.e. the destination's NAME sorts before the source's name
;;;     as a string (the demo compared location names as strings: l8->l7, l8->l6, l7->l6;
;;;     note "l10" < "l6"). PDDL cannot compare names, so the static predicate
;;;     name-before is listed by the scenario (`"facts"`, or `--fact 'name-before(l6,l7)'`),
;;;     one atom per ordered pair of human-region locations; examples/aria-lab lists them
;;;     and a test checks they are exactly the string order.
;;;  2. Actions from else into the robot region cost 1 (the demo's else_to_robot_factor):
;;;     transit ?b else ?l2 and transfer ?b else ?l2 with ?l2 in the robot region cost 1,
;;;     not the weighting factor f. Every other cost is as in franka-hri.pddl (§3, §9.6).
;;;
;;; Use it for the demo only; the benchmarks use master semantics (franka-hri.pddl).

;;; quasar-also-named: dynamic_franka_box_world
;;;   (the reference's names for this domain: its problem files, used unchanged, name them;
;;;   quasar then raises no name-mismatch warning. A comment, so other planners ignore it.)

(define (domain franka-hri-aria)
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
    (top ?l - location)            ; arch experiments only (static)
    (name-before ?a ?b - location)) ; ?a's name sorts before ?b's (static, from the scenario)

  (:functions (total-cost) - number
              (weight) - number)

  ;; Robot moves from where it is to box ?b, wherever ?b is. Cost: as franka-hri.pddl (the
  ;; box's location ?l2 decides; a box at else is priced by the robot's source ?l1), except
  ;; that a transit from else into the robot region costs 1 (change 2 above).
  (:action transit
    :parameters (?b - box ?l1 - general_loc ?l2 - general_loc)
    :precondition (and (ready ?l1) (on ?b ?l2))
    :effect (and (to-obj ?b) (not (ready ?l1))
                 (when (or (and (box_loc ?l2) (not (hbox_loc ?l2)) (not (= ?l1 else)))
                           (and (= ?l2 else) (box_loc ?l1) (not (hbox_loc ?l1))))
                       (increase (total-cost) (weight)))
                 (when (not (or (and (box_loc ?l2) (not (hbox_loc ?l2)) (not (= ?l1 else)))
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
  ;; Cost: by the destination ?l2, except 1 from else into the robot region (change 2).
  (:action transfer
    :parameters (?b - box ?l1 - general_loc ?l2 - box_loc)
    :precondition (and (holding ?l1) (on ?b ee) (not (= ?l1 ?l2))
                       (forall (?x - box) (not (on ?x ?l2))))
    :effect (and (holding ?l2) (not (holding ?l1))
                 (when (and (not (hbox_loc ?l2)) (not (= ?l1 else)))
                       (increase (total-cost) (weight)))
                 (when (or (hbox_loc ?l2) (= ?l1 else)) (increase (total-cost) 1))))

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

  ;; The human moves a box within the human region, only to its left (change 1); the other
  ;; preconditions and the effect are franka-hri.pddl's (see there for the rule each encodes).
  (:action human-move
    :parameters (?b - box ?l1 - hbox_loc ?l2 - hbox_loc)
    :precondition (and (on ?b ?l1) (not (= ?l1 ?l2)) (name-before ?l2 ?l1)
                       (forall (?x - box) (not (on ?x ?l2)))
                       (not (top ?l2))
                       (imply (support ?l1)
                              (forall (?x - box ?t - location)
                                      (imply (top ?t) (not (on ?x ?t))))))
    :effect (and (on ?b ?l2) (not (on ?b ?l1))
                 (when (to-obj ?b) (and (not (to-obj ?b)) (ready ?l1)))))
)
