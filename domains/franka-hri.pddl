;;; franka-hri — the IROS'23 robot-vs-human manipulation game (Muvvala & Lahijanian),
;;; written for quasar's REACTIVE turn model (the default):
;;;
;;;   at state s the robot applies one applicable robot action (s -> t); the human then
;;;   passes or applies one human action whose precondition holds in s AND in t, with its
;;;   effects applied to t (conditional-effect conditions read t).
;;;
;;; On the reference's unmodified problem files (shared/reference/pddl/*, which name the
;;; domain dynamic_franka_box_world, a name this file declares below) this reproduces the reference game
;;; exactly: the same reachable states, the same edges (REFERENCE-SEMANTICS.md §2.1 ecount)
;;; and the same costs (§3). The comments below say which reference rule each precondition
;;; reproduces; "rule 2.3.k" = REFERENCE-SEMANTICS.md §2.3 rule k.
;;;
;;; Parameters (static, set from outside, never in the problem files):
;;;   (weight)       the weighting factor f of §3: robot actions in the robot region cost f,
;;;                  those in the human region 1. `quasar --weight F` sets it (default 3);
;;;                  `--weight 1` gives the plain games' cost 1 for every robot action.
;;;   (support ?l)   the arch experiments' support locations  (§2.3 rule 4; SUP_LOC) and
;;;   (top ?l)       top locations (TOP_LOC). The problem files do not declare them; give
;;;                  them with `quasar --fact 'support(l0)' --fact 'top(l2)' …` (added to
;;;                  the problem's :init). Without such facts rule 4 is vacuous and compiles
;;;                  away (static predicates with no true atom).
;;;
;;; The reference's own domain (pyperplan, STRIPS + typing) has the same types, constants,
;;; predicates and actions; the extra preconditions here encode the rules its game builder
;;; applies in Python (§2.2, §2.3), and the costs encode its cost function (§3, with the
;;; `else` quirks of §9.6).
;;;
;;; Which actions are the human's: every action whose name starts with "human".
;;; For the bounded (alternating) games use franka-hri-alternating.pddl.

;;; quasar-also-named: dynamic_franka_box_world dynamic_regret_franka_box_world
;;;   (the reference's names for this domain: its problem files, used unchanged, name them;
;;;   quasar then raises no name-mismatch warning. A comment, so other planners ignore it.)

(define (domain franka-hri)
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

  ;; The human moves a box within the human region. Checked in s (before the robot's
  ;; action) and in t (after it):
  ;;  (on ?b ?l1)         in s: rule 2.3.1 (only a box lying in the human region now; never
  ;;                      the held box, nor one in the robot region or at else);
  ;;                      in t: the box the robot is grasping in this step is at ee in t, so
  ;;                      it cannot be moved — rule 2.3.2, first part (when s is to-obj ?b the
  ;;                      robot's only actions are grasps of ?b).
  ;;  (not (= ?l1 ?l2))   the reference drops the no-op human-move b l l (§1.2).
  ;;  destination free    in s: rule 2.3.3 (occupancy before the robot's move: a spot being
  ;;                      vacated by a grasp is still taken); in t: the spot the robot releases
  ;;                      onto in this step is taken in t — rule 2.3.2, second part.
  ;;  (not (top ?l2))     rule 2.3.4: nothing is put onto a top location by the human.
  ;;  support clause      rule 2.3.4: a box on a support location may be taken only while no
  ;;                      box is on a top location — in s (no other box on top now) and in t
  ;;                      (the robot is not releasing onto a top location in this step).
  ;; Effect: the move; and if the robot is heading to this box (to-obj in t: its action was
  ;; a transit to ?b at ?l1), it arrives at the empty spot and is ready there — the §2.3
  ;; special case. Human actions cost nothing (§3).
  (:action human-move
    :parameters (?b - box ?l1 - hbox_loc ?l2 - hbox_loc)
    :precondition (and (on ?b ?l1) (not (= ?l1 ?l2))
                       (forall (?x - box) (not (on ?x ?l2)))
                       (not (top ?l2))
                       (imply (support ?l1)
                              (forall (?x - box ?t - location)
                                      (imply (top ?t) (not (on ?x ?t))))))
    :effect (and (on ?b ?l2) (not (on ?b ?l1))
                 (when (to-obj ?b) (and (not (to-obj ?b)) (ready ?l1)))))
)
