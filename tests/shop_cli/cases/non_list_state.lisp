; expect: 6:17 expected an atom (predicate args...) in the initial state
(defdomain small
  ((:operator (!pickup ?a) () () ((have ?a)))))

(defproblem p small
  ((have banjo) kiwi)
  ((!pickup kiwi)))
