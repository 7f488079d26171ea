; expect: 2:15 the cost of operator !A is "x", not a number
(defdomain d ((:operator (!a) () () () "x")))
(defproblem p d () ((!a)))
