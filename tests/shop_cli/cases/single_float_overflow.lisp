; expect: 2:40 floating-point number 1E400 is too large for a SINGLE-FLOAT
(defdomain d ((:operator (!a) () () () 1e400)))
(defproblem p d () ((!a)))
