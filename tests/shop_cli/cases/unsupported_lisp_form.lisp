; expect: 3:1 with-open-file
; A helper form outside the supported Lisp subset.
(with-open-file (s "/etc/hostname") (read-line s))

(defdomain small
  ((:operator (!pickup ?a) () () ((have ?a)))))

(defproblem p small () ((!pickup kiwi)))
