;; A task the unbounded human wins by a loop: b0 sits in the human region and the human
;; moves it away each time the robot reaches for it. Any finite number of interventions
;; runs out, so every bound K is winnable.
(define (problem loop) (:domain franka-hri)
  (:objects l0 l1 - box_loc
            l6 l7 - hbox_loc
            b0 b1 - box)
  (:init (ready l0) (on b0 l6) (on b1 else)))
