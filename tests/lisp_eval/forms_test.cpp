// Special forms and macros of the subset, each against the value SBCL returns.
#include <gtest/gtest.h>

#include <sstream>

#include "eval_helpers.hpp"

using sc::lisp::Interpreter;
using sc::lisp::testing::eval_error;
using sc::lisp::testing::eval_text;

using sc::lisp::testing::ev;

TEST(LispForms, QuoteFunctionLambda) {
  EXPECT_EQ(ev("'(a b)"), "(A B)");
  EXPECT_EQ(ev("(quote x)"), "X");
  EXPECT_EQ(ev("(funcall #'+ 1 2)"), "3");
  EXPECT_EQ(ev("(funcall (lambda (x &optional (y 10)) (+ x y)) 1)"), "11");
  EXPECT_EQ(ev("((lambda (x) (* x x)) 7)"), "49");
  EXPECT_EQ(ev("(funcall (lambda (&rest r) r) 1 2 3)"), "(1 2 3)");
  EXPECT_EQ(ev("(funcall (lambda (a &key (b 2) c) (list a b c)) 1 :c 3)"), "(1 2 3)");
  EXPECT_EQ(ev("(funcall (lambda (&optional (x nil x-p)) x-p))"), "NIL");
}

TEST(LispForms, ClosuresShareAndCaptureLexically) {
  EXPECT_EQ(ev("(let ((c 0)) (mapc (lambda (x) (incf c x)) '(1 2 3)) c)"), "6");
  EXPECT_EQ(ev("(defun make-counter () (let ((n 0)) (lambda () (incf n))))"
               "(let ((a (make-counter)) (b (make-counter))) (funcall a) (funcall a) (list (funcall a) (funcall b)))"),
            "(3 1)");
  // DOLIST makes a fresh binding per iteration, DOTIMES steps one binding (as in SBCL).
  EXPECT_EQ(ev("(let ((fs nil)) (dolist (x '(1 2 3)) (push (lambda () x) fs)) (mapcar #'funcall fs))"), "(3 2 1)");
  EXPECT_EQ(ev("(let ((fs nil)) (dotimes (i 3) (push (lambda () i) fs)) (mapcar #'funcall fs))"), "(3 3 3)");
  EXPECT_EQ(ev("(let ((fs nil)) (dotimes (i 3) (let ((j i)) (push (lambda () j) fs))) (mapcar #'funcall fs))"),
            "(2 1 0)");
  // Nested closures reach variables two lambdas out.
  EXPECT_EQ(ev("(let ((x 1)) (funcall (funcall (lambda () (lambda () (setq x (+ x 10)))))) x)"), "11");
  EXPECT_EQ(ev("(let ((x 5)) (defun get-x () x) (defun set-x (v) (setq x v))) (set-x 9) (get-x)"), "9");
}

TEST(LispForms, Conditionals) {
  EXPECT_EQ(ev("(if nil 1 2)"), "2");
  EXPECT_EQ(ev("(if t 1)"), "1");
  EXPECT_EQ(ev("(if nil 1)"), "NIL");
  EXPECT_EQ(ev("(cond ((> 1 2) 'a) ((+ 1 1)) (t 'c))"), "2");
  EXPECT_EQ(ev("(cond ((> 1 2) 'a))"), "NIL");
  EXPECT_EQ(ev("(when (< 1 2) 'x 'y)"), "Y");
  EXPECT_EQ(ev("(unless (< 1 2) 'x)"), "NIL");
  EXPECT_EQ(ev("(and 1 2 3)"), "3");
  EXPECT_EQ(ev("(and 1 nil 3)"), "NIL");
  EXPECT_EQ(ev("(and)"), "T");
  EXPECT_EQ(ev("(or nil 2 3)"), "2");
  EXPECT_EQ(ev("(or)"), "NIL");
  EXPECT_EQ(ev("(not nil)"), "T");
  EXPECT_EQ(ev("(case 3 (1 'one) ((2 3) 'two-or-three) (otherwise 'many))"), "TWO-OR-THREE");
  EXPECT_EQ(ev("(case 'z (a 1) (t 2))"), "2");
  EXPECT_EQ(ev("(case 'z (a 1))"), "NIL");
}

