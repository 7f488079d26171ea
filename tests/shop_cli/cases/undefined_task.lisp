; expect: 7:16 undefined task (FLY KIWI)
(defdomain small
  ((:operator (!pickup ?a) () () ((have ?a)))
   (:method (get ?a) () ((!pickup ?a)))))

(defproblem p small ()
  ((get banjo) (fly kiwi)))
