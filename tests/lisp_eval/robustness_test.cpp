// Data that would crash or hang a naive walk: FORMAT parameters that are not numbers or are
// huge, lists nested deeper than the C++ stack, circular lists, floats beyond their range.
// Each is an sc::Error naming what went wrong, and the interpreter stays usable.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "eval_helpers.hpp"
#include "lisp/interpreter_state.hpp"

using sc::lisp::Interpreter;
using sc::lisp::Value;
using sc::lisp::testing::eval_error;
using sc::lisp::testing::eval_text;
using sc::lisp::testing::ev;

TEST(LispRobustness, FormatParametersAreCheckedWithTheirIndex) {
  Interpreter in;
  EXPECT_EQ(eval_error(in, "(format nil \"~-D\" 1)", "f.lisp"),
            "f.lisp:1:2: error: FORMAT: expected digits after '-' at index 1 of \"~-D\"");
  EXPECT_EQ(eval_error(in, "(format nil \"ab~+,+D\" 1)", "f.lisp"),
            "f.lisp:1:2: error: FORMAT: expected digits after '+' at index 3 of \"ab~+,+D\"");
  EXPECT_EQ(eval_error(in, "(format nil \"~99999999999999999999A\" 1)", "f.lisp"),
            "f.lisp:1:2: error: FORMAT: parameter 99999999999999999999 at index 1 of \"~99999999999999999999A\" exceeds 1000000");
  EXPECT_EQ(eval_error(in, "(format nil \"~-3%\")", "f.lisp"),
            "f.lisp:1:2: error: FORMAT: negative repeat count -3 at index 0 of \"~-3%\"");
  EXPECT_EQ(eval_error(in, "(format nil \"~,-1F\" 1.5)", "f.lisp"),
            "f.lisp:1:2: error: FORMAT: negative digit count -1 at index 0 of \"~,-1F\"");
  // Signed and large-but-allowed parameters still work as in SBCL.
  EXPECT_EQ(eval_text(in, "(format nil \"~+5D|~-5D|\" 42 7)"), "\"   42|7|\"");
  EXPECT_EQ(eval_text(in, "(length (format nil \"~1000000A\" 'x))"), "1000000");
}

// (setq x (list x)) n times nests n levels deep in the car.
constexpr const char* kDeepList = "(defun deep (n) (let ((x nil)) (dotimes (i n) (setq x (list x))) x))";

TEST(LispRobustness, DeepDataIsAnErrorNotACrash) {
  Interpreter in;
  eval_text(in, kDeepList);
  // Printing walks with an explicit stack: any depth prints, n levels as n parentheses each side.
  EXPECT_EQ(eval_text(in, "(length (prin1-to-string (deep 1000000)))"), "2000003");
  EXPECT_NE(eval_error(in, "(equal (deep 1000000) (deep 1000000))").find("EQUAL: data nested too deeply"), std::string::npos);
  EXPECT_NE(eval_error(in, "(equalp (deep 1000000) (deep 1000000))").find("EQUALP: data nested too deeply"), std::string::npos);
  EXPECT_NE(eval_error(in, "(let ((h (make-hash-table :test 'equalp))) (setf (gethash (deep 1000000) h) 1))")
                .find("hashing a list: data nested too deeply"),
            std::string::npos);
  EXPECT_NE(eval_error(in, "(copy-tree (deep 1000000))").find("COPY-TREE: data nested too deeply"), std::string::npos);
  // Moderately deep data still works, and the interpreter is usable afterwards.
  EXPECT_EQ(eval_text(in, "(list (equal (deep 2000) (deep 2000)) (length (prin1-to-string (deep 2000))))"), "(T 4003)");
}

TEST(LispRobustness, LongListsAreWalkedWithoutRecursion) {
  Interpreter in;
  EXPECT_EQ(eval_text(in, "(let ((l nil)) (dotimes (i 1000000) (push i l)) (length (copy-tree l)))"), "1000000");
}

TEST(LispRobustness, CircularListsAreErrors) {
  Interpreter in;
  eval_text(in, "(defun ring () (let ((x (list 1 2 3))) (setf (cdr (cddr x)) x) x))");
  EXPECT_EQ(eval_error(in, "(length (ring))", "c.lisp"), "c.lisp:1:2: error: LENGTH: the list is circular");
  EXPECT_NE(eval_error(in, "(prin1-to-string (ring))").find("printing a list: the list is circular"), std::string::npos);
  EXPECT_NE(eval_error(in, "(equal (ring) (ring))").find("EQUAL: the list is circular"), std::string::npos);
  EXPECT_NE(eval_error(in, "(equalp (ring) (ring))").find("EQUALP: the list is circular"), std::string::npos);
  EXPECT_NE(eval_error(in, "(copy-tree (ring))").find("COPY-TREE: the list is circular"), std::string::npos);
  // A list, vector or quotation that contains itself through its elements, not its cdrs.
  for (const char* self_contained : {"(let ((x (list 1 2))) (setf (car x) x) x)",
                                     "(let ((x (list 1 (list 2 3)))) (setf (car (cdr (cadr x))) x) x)",
                                     "(let ((v (vector 1 2))) (setf (aref v 1) v) v)",
                                     "(let ((x (list 'quote 1))) (setf (cadr x) x) x)"}) {
    EXPECT_NE(eval_error(in, fmt::format("(prin1-to-string {})", self_contained)).find("printing a list: the list is circular"),
              std::string::npos)
        << self_contained;
  }
  // Shared but not circular structure prints each time it is reached.
  EXPECT_EQ(eval_text(in, "(let* ((a (list 1)) (v (vector a a))) (prin1-to-string (list v a '(quote z) '(function car))))"),
            "\"(#((1) (1)) (1) 'Z #'CAR)\"");
  EXPECT_NE(eval_error(in, "(let ((h (make-hash-table :test 'equal))) (setf (gethash (ring) h) 1))")
                .find("hashing a list: the list is circular"),
            std::string::npos);
  // A list that shares structure without a cycle is fine.
  EXPECT_EQ(eval_text(in, "(let* ((a (list 1 2)) (b (cons a a))) (list (length b) (equal b (copy-tree b))))"), "(3 T)");
}

