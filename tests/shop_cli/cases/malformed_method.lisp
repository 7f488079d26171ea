; expect: 4:20 expected the head of a method
(defdomain bad-method
  ((:operator (!pickup ?a) () () ((have ?a)))
   (:method get-it nonsense () ((!pickup ?a)))))

(defproblem p bad-method () ((get kiwi)))
