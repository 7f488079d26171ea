; expect: 2:28 The function NO-SUCH-FN is undefined
(defdomain d ((:method (m) (:sort-by ?y #'no-such-fn ((p ?y))) ((!a ?y)))
  (:operator (!a ?y) () () ())))
(defproblem p d ((p 1) (p 2)) ((m)))
