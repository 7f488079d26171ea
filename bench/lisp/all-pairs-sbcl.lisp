;;;; The SBCL reference for lisp_eval_bench's all-pairs benchmark: loads all-pairs.lisp
;;;; (SBCL compiles each DEFUN to machine code, as it does the SHOP3 helper files), then
;;;; prints "checksum cpu-ms-per-call" for (all-pairs (GRAPH N) N).
;;;; Usage: sbcl --script all-pairs-sbcl.lisp chord|dense N CALLS
(load (merge-pathnames "all-pairs.lisp" *load-truename*))
(let* ((args (rest sb-ext:*posix-argv*))
       (graph (if (string= (first args) "dense") #'dense-graph #'chord-graph))
       (n (parse-integer (second args)))
       (calls (parse-integer (third args)))
       (checksum (all-pairs (funcall graph n) n))
       (start (get-internal-run-time)))
  (dotimes (c calls) (all-pairs (funcall graph n) n))
  (format t "~d ~,4f~%" checksum
          (/ (* 1000.0d0 (- (get-internal-run-time) start)) internal-time-units-per-second calls)))
