// The interpreter's fast paths (unboxed integer arithmetic and comparisons, direct AREF)
// must give exactly what the generic functions give, errors included, and must not
// allocate where no value escapes. Expected values are worked out by hand from Common Lisp
// (SBCL's MOST-POSITIVE-FIXNUM is 2^62 - 1 = 4611686018427387903).
#include <gtest/gtest.h>

#include "eval_helpers.hpp"

using sc::lisp::Heap;
using sc::lisp::Interpreter;
using sc::lisp::testing::eval_error;
using sc::lisp::testing::eval_text;
using sc::lisp::testing::read_one;

namespace {

// Wraps `body` in a function whose parameters X and Y are lexical variables (the operands
// the fast nodes read directly) and calls it with `x` and `y`.
std::string call_with(Interpreter& in, const std::string& body, const std::string& x, const std::string& y) {
  return eval_text(in, "(defun fast-path-probe (x y) " + body + ") (fast-path-probe " + x + " " + y + ")");
}

TEST(LispFastPaths, IntegerSumsBeyondTheFixnumRangeAreExact) {
  Interpreter in;
  EXPECT_EQ(call_with(in, "(+ x y)", "most-positive-fixnum", "most-positive-fixnum"), "9223372036854775806");
  EXPECT_EQ(call_with(in, "(< (+ x y) x)", "most-positive-fixnum", "most-positive-fixnum"), "NIL");
  EXPECT_EQ(call_with(in, "(> (+ x y) x)", "most-positive-fixnum", "1"), "T");
  EXPECT_EQ(call_with(in, "(= (- (+ x y) y) x)", "most-positive-fixnum", "most-positive-fixnum"), "T");
  EXPECT_EQ(call_with(in, "(1+ x)", "most-positive-fixnum", "0"), "4611686018427387904");
  EXPECT_EQ(call_with(in, "(1- x)", "most-negative-fixnum", "0"), "-4611686018427387905");
  EXPECT_EQ(call_with(in, "(- x y)", "most-negative-fixnum", "most-positive-fixnum"), "-9223372036854775807");
  EXPECT_EQ(call_with(in, "(<= (+ x 0) y)", "(+ most-positive-fixnum 5)", "(+ most-positive-fixnum 5)"), "T");
}

TEST(LispFastPaths, MixedOperandsTakeTheGenericRules) {
  Interpreter in;
  EXPECT_EQ(call_with(in, "(+ x (+ y 1))", "1.5", "2"), "4.5");
  EXPECT_EQ(call_with(in, "(+ x y)", "1/2", "1/3"), "5/6");
  EXPECT_EQ(call_with(in, "(- x y)", "2.5d0", "1"), "1.5d0");
  EXPECT_EQ(call_with(in, "(+ x y)", "0.5", "0.25"), "0.75");
  EXPECT_EQ(call_with(in, "(= x y)", "1", "1.0"), "T");
  EXPECT_EQ(call_with(in, "(< x (+ y most-positive-fixnum))", "1.0", "1"), "T");
  EXPECT_EQ(call_with(in, "(>= x y)", "1/2", "0.5"), "T");
  EXPECT_EQ(call_with(in, "(1+ x)", "1/2", "0"), "3/2");
}

std::string error_with(Interpreter& in, const std::string& body, const std::string& x, const std::string& y) {
  return eval_error(in, "(defun fast-path-probe (x y) " + body + ") (fast-path-probe " + x + " " + y + ")");
}

TEST(LispFastPaths, ErrorsAreTheGenericOnes) {
  Interpreter in;
  EXPECT_NE(error_with(in, "(+ x y)", "'a", "1").find("The value A is not of type NUMBER"), std::string::npos);
  EXPECT_NE(error_with(in, "(< x y)", "1", "\"s\"").find("is not of type REAL"), std::string::npos);
  // 2^126 + 2^126 leaves the 128-bit integers the evaluator supports.
  const std::string big = "(* 4 (1+ most-positive-fixnum) (1+ most-positive-fixnum))";
  EXPECT_NE(error_with(in, "(+ x y)", big, big).find("supported range"), std::string::npos);
}

TEST(LispFastPaths, ComparingSumsOfInfinitiesAllocatesNothing) {
  Interpreter in;
  eval_text(in, "(defun sums-below (d n) (let ((count 0)) (dotimes (i n) (dotimes (j n) "
                "(when (< (+ (aref d i j) (aref d j i)) most-positive-fixnum) (setq count (1+ count))))) count))"
                "(defvar *d* (make-array '(3 3) :initial-element most-positive-fixnum))"
                "(setf (aref *d* 0 1) 1 (aref *d* 1 0) 2)");
  const sc::lisp::Value call = read_one("(sums-below *d* 3)");  // read first: the reader conses
  const size_t before = Heap::global().bytes_allocated();
  EXPECT_EQ(in.eval(call, {}), sc::lisp::Value::fixnum(2));
  EXPECT_EQ(Heap::global().bytes_allocated(), before);
}

// The restaurant and RACE domains name new objects with (intern (format nil ...)) in their
// preconditions: the name must not leave a string in the never-freed heap at every call.
TEST(LispFastPaths, InternOfFormatNilLeavesNoString) {
  Interpreter in;
  eval_text(in, "(defun name-of (p n) (intern (format nil \"~A~A\" p n)))");
  const sc::lisp::Value call = read_one("(name-of 'box 7)");  // read first: the reader conses
  const size_t before = Heap::global().bytes_allocated();
  EXPECT_EQ(in.eval(call, {}), sc::lisp::sym("BOX7"));
  EXPECT_EQ(in.eval(call, {}), sc::lisp::sym("BOX7"));
  EXPECT_EQ(Heap::global().bytes_allocated(), before);
  // The same symbol as INTERN of the string; a package argument and FORMAT to a stream take the
  // general path.
  EXPECT_EQ(eval_text(in, "(eq (intern (format nil \"~A-~D\" 'ab 2)) (intern \"AB-2\"))"), "T");
  EXPECT_EQ(eval_text(in, "(intern (format nil \"~A\" 'k) :keyword)"), ":K");
  EXPECT_NE(eval_error(in, "(intern (format nil 3))").find("STRING"), std::string::npos);
}

TEST(LispFastPaths, ArefReadsAndReportsLikeTheFunction) {
  Interpreter in;
  eval_text(in, "(defvar *m* (make-array '(2 3) :initial-element 0)) (setf (aref *m* 1 2) 'x)"
                "(defvar *v* (make-array 2 :initial-element 7))");
  EXPECT_EQ(call_with(in, "(aref *m* x y)", "1", "2"), "X");
  EXPECT_EQ(call_with(in, "(aref *m* x y)", "0", "2"), "0");
  EXPECT_EQ(call_with(in, "(+ (aref *v* x) y)", "1", "most-positive-fixnum"), "4611686018427387910");
  EXPECT_NE(error_with(in, "(aref *m* x y)", "2", "0").find("invalid index 2 for axis 0"), std::string::npos);
  EXPECT_NE(error_with(in, "(aref *m* x y)", "-1", "0").find("invalid index -1 for axis 0"), std::string::npos);
  EXPECT_NE(error_with(in, "(aref *m* x)", "0", "0").find("wrong number of subscripts, 1, for an array of rank 2"),
            std::string::npos);
  EXPECT_NE(error_with(in, "(aref x y)", "'(1 2)", "0").find("is not of type ARRAY"), std::string::npos);
  EXPECT_NE(error_with(in, "(aref *v* x)", "'a", "0").find("invalid index A"), std::string::npos);
  // Array and subscripts all lexical: the operand reads the element itself.
  EXPECT_EQ(call_with(in, "(let ((m *m*)) (list (aref m x y) (+ (aref m 0 0) (aref m x 1))))", "1", "2"), "(X 0)");
  EXPECT_EQ(call_with(in, "(let ((m *m*)) (+ (aref m x y) 1))", "0", "1"), "1");
  EXPECT_NE(error_with(in, "(let ((m *m*)) (+ (aref m x y) 1))", "0", "3").find("invalid index 3 for axis 1"),
            std::string::npos);
  EXPECT_NE(error_with(in, "(let ((m *v*)) (+ (aref m x y) 1))", "0", "0")
                .find("wrong number of subscripts, 2, for an array of rank 1"),
            std::string::npos);
}

TEST(LispFastPaths, ListAccessorsAndEqualLikeTheFunctions) {
  Interpreter in;
  EXPECT_EQ(call_with(in, "(list (second x) (third x) (cadr x) (caddr x))", "'(1 2 3)", "0"), "(2 3 2 3)");
  EXPECT_EQ(call_with(in, "(list (second x) (third x))", "'(1)", "0"), "(NIL NIL)");
  EXPECT_EQ(call_with(in, "(list (second x) (third x))", "nil", "0"), "(NIL NIL)");
  EXPECT_NE(error_with(in, "(second x)", "'a", "0").find("The value A is not of type LIST"), std::string::npos);
  EXPECT_NE(error_with(in, "(third x)", "'(1 . 2)", "0").find("The value 2 is not of type LIST"), std::string::npos);
  EXPECT_EQ(call_with(in, "(list (equal x y) (equal x '(a (b))) (equal \"s\" \"s\") (equal 1 1.0))", "'(a (b))",
                      "(list 'a (list 'b))"),
            "(T T T NIL)");
}

// DO loops counting a variable up to a limit run test and step in place; assignments in the
// body, a changing limit, non-fixnum counters and the end of the fixnum range behave as in
// the generic loop.
TEST(LispFastPaths, CountingLoopsKeepDoSemantics) {
  Interpreter in;
  EXPECT_EQ(eval_text(in, "(let ((n 10)) (do ((i 0 (+ i 1))) ((>= i n) i) (setq i (+ i 2))))"), "12");
  EXPECT_EQ(eval_text(in, "(let ((n 5) (c 0)) (do ((i 0 (1+ i))) ((>= i n) (list i c)) (setq c (1+ c)) "
                          "(when (= i 2) (setq n 3))))"),
            "(3 3)");
  EXPECT_EQ(eval_text(in, "(let ((n 3)) (do ((x 0.5 (+ 1 x))) ((>= x n) x)))"), "3.5");
  EXPECT_EQ(eval_text(in, "(let ((n (+ (expt 2 61) 2))) (do ((i (- (expt 2 61) 2) (+ i 1)) (k 0)) ((>= i n) i)))"),
            "2305843009213693954");
  EXPECT_EQ(eval_text(in, "(let ((n (+ (expt 2 61) 2))) (do ((i (- (expt 2 61) 2) (+ i 1))) ((>= i n) i)))"),
            "2305843009213693954");
  EXPECT_EQ(eval_text(in, "(let ((n 4) (s 0)) (do ((i 0 (+ i 1))) ((>= i n) s) (setq s (+ s i))))"), "6");
  EXPECT_NE(eval_error(in, "(let ((n 'x)) (do ((i 0 (+ i 1))) ((>= i n) i)))").find("is not of type REAL"),
            std::string::npos);
}

}  // namespace
