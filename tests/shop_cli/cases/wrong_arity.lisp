; expect: 8:4 wrong number of arguments for task (SWAP BANJO)
(defdomain swapper
  ((:operator (!pickup ?a) () () ((have ?a)))
   (:operator (!drop ?a) ((have ?a)) ((have ?a)) ())
   (:method (swap ?x ?y) ((have ?x)) ((!drop ?x) (!pickup ?y)))))

(defproblem p swapper ((have banjo))
  ((swap banjo)))
