; expect: 3:2 unsupported Lisp form (WITH-OPEN-FILE
; A helper form outside the supported Lisp subset.
(with-open-file (s "/etc/hostname") (read-line s))

(defdomain small
  ((:operator (!pickup ?a) () () ((have ?a)))))

(defproblem p small () ((!pickup kiwi)))
