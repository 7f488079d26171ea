; expect: 5:4 unknown domain item keyword :OPERATR
(defdomain typo
  ((:operator (!pickup ?a) () () ((have ?a)))
   (:method (get ?a) () ((!pickup ?a)))
   (:operatr (!drop ?a) ((have ?a)) ((have ?a)) ())))

(defproblem p typo () ((get kiwi)))