TEST(LispRobustness, FloatLiteralsBeyondTheirRangeAreReaderErrors) {
  Interpreter in;
  EXPECT_EQ(eval_error(in, "(+ 1 1e400)", "r.lisp"),
            "r.lisp:1:6: error: floating-point number 1E400 is too large for a SINGLE-FLOAT");
  EXPECT_EQ(eval_error(in, "(+ 1 -1d400)", "r.lisp"),
            "r.lisp:1:6: error: floating-point number -1D400 is too large for a DOUBLE-FLOAT");
  EXPECT_EQ(ev("(list 3.4e38 1.7d308)"), "(3.4e38 1.7d308)");
}

// An interpreter takes the value stack its thread's last ended interpreter left (fuzz inputs
// make one interpreter each): the frames it pushes start clean, and an interpreter alive at
// the same time has a block of its own. The recursion stays at 200 calls: the control-stack
// guard allows about 480 under AddressSanitizer.
TEST(LispRobustness, AValueStackHandedOnStartsClean) {
  const Value* first_stack = nullptr;
  {
    Interpreter in;
    EXPECT_EQ(eval_text(in, "(defun fill (n) (let ((a n) (b (list n)) (c 'x)) (if (= n 0) (list a b c) (fill (1- n))))) (fill 200)"),
              "(0 (0) X)");
    first_stack = in.state().stack.get();
  }
  Interpreter next;
  EXPECT_EQ(next.state().stack.get(), first_stack);
  EXPECT_EQ(eval_text(next, "(defun empty (n &optional o) (let (a b) (if (= n 0) (list a b o) (empty (1- n))))) (empty 200)"),
            "(NIL NIL NIL)");
  Interpreter other;
  EXPECT_NE(other.state().stack.get(), next.state().stack.get());
}

// The interpreter's tables by symbol id: pages made as ids are written, entries that stay
// where they are while others are made (a reference into the table survives an evaluation
// that sets new globals), copies that own their pages.
TEST(LispRobustness, SymbolIndexedTablesMakePagesAsIdsAreWritten) {
  sc::lisp::SymbolIndexed<int> table(-1);
  EXPECT_EQ(table.find(5000), nullptr);
  int& far = table.at(1000000);
  far = 7;
  EXPECT_EQ(table.pages_in_use(), 1U);
  EXPECT_EQ(*table.find(1000001), -1);  // same page, never written
  EXPECT_EQ(table.find(5000), nullptr);
  for (sc::lisp::SymbolId id = 0; id < 3000; ++id) table.at(id) = static_cast<int>(id);
  EXPECT_EQ(table.pages_in_use(), 1U + 12U);  // 3000 ids: pages 0..11
  EXPECT_EQ(&far, &table.at(1000000));
  EXPECT_EQ(far, 7);
  sc::lisp::SymbolIndexed<int> copy = table;
  copy.at(2999) = -5;
  EXPECT_EQ(*table.find(2999), 2999);
  EXPECT_EQ(*copy.find(2999), -5);
  EXPECT_EQ(*copy.find(1000000), 7);
  EXPECT_NE(copy.find(1000000), table.find(1000000));
}

// After many names were interned (a long fuzz campaign), a new interpreter that defines,
// sets and declares the newest ones does not extend its tables to them.
TEST(LispRobustness, ANewNameDoesNotExtendTheTablesToAllNamesBefore) {
  for (int i = 0; i < 20000; ++i) (void)sc::lisp::intern(fmt::format("PADDING-NAME-{}", i));
  Interpreter in;
  EXPECT_EQ(eval_text(in, "(defun newest-fn (x) (* x 2)) (defparameter *newest-var* 21) (newest-fn *newest-var*)"), "42");
  EXPECT_EQ(eval_text(in, "(list (fboundp 'newest-fn) (boundp '*newest-var*) (boundp '*newest-unset*))"), "(T T NIL)");
  EXPECT_EQ(eval_text(in, "(defun newest-fn (x) (* x 3)) (let ((*newest-var* 5)) (newest-fn *newest-var*))"), "15");
  EXPECT_EQ(eval_text(in, "*newest-var*"), "21");
  const sc::lisp::SymbolId newest = sc::lisp::intern("NEWEST-FN");
  // A table as long as the newest id would need newest / 256 pages (more than 78).
  EXPECT_LT(in.state().cells.pages_in_use(), newest / 256 / 2);
  EXPECT_LT(in.state().globals.pages_in_use(), newest / 256 / 2);
}
