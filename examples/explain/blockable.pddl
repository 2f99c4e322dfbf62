;; A task with one blockable conjunct: "b0 on l0" alone is easy, "b1 never on l7" is not
;; (b1 sits on l6 and the human moves it at once).
(define (problem blockable) (:domain franka-hri)
  (:objects l0 l1 - box_loc
            l6 l7 - hbox_loc
            b0 b1 - box)
  (:init (ready l0) (on b0 else) (on b1 l6)))
