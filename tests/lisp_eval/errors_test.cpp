// Every failure is an sc::Error naming the offending form and where it was read.
#include <gtest/gtest.h>

#include "eval_helpers.hpp"

using sc::lisp::Interpreter;
using sc::lisp::testing::eval_error;

TEST(LispErrors, UnsupportedFormsNameFormAndLocation) {
  Interpreter in;
  EXPECT_EQ(eval_error(in, "(tagbody a (go a))", "u1.lisp"), "u1.lisp:1:2: error: unsupported Lisp form (TAGBODY A (GO A))");
  EXPECT_EQ(eval_error(in, "\n  (loop for x across v do (print x))", "u2.lisp"),
            "u2.lisp:2:4: error: unsupported Lisp form (LOOP FOR X ACROSS V DO (PRINT X)): this FOR clause is not supported");
  EXPECT_EQ(eval_error(in, "(multiple-value-bind (q r) (floor 7 2) (list q r))", "u3.lisp"),
            "u3.lisp:1:2: error: unsupported Lisp form (MULTIPLE-VALUE-BIND (Q R) (FLOOR 7 2) (LIST Q R)): only the primary "
            "value of a form is supported (bind one variable)");
  EXPECT_NE(eval_error(in, "(format nil \"~12T~A\" 1)", "u4.lisp").find("unsupported FORMAT directive ~12T"), std::string::npos);
}

TEST(LispErrors, UnsupportedFormsInsideFunctionsFailOnlyWhenRun) {
  Interpreter in;
  EXPECT_EQ(eval_error(in, "(defun later () (handler-case (foo) (error () 1)))", "d.lisp"), "");
  EXPECT_EQ(eval_error(in, "(later)", "call.lisp"), "d.lisp:1:18: error: unsupported Lisp form (HANDLER-CASE (FOO) (ERROR NIL 1))");
}

TEST(LispErrors, RuntimeErrorsCarryTheFormsLocation) {
  Interpreter in;
  EXPECT_EQ(eval_error(in, "(defun f (x)\n  (+ x undefined-var))\n(f 1)", "r1.lisp"),
            "r1.lisp:2:8: error: The variable UNDEFINED-VAR is unbound");
  EXPECT_EQ(eval_error(in, "(list 1 (no-such-function 2))", "r2.lisp"), "r2.lisp:1:10: error: The function NO-SUCH-FUNCTION is undefined");
  EXPECT_EQ(eval_error(in, "(car 'a)", "r3.lisp"), "r3.lisp:1:2: error: The value A is not of type LIST");
  EXPECT_EQ(eval_error(in, "(car 1 2)", "r4.lisp"), "r4.lisp:1:2: error: invalid number of arguments to CAR: 2");
  EXPECT_EQ(eval_error(in, "(defun g (a b) a) (g 1)", "r5.lisp"), "r5.lisp:1:20: error: invalid number of arguments to G: 1");
  EXPECT_EQ(eval_error(in, "(error \"bad thing ~A\" 42)", "r6.lisp"), "r6.lisp:1:2: error: bad thing 42");
  EXPECT_EQ(eval_error(in, "(aref (make-array 2) 5)", "r7.lisp"),
            "r7.lisp:1:2: error: invalid index 5 for axis 0 of an array of dimension 2");
  EXPECT_EQ(eval_error(in, "(defun car (x) x)", "r8.lisp"), "r8.lisp:1:2: error: cannot redefine the Common Lisp function CAR");
  EXPECT_EQ(eval_error(in, "(if 1)", "r9.lisp"), "r9.lisp:1:2: error: malformed (IF 1): expected (IF test then [else])");
  EXPECT_EQ(eval_error(in, "(assert (= 1 2))", "r10.lisp"), "r10.lisp:1:2: error: The assertion (= 1 2) failed.");
}

TEST(LispErrors, RunawayRecursionIsAnErrorNotACrash) {
  Interpreter in;
  std::string err = eval_error(in, "(defun forever (n) (+ 1 (forever n))) (forever 1)", "deep.lisp");
  EXPECT_NE(err.find("nested calls"), std::string::npos) << err;
  // The interpreter is still usable afterwards.
  EXPECT_EQ(sc::lisp::testing::eval_text(in, "(+ 1 2)"), "3");
}

TEST(LispErrors, ModerateRecursionDepthWorks) {
  Interpreter in;
  // Far deeper than any recursion in the SHOP corpora (the Rovers helpers recurse once per waypoint).
  EXPECT_EQ(sc::lisp::testing::eval_text(in, "(defun depth (n) (if (= n 0) 0 (1+ (depth (1- n))))) (depth 300)"), "300");
}
