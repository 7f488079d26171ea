;;;; All-pairs shortest paths (Floyd-Warshall) on an N x N array that marks a missing edge
;;;; with MOST-POSITIVE-FIXNUM. That is the shape of the inner loop of the Rovers graph helpers:
;;;; sums of two "infinities" leave the fixnum range. lisp_eval_bench runs it on our
;;;; interpreter; all-pairs-sbcl.lisp times the same code compiled by SBCL. Two graphs: a sparse
;;;; ring, whose distances stay "infinite" for many passes (SBCL allocates a bignum per such
;;;; sum, we do not), and a dense one, where all sums are fixnums from the start (SBCL's fast
;;;; case, and the one the Rovers problems hit).

(defun chord-graph (n)
  "Distances of a ring of N waypoints with a chord from each to the one 7 ahead, weight 1."
  (let ((d (make-array (list n n) :initial-element most-positive-fixnum)))
    (dotimes (i n)
      (setf (aref d i i) 0)
      (setf (aref d i (mod (+ i 1) n)) 1)
      (setf (aref d i (mod (+ i 7) n)) 1))
    d))

(defun dense-graph (n)
  "Distances of N waypoints with an edge between any two, of weight 1 to 5."
  (let ((d (make-array (list n n) :initial-element most-positive-fixnum)))
    (dotimes (i n)
      (dotimes (j n)
        (setf (aref d i j) (if (= i j) 0 (+ 1 (mod (* (+ i 1) (+ j 3)) 5))))))
    d))

(defun all-pairs (d n)
  "Shortest distances in place; returns the sum of the finite ones (a checksum)."
  (do ((k 0 (+ k 1))) ((>= k n))
    (do ((i 0 (+ i 1))) ((>= i n))
      (do ((j 0 (+ j 1))) ((>= j n))
        (when (< (+ (aref d i k) (aref d k j)) (aref d i j))
          (setf (aref d i j) (+ (aref d i k) (aref d k j)))))))
  (let ((sum 0))
    (dotimes (i n)
      (dotimes (j n)
        (when (< (aref d i j) most-positive-fixnum) (setq sum (+ sum (aref d i j))))))
    sum))
