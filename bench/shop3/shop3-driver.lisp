;;;; shop3-driver.lisp -- plans one problem with the real SHOP3 and prints the first plan and
;;;; the CPU time of find-plans in a line-oriented form that bench/shop3 and the differential
;;;; test read. SHOP3 itself is not part of shopchimp: it is loaded through ASDF from
;;;; $SHOP3_DIR (a SHOP3 source tree, the folder holding shop3/shop3.asd).
;;;;
;;;; Usage:
;;;;   SHOP3_DIR=/path/to/shop3 [SHOP3_LISP_PATH=dir:dir] \
;;;;     sbcl [--dynamic-space-size 6144] --script shop3-driver.lisp [--budget SECONDS] [--include-dir DIR] \
;;;;          [--problem-timeout S] --problem NAME [--problem NAME2 ...] FILE...
;;;; FILEs are loaded in order, form by form, as SHOP3's example files are meant to be used:
;;;;   - top-level FIND-PLANS / DO-PROBLEMS calls are skipped (we plan ourselves);
;;;;   - a DEFUN of no arguments whose body contains DEFDOMAIN (define-blocks-domain & co.)
;;;;     is called once after its file is loaded;
;;;;   - files are read in SHOP3-USER until they say IN-PACKAGE; IN-PACKAGE of a package that
;;;;     does not exist creates it, using CL and SHOP3; both import SHOP3::QUERY-CURRENT-STATE
;;;;     (the Rovers helpers call it unqualified).
;;;; --include-dir DIR makes read-time file references of the form
;;;; (merge-pathnames "x" (or *compile-file-truename* *load-truename* ...)) resolve in DIR.
;;;; SHOP3_LISP_PATH lists further ASDF source trees (SHOP3's dependencies that Debian does
;;;; not package: pddl-tools, random-state, documentation-utils, trivial-indent, fiveam-asdf).
;;;;
;;;; Timing (CPU time of the find-plans call only, loading excluded; find-plans gets :gc nil so
;;;; its own per-call full GC is not charged to planning): a full GC, one call (its
;;;; plan is the one printed); if it took under 1 s it is repeated until the repeats add up to
;;;; --budget seconds (default 1, at least 3 and at most 200 repeats) and the median of the
;;;; repeats is reported; from 1 s to 20 s one warm repeat is reported; longer calls once.
;;;; A repeat is a batch of consecutive calls timed together, as many as take about 2 ms,
;;;; and counts as the batch's time per call: a clock reading costs about a microsecond, the
;;;; order of the fastest planner's smallest problems. bench/shop3 times its side the same way.
;;;; --problem-timeout S stops a problem's planning and repeats after S seconds (@status
;;;; timeout) and goes on with the next problem. --budget 0 reports the first call only. --problem may be given several times: the
;;;; problems are planned in that order, each report starting with @problem NAME.
;;;;
;;;; Output (every line starts with @, anything else is SHOP3's own chatter):
;;;;   @status ok|noplan|error|timeout   @step <operator> <cost>   (one per plan step, in order)
;;;;   @cost <total>               @cpu-ms <ms>   @first-cpu-ms <ms>   @reps <n>
;;;;   @error <message>            @sbcl <version> (first)    @problem <name>
;;;; Exit code 0 when it planned (plan or no plan), 2 on any error.

(require :asdf)

(defpackage :shop3-driver
  (:use :common-lisp))
(in-package :shop3-driver)

(defun fail (fmt &rest args)
  (format t "~&@status error~%@error ~a~%" (substitute #\Space #\Newline (apply #'format nil fmt args)))
  (finish-output)
  (sb-ext:exit :code 2 :abort t))

(defun parse-arguments (args)
  (let ((files '()) (problems '()) (budget 1.0d0) (include-dir nil) (limit nil))
    (loop while args
          do (let ((a (pop args)))
               (cond ((string= a "--problem") (push (pop args) problems))
                     ((string= a "--budget")
                      (setf budget (let ((*read-default-float-format* 'double-float))
                                     (coerce (read-from-string (pop args)) 'double-float))))
                     ((string= a "--include-dir") (setf include-dir (pop args)))
                     ((string= a "--problem-timeout") (setf limit (parse-integer (pop args))))
                     (t (push a files)))))
    (unless problems (fail "no --problem given"))
    (unless files (fail "no files given"))
    (values (nreverse files) (nreverse problems) budget include-dir limit)))

(defun directory-pathname (string)
  (uiop:ensure-directory-pathname (uiop:parse-native-namestring string)))

(defun load-shop3 ()
  (let ((root (uiop:getenv "SHOP3_DIR")))
    (unless (and root (plusp (length root))) (fail "SHOP3_DIR is not set"))
    (let ((trees (list* (directory-pathname root)
                        (mapcar #'directory-pathname
                                (remove "" (uiop:split-string (or (uiop:getenv "SHOP3_LISP_PATH") "")
                                                              :separator ":")
                                        :test #'string=)))))
      (asdf:initialize-source-registry
       `(:source-registry ,@(mapcar (lambda (d) `(:tree ,d)) trees)
                          ,@(when (probe-file "/usr/share/common-lisp/source/")
                              '((:tree #p"/usr/share/common-lisp/source/")))
                          :inherit-configuration))
      (handler-bind ((warning #'muffle-warning))
        (let ((*compile-verbose* nil) (*load-verbose* nil) (*compile-print* nil))
          (asdf:load-system :shop3))))))

(defun shop3-symbol (name)
  (or (find-symbol name :shop3) (fail "SHOP3 has no symbol ~a" name)))

(defun ensure-package (designator)
  (let ((name (string designator)))
    (or (find-package name)
        (let ((p (make-package name :use (list :common-lisp :shop3))))
          (import (list (shop3-symbol "QUERY-CURRENT-STATE")) p)
          p))))

(defun default-package ()
  "SHOP3-USER, where files without IN-PACKAGE are read (as when SHOP3's examples are loaded
by hand), with QUERY-CURRENT-STATE imported as in packages the driver creates."
  (let ((p (or (find-package "SHOP3-USER") (fail "SHOP3 has no package SHOP3-USER"))))
    (import (list (shop3-symbol "QUERY-CURRENT-STATE")) p)
    p))

(defun head-named-p (form &rest names)
  (and (consp form) (symbolp (car form))
       (member (symbol-name (car form)) names :test #'string=)))

(defun contains-defdomain-p (tree)
  (cond ((symbolp tree) (and tree (string= (symbol-name tree) "DEFDOMAIN")))
        ((consp tree) (or (contains-defdomain-p (car tree)) (contains-defdomain-p (cdr tree))))
        (t nil)))

(defun domain-wrapper-name (form)
  "NAME when FORM is (defun NAME () ... (defdomain ...) ...)."
  (when (and (head-named-p form "DEFUN") (consp (cdr form)) (consp (cddr form))
             (null (third form)) (contains-defdomain-p (cdddr form)))
    (second form)))

(defun load-file (path include-dir)
  (let* ((truename (or (probe-file path) (fail "no file ~a" path)))
         (*package* *package*)
         (*load-pathname* truename)
         (*load-truename* truename)
         (*compile-file-truename* (when include-dir
                                    (merge-pathnames (file-namestring truename)
                                                     (directory-pathname include-dir))))
         (wrappers '())
         (eof (list :eof)))
    (with-open-file (in truename)
      (loop for form = (read in nil eof)
            until (eq form eof)
            do (cond ((head-named-p form "IN-PACKAGE")
                      (setf *package* (ensure-package (second form))))
                     ((head-named-p form "FIND-PLANS" "DO-PROBLEMS" "FIND-PLANS-STACK"))
                     (t (let ((wrapper (domain-wrapper-name form)))
                          (eval form)
                          (when wrapper (push wrapper wrappers)))))))
    (dolist (w (nreverse wrappers)) (funcall w))
    *package*))

(defun find-problem-named (name)
  (let ((all (symbol-value (shop3-symbol "*ALL-PROBLEMS*")))
        (name-of (symbol-function (shop3-symbol "NAME"))))
    (or (find name all :key (lambda (p) (symbol-name (funcall name-of p))) :test #'string-equal)
        (fail "no problem named ~a" name))))

(defun cpu-ms ()
  (/ (* 1000.0d0 (get-internal-run-time)) internal-time-units-per-second))

(defun timed-plan (problem)
  "The plans of one find-plans call and the CPU milliseconds it took."
  (let ((start (cpu-ms)))
    (let ((plans (funcall (shop3-symbol "FIND-PLANS") problem :which :first :verbose 0 :gc nil)))
      (values plans (- (cpu-ms) start)))))

(defun batch-size (ms)
  "Calls per timed repeat for a call of MS milliseconds: enough for about 2 ms."
  (max 1 (min 100000 (ceiling 2 (max ms 1d-4)))))

(defun timed-batch (problem calls)
  "CPU milliseconds per call over CALLS consecutive find-plans calls."
  (let ((find-plans (shop3-symbol "FIND-PLANS"))
        (start (cpu-ms)))
    (dotimes (i calls)
      (funcall find-plans problem :which :first :verbose 0 :gc nil))
    (/ (- (cpu-ms) start) calls)))

(defun median (numbers)
  (let ((sorted (sort (copy-list numbers) #'<)))
    (nth (floor (length sorted) 2) sorted)))

(defun measure (problem budget)
  "First plans, reported CPU ms, first-call CPU ms, number of timed repeats."
  (sb-ext:gc :full t)
  (multiple-value-bind (plans first) (timed-plan problem)
    (cond ((<= budget 0) (values plans first first 0))
          ((< first 1000)
           (let ((times '()) (spent 0) (calls (batch-size first)))
             (loop while (and (< (length times) 200)
                              (or (< (length times) 3) (< spent (* 1000 budget))))
                   do (let ((ms (timed-batch problem calls)))
                        (push ms times)
                        (incf spent (* ms calls))
                        ;; Re-aim at 2 ms with the warm time (the first call is the coldest).
                        (when (= (length times) 1) (setf calls (batch-size ms)))))
             (values plans (median times) first (length times))))
          ((< first 20000) (values plans (nth-value 1 (timed-plan problem)) first 1))
          (t (values plans first first 0)))))

(defun one-line (object)
  (substitute #\Space #\Newline (prin1-to-string object)))

(defun report (plans ms first reps)
  (let ((*print-pretty* nil) (*print-right-margin* most-positive-fixnum))
    (if (null plans)
        (format t "@status noplan~%")
        (let ((plan (first plans)) (total 0))
          (format t "@status ok~%")
          (loop for (step cost) on plan by #'cddr
                do (format t "@step ~a ~a~%" (one-line step) (one-line cost))
                   (setf total (+ total cost)))
          (format t "@cost ~a~%" (one-line total))))
    (format t "@cpu-ms ~,4f~%@first-cpu-ms ~,4f~%@reps ~d~%" ms first reps)
    (finish-output)))

(defun main (args)
  (multiple-value-bind (files problem-names budget include-dir limit) (parse-arguments args)
    (handler-case
        (progn
          (load-shop3)
          (let ((*package* (default-package)))
            (handler-bind ((warning #'muffle-warning))
              (dolist (f files) (setf *package* (load-file f include-dir))))
            (format t "~&@sbcl ~a~%" (lisp-implementation-version))
            (dolist (name problem-names)
              (let* ((problem (find-problem-named name))
                     (*package* (symbol-package (funcall (shop3-symbol "NAME") problem))))
                (format t "~&@problem ~a~%" name)
                (handler-case (multiple-value-call #'report
                                (if limit
                                    (sb-ext:with-timeout limit (measure problem budget))
                                    (measure problem budget)))
                  (sb-ext:timeout () (format t "~&@status timeout~%"))
                  (serious-condition (e) (format t "~&@status error~%@error ~a~%"
                                     (substitute #\Space #\Newline (princ-to-string e)))))))))
      (serious-condition (e) (fail "~a" e))))
  (sb-ext:exit :code 0))

(main (rest sb-ext:*posix-argv*))
