; expect: 2:40 floating-point number 1D400 is too large for a DOUBLE-FLOAT
(defdomain d ((:operator (!a) () () () 1d400)))
(defproblem p d () ((!a)))
