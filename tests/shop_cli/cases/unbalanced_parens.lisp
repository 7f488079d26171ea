; expect: 3:1 expected
; A defdomain whose closing parenthesis is missing.
(defdomain broken
  ((:operator (!pickup ?a) () () ((have ?a)))
   (:method (get ?a) () ((!pickup ?a))))

(defproblem p broken () ((get kiwi)))
