; expect: 3:4 malformed operator
(defdomain bad-op
  ((:operator (!pickup ?a) ())
   (:method (get ?a) () ((!pickup ?a)))))

(defproblem p bad-op () ((get kiwi)))
