;; A kitchen: the robot shelves three of five items; the human, who shares the whole
;; kitchen with it, may take an item back (move it between any two free places) twice.
;; Every place holds one item; `else` (the rest of the room) holds any number.
(define (problem kitchen) (:domain franka-hri)
  (:objects
    shelf0 shelf1 shelf2 shelf3 shelf4 - hbox_loc
    counter floor - hbox_loc
    cup plate bowl pan jar - box)
  (:init
    (ready else)
    (on cup counter)
    (on plate floor)
    (on bowl shelf3)
    (on pan shelf4)
    (on jar else)))
