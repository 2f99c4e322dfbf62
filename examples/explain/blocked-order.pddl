;; An ordered task the human blocks early: b0 must reach l0 before b1 is ever on l7.
;; l7 holds b2, so the human needs two moves (b2 away, then b1 onto l7): it can do that
;; while the robot carries b0, so a human with 2 interventions wins, one with 1 does not.
(define (problem blocked-order) (:domain franka-hri)
  (:objects l0 l1 - box_loc
            l6 l7 l8 - hbox_loc
            b0 b1 b2 - box)
  (:init (ready l0) (on b0 else) (on b1 l8) (on b2 l7)))
