; expect: 4:29 unbound variable ?B in the add list of operator !PICKUP
(defdomain leaky
  ((:operator (!pickup ?a) ()
              () ((have ?a) (holding ?b)))
   (:method (get ?a) () ((!pickup ?a)))))

(defproblem p leaky () ((get kiwi)))
