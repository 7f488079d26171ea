; expect: 3:29 FORMAT: expected digits after '+' at index 1 of "~+,+D"
(defdomain d ((:operator (!a) () () ())
  (:method (m) ((assign ?x (format nil "~+,+D" 1))) ((!a)))))
(defproblem p d () ((m)))
