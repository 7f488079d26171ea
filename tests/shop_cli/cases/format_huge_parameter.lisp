; expect: 3:29 FORMAT: parameter 99999999999999999999 at index 1 of "~99999999999999999999A" exceeds 1000000
(defdomain d ((:operator (!a) () () ())
  (:method (m) ((assign ?x (format nil "~99999999999999999999A" 1))) ((!a)))))
(defproblem p d () ((m)))