TEST(LispForms, BindingsAndSequencing) {
  EXPECT_EQ(ev("(let ((x 1)) (let ((x 2) (y x)) y))"), "1");
  EXPECT_EQ(ev("(let ((x 1)) (let* ((x 2) (y x)) y))"), "2");
  EXPECT_EQ(ev("(let (a (b)) (list a b))"), "(NIL NIL)");
  EXPECT_EQ(ev("(progn 1 2 3)"), "3");
  EXPECT_EQ(ev("(prog1 1 2 3)"), "1");
  EXPECT_EQ(ev("(let ((x 1)) (setq x 2) x)"), "2");
  EXPECT_EQ(ev("(let ((a 1) (b 2)) (setq a 10 b (+ a 1)) (list a b))"), "(10 11)");
  EXPECT_EQ(ev("(destructuring-bind (a (b c) . d) '(1 (2 3) 4 5) (list a b c d))"), "(1 2 3 (4 5))");
  EXPECT_EQ(ev("(destructuring-bind (q . v) '(preferred . 3) (list v q))"), "(3 PREFERRED)");
  EXPECT_EQ(ev("(multiple-value-bind (q) (floor 7 2) q)"), "3");
  EXPECT_EQ(ev("(values 1 2)"), "1");
  EXPECT_EQ(ev("(let ((x 0)) (unwind-protect (setq x 1) (setq x (+ x 10))) x)"), "11");
}

TEST(LispForms, SpecialVariablesBindDynamically) {
  EXPECT_EQ(ev("(defparameter *x* 1) (defun get-x () *x*) (list (let ((*x* 2)) (get-x)) (get-x))"), "(2 1)");
  EXPECT_EQ(ev("(defvar *y* 1) (defvar *y* 2) *y*"), "1");
  EXPECT_EQ(ev("(defparameter *z* 1) (defparameter *z* 2) *z*"), "2");
  EXPECT_EQ(ev("(defparameter *tc* nil) (defun f (v) (setf *tc* v)) (f 7) *tc*"), "7");
  EXPECT_EQ(ev("(defconstant +k+ 3) (* +k+ 2)"), "6");
  // An init form that sets globals of new names (the table of global values grows while it
  // runs; the value was written to the table's old storage, fuzz/regression/lisp_eval).
  EXPECT_EQ(ev("(defvar *grow* (progn (dotimes (i 3000) (set (intern (format nil \"DV-NEW-~A\" i)) i)) 7))"
               " (list *grow* (symbol-value (intern \"DV-NEW-2999\")))"),
            "(7 2999)");
  EXPECT_EQ(ev("(defparameter *grow2* (progn (dotimes (i 3000) (set (intern (format nil \"DP-NEW-~A\" i)) i)) 8)) *grow2*"), "8");
  Interpreter in;
  EXPECT_NE(eval_error(in, "(defconstant +c+ 1) (setq +c+ 2)").find("constant"), std::string::npos);
}

TEST(LispForms, Places) {
  EXPECT_EQ(ev("(let ((l (list 1 2 3))) (setf (car l) 'a (cadr l) 'b) (setf (nth 2 l) 'c) l)"), "(A B C)");
  EXPECT_EQ(ev("(let ((l (list 1 2 3))) (setf (cdr l) nil) l)"), "(1)");
  EXPECT_EQ(ev("(let ((l (list 1 2 3))) (setf (third l) 9) (incf (first l) 10) l)"), "(11 2 9)");
  EXPECT_EQ(ev("(let ((a (make-array 3 :initial-element 0))) (setf (aref a 1) 5) (incf (aref a 2)) a)"), "#(0 5 1)");
  EXPECT_EQ(ev("(let ((a (make-array '(2 2) :initial-element nil))) (setf (aref a 1 0) 'x) (list (aref a 1 0) (aref a 0 1)))"),
            "(X NIL)");
  EXPECT_EQ(ev("(make-array '(2 2) :initial-element 0)"), "#2A((0 0) (0 0))");
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash 'a h) 1) (incf (gethash 'a h 0) 5) (incf (gethash 'b h 0)) "
               "(list (gethash 'a h) (gethash 'b h) (gethash 'c h 'none)))"),
            "(6 1 NONE)");
  EXPECT_EQ(ev("(defvar *v* 1) (setf (symbol-value '*v*) 4) *v*"), "4");
  EXPECT_EQ(ev("(let ((x 5)) (incf x) (decf x 3) x)"), "3");
  EXPECT_EQ(ev("(let ((s nil)) (push 1 s) (push 2 s) (list (pop s) s))"), "(2 (1))");
  EXPECT_EQ(ev("(let ((s '(1 2))) (pushnew 2 s) (pushnew 3 s) s)"), "(3 1 2)");
  EXPECT_EQ(ev("(let ((s (list '(a) '(b)))) (pushnew '(a) s :test #'equal) (length s))"), "2");
  EXPECT_EQ(ev("(let ((l (list (list 1)))) (push 0 (car l)) l)"), "((0 1))");
}

