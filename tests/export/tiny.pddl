; The smallest manipulation world with a human: one box, one robot-only location, two
; shared locations. Used for the golden PRISM-games model (tests/export/tiny.prism, which
; quasar wrote; see README.md for how it is re-derived).
(define (problem tiny) (:domain dynamic_franka_box_world)
  (:objects l0 - box_loc l6 l7 - hbox_loc b0 - box)
  (:init (ready l0) (on b0 l6))
  (:goal (on b0 l0)))