TEST(LispForms, Iteration) {
  EXPECT_EQ(ev("(let ((s 0)) (dolist (x '(1 2 3) s) (incf s x)))"), "6");
  EXPECT_EQ(ev("(let ((s 0)) (dotimes (i 4 s) (incf s i)))"), "6");
  EXPECT_EQ(ev("(do ((i 0 (+ i 1)) (acc nil (cons i acc))) ((>= i 3) acc))"), "(2 1 0)");
  EXPECT_EQ(ev("(do* ((i 0 (1+ i)) (j i (* 2 i))) ((>= i 3) j))"), "6");
  EXPECT_EQ(ev("(do ((i 0 (1+ i)) (j 0 i)) ((>= i 3) j))"), "2");
  EXPECT_EQ(ev("(let ((i 0)) (loop (incf i) (when (> i 4) (return i))))"), "5");
  EXPECT_EQ(ev("(loop for x in '(1 2 3) collect (* x x))"), "(1 4 9)");
  EXPECT_EQ(ev("(loop for i from 1 to 4 sum i)"), "10");
  EXPECT_EQ(ev("(loop for i from 0 below 3 collect i)"), "(0 1 2)");
  EXPECT_EQ(ev("(loop for x in '(1 2 3 4) when (evenp x) collect x)"), "(2 4)");
  EXPECT_EQ(ev("(loop repeat 3 count t)"), "3");
  EXPECT_EQ(ev("(dolist (x '(1 2 3)) (when (= x 2) (return (* x 10))))"), "20");
  EXPECT_EQ(ev("(block outer (dolist (x '(1 2)) (dolist (y '(3 4)) (when (= y 4) (return-from outer (list x y))))))"), "(1 4)");
  EXPECT_EQ(ev("(defun find-big (l) (dolist (x l) (when (> x 10) (return-from find-big x))) 'none) (list (find-big '(1 20)) (find-big '(1)))"),
            "(20 NONE)");
}

TEST(LispForms, LocalFunctions) {
  EXPECT_EQ(ev("(flet ((sq (x) (* x x))) (sq 5))"), "25");
  EXPECT_EQ(ev("(labels ((fact (n) (if (< n 2) 1 (* n (fact (1- n)))))) (fact 10))"), "3628800");
  EXPECT_EQ(ev("(labels ((ev? (n) (if (= n 0) t (od? (1- n)))) (od? (n) (if (= n 0) nil (ev? (1- n))))) (ev? 10))"), "T");
  EXPECT_EQ(ev("(defun car2 (x) (list 'outer x)) (flet ((car2 (x) (list 'inner x))) (car2 1))"), "(INNER 1)");
}

TEST(LispForms, BackquoteAndFileForms) {
  EXPECT_EQ(ev("(let ((a 'x) (l '(1 2))) `(p ,a ,@l end))"), "(P X 1 2 END)");
  EXPECT_EQ(ev("(let ((b 3)) `(a . ,b))"), "(A . 3)");
  EXPECT_EQ(ev("(defun robot-at (area) `((instance robotat r) (hasarea r ,area))) (robot-at 'kitchen)"),
            "((INSTANCE ROBOTAT R) (HASAREA R KITCHEN))");
  EXPECT_EQ(ev("(in-package :shop-user) (eval-when (:compile-toplevel :load-toplevel :execute) (defun f () 1)) (f)"), "1");
  EXPECT_EQ(ev("(eval-when (:compile-toplevel) 1)"), "NIL");
  EXPECT_EQ(ev("(defun race-state (&rest extra) (append (copy-tree '((a 1))) (copy-tree extra))) (apply #'race-state '(cnt 0) '((b 2)))"),
            "((A 1) (CNT 0) (B 2))");
  EXPECT_EQ(ev("(defmacro twice (x) `(progn ,x ,x)) (let ((n 0)) (twice (incf n)) n)"), "2");
  EXPECT_EQ(ev("(defun doc () \"a docstring\" (declare (ignorable)) 5) (doc)"), "5");
  EXPECT_EQ(ev("(call + 1 2)"), "3");
  EXPECT_EQ(ev("(call >= 5 (call * 2 2))"), "T");
}

TEST(LispForms, FormatAndOutput) {
  EXPECT_EQ(ev("(format nil \"~A ~S ~D\" 'sym \"str\" 42)"), "\"SYM \\\"str\\\" 42\"");
  EXPECT_EQ(ev("(format nil \"~A~A\" 'armtosideposture 0)"), "\"ARMTOSIDEPOSTURE0\"");
  EXPECT_EQ(ev("(format nil \"~{~A~^, ~}\" '(1 2 3))"), "\"1, 2, 3\"");
  EXPECT_EQ(ev("(format nil \"a~%b~&c~&\")"), "\"a\nb\nc\n\"");
  EXPECT_EQ(ev("(format nil \"~5D|~3A|~,2F\" 42 'x 3.14159)"), "\"   42|X  |3.14\"");
  EXPECT_EQ(ev("(format nil \"~A\" 2.5d0)"), "\"2.5d0\"");
  Interpreter in;
  std::ostringstream out;
  in.set_output(&out);
  EXPECT_EQ(eval_text(in, "(progn (format t \"~A: ~A~%\" 1 '(a b)) (princ \"x\") (prin1 \"y\") (terpri) t)"), "T");
  EXPECT_EQ(out.str(), "1: (A B)\nx\"y\"\n");
}
