// Builtin functions and the host extension points used by the SHOP loader.
#include <gtest/gtest.h>

#include "eval_helpers.hpp"

using namespace sc::lisp;
using sc::lisp::testing::eval_error;
using sc::lisp::testing::eval_text;

using sc::lisp::testing::ev;

TEST(LispFunctions, Lists) {
  EXPECT_EQ(ev("(list (car '(1 2)) (cdr '(1 2)) (cadr '(1 2 3)) (caddr '(1 2 3)) (car nil))"), "(1 (2) 2 3 NIL)");
  EXPECT_EQ(ev("(list (first '(a b c)) (second '(a b c)) (third '(a b c)) (fourth '(a b c)))"), "(A B C NIL)");
  EXPECT_EQ(ev("(list (nth 1 '(a b)) (nthcdr 1 '(a b)) (last '(a b c)) (length '(1 2 3)))"), "(B (B) (C) 3)");
  EXPECT_EQ(ev("(list* 1 2 '(3))"), "(1 2 3)");
  EXPECT_EQ(ev("(cons 1 2)"), "(1 . 2)");
  EXPECT_EQ(ev("(append '(1) '(2 3) nil '(4))"), "(1 2 3 4)");
  EXPECT_EQ(ev("(let ((h (make-hash-table :test 'equalp))) (setf (gethash 1 h) 'a (gethash \"K\" h) 'b) "
               "(list (gethash 1.0 h) (gethash 1.0d0 h) (gethash \"k\" h) (gethash 2 h)))"),
            "(A A B NIL)");
  EXPECT_EQ(ev("(append '(1 2) 3)"), "(1 2 . 3)");
  EXPECT_EQ(ev("(append)"), "NIL");
  EXPECT_EQ(ev("(let* ((a (list 1 2)) (b (append a nil))) (setf (car b) 9) (list a b (eq (cdr a) (cdr b))))"),
            "((1 2) (9 2) NIL)");  // all but the last argument are copied
  EXPECT_EQ(ev("(let* ((tail (list 3)) (r (append '(1 2) tail))) (eq (cddr r) tail))"), "T");
  EXPECT_EQ(ev("(list* 1)"), "1");
  EXPECT_EQ(ev("(reverse '(1 2 3))"), "(3 2 1)");
  EXPECT_EQ(ev("(list (null nil) (consp '(1)) (listp nil) (atom 'a) (symbolp 'a) (stringp \"s\"))"), "(T T T T T T)");
  EXPECT_EQ(ev("(member 2 '(1 2 3))"), "(2 3)");
  EXPECT_EQ(ev("(member '(a) '((b) (a) (c)) :test #'equal)"), "((A) (C))");
  EXPECT_EQ(ev("(member '(a) '((b) (a)))"), "NIL");
  EXPECT_EQ(ev("(member 'placingareaeastlefttable1 '(placingAreaEastLeftTable1 b))"), "(PLACINGAREAEASTLEFTTABLE1 B)");
  EXPECT_EQ(ev("(assoc 'b '((a . 1) (b . 2)))"), "(B . 2)");
  EXPECT_EQ(ev("(assoc 2 '((1 x) (2 y)) :key #'identity)"), "(2 Y)");
  EXPECT_EQ(ev("(assoc \"b\" '((\"a\" . 1) (\"b\" . 2)) :test #'string=)"), "(\"b\" . 2)");
  EXPECT_EQ(ev("(mapcar #'+ '(1 2 3) '(10 20))"), "(11 22)");
  EXPECT_EQ(ev("(mapcan (lambda (x) (list x x)) '(1 2))"), "(1 1 2 2)");
  EXPECT_EQ(ev("(apply #'max 1 '(5 3))"), "5");
  EXPECT_EQ(ev("(copy-tree '((a) b))"), "((A) B)");
  EXPECT_EQ(ev("(intersection '(a b c) '(c a))"), "(C A)");
  EXPECT_EQ(ev("(set-difference '(a b c) '(b))"), "(C A)");
  EXPECT_EQ(ev("(union '(a d) '(b c))"), "(D A B C)");
  EXPECT_EQ(ev("(adjoin 1 '(1 2))"), "(1 2)");
  EXPECT_EQ(ev("(getf '(:a 1 :b 2) :b)"), "2");
}

TEST(LispFunctions, Sequences) {
  EXPECT_EQ(ev("(remove-if #'evenp '(1 2 3 4))"), "(1 3)");
  EXPECT_EQ(ev("(remove-if-not #'evenp '(1 2 3 4))"), "(2 4)");
  EXPECT_EQ(ev("(remove 'a '(a b a c))"), "(B C)");
  EXPECT_EQ(ev("(remove-duplicates '(a b a c))"), "(B A C)");
  EXPECT_EQ(ev("(remove-duplicates '(a b a c) :from-end t)"), "(A B C)");
  EXPECT_EQ(ev("(delete-duplicates (list '(1) '(2) '(1)) :test #'equal)"), "((2) (1))");
  EXPECT_EQ(ev("(find 3 '(1 2 3 4))"), "3");
  EXPECT_EQ(ev("(find-if #'evenp '(1 3 4 6))"), "4");
  EXPECT_EQ(ev("(find 'b '((a 1) (b 2)) :key #'car)"), "(B 2)");
  EXPECT_EQ(ev("(position 'c '(a b c))"), "2");
  EXPECT_EQ(ev("(position-if #'minusp '(1 -2 3 -4) :from-end t)"), "3");
  EXPECT_EQ(ev("(count-if #'evenp '(1 2 4))"), "2");
  EXPECT_EQ(ev("(sort (list 3 1 2) #'<)"), "(1 2 3)");
  EXPECT_EQ(ev("(stable-sort (list '(b 2) '(a 1) '(c 1)) #'< :key #'second)"), "((A 1) (C 1) (B 2))");
  EXPECT_EQ(ev("(sort (list 3 1 2) #'>)"), "(3 2 1)");
  EXPECT_EQ(ev("(list (some #'evenp '(1 2)) (every #'evenp '(2 4)) (notany #'evenp '(1 3)))"), "(T T T)");
  EXPECT_EQ(ev("(reduce #'+ '(1 2 3 4))"), "10");
  EXPECT_EQ(ev("(reduce #'cons '(1 2 3) :initial-value nil)"), "(((NIL . 1) . 2) . 3)");
  EXPECT_EQ(ev("(subseq '(a b c d) 1 3)"), "(B C)");
  EXPECT_EQ(ev("(length \"hello\")"), "5");
  EXPECT_EQ(ev("(elt '(a b c) 1)"), "B");
}

TEST(LispFunctions, SymbolsStringsHashTables) {
  EXPECT_EQ(ev("(intern \"Hello\")"), "|Hello|");
  EXPECT_EQ(ev("(eq (intern \"ABC\") 'abc)"), "T");
  EXPECT_EQ(ev("(intern (format nil \"~A~A\" 'holding 3))"), "HOLDING3");
  EXPECT_EQ(ev("(symbol-name 'foo)"), "\"FOO\"");
  EXPECT_EQ(ev("(string-upcase \"abc\")"), "\"ABC\"");
  EXPECT_EQ(ev("(concatenate 'string \"ab\" \"cd\")"), "\"abcd\"");
  EXPECT_EQ(ev("(concatenate 'list '(1) '(2))"), "(1 2)");
  EXPECT_EQ(ev("(list (string= \"a\" \"a\") (string= \"a\" \"A\") (string-equal \"a\" \"A\"))"), "(T NIL T)");
  EXPECT_EQ(ev("(list (equal \"ab\" \"ab\") (eq 'a 'a) (equal '(1 (2)) '(1 (2))) (equalp \"AB\" \"ab\"))"), "(T T T T)");
  EXPECT_EQ(ev("(let ((h (make-hash-table :test #'equal))) (setf (gethash '(a) h) 1 (gethash '(b) h) 2) "
               "(remhash '(a) h) (list (gethash '(a) h) (gethash '(b) h) (hash-table-count h)))"),
            "(NIL 2 1)");
  EXPECT_EQ(ev("(let ((h (make-hash-table)) (keys nil)) (setf (gethash 'x h) 1 (gethash 'y h) 2 (gethash 'z h) 3) "
               "(maphash (lambda (k v) (push (cons k v) keys)) h) (reverse keys))"),
            "((X . 1) (Y . 2) (Z . 3))");
  EXPECT_EQ(ev("(let ((h (make-hash-table))) (setf (gethash 1.5d0 h) 'a) (gethash 1.5d0 h))"), "A");
  EXPECT_EQ(ev("(eval '(+ 1 2))"), "3");
  EXPECT_EQ(ev("(eval (list '* 2 3))"), "6");
  EXPECT_EQ(ev("(list (typep 1 'integer) (typep 1.0 'single-float) (typep 'a 'symbol))"), "(T T T)");
  EXPECT_EQ(ev("(merge-pathnames \"domain.pddl\" \"/data/x/problem.lisp\")"), "\"/data/x/domain.pddl\"");
}

TEST(LispFunctions, HostFunctionsAndSpecials) {
  Interpreter in;
  in.define_function(intern("QUERY-CURRENT-STATE"), [](std::span<const Value> args, sc::SourceLoc) {
    return list({list({args[0], sym("A")}), list({args[0], sym("B")})});
  });
  EXPECT_EQ(eval_text(in, "(mapcar #'second (query-current-state 'waypoint))"), "(A B)");
  std::vector<std::string> seen;
  in.define_special(intern("DEFDOMAIN"), [&](Value form, sc::SourceLoc) {
    seen.push_back(print(form));
    return car(cdr(form));
  });
  EXPECT_EQ(eval_text(in, "(defun define-blocks-domain () (let ((*define-silently* t)) (defdomain blocks ((:operator (!a ?x))))))"),
            "DEFINE-BLOCKS-DOMAIN");
  EXPECT_TRUE(seen.empty());
  EXPECT_EQ(eval_text(in, "(eval-when (:load-toplevel :execute) (define-blocks-domain))"), "BLOCKS");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], "(DEFDOMAIN BLOCKS ((:OPERATOR (!A ?X))))");
  in.set_global(intern("*LOAD-TRUENAME*"), Heap::global().string("/p/dir/file.lisp"));
  EXPECT_EQ(eval_text(in, "(merge-pathnames \"d.pddl\" (or *compile-file-truename* *load-truename*))"), "\"/p/dir/d.pddl\"");
  ASSERT_TRUE(in.global(intern("*LOAD-TRUENAME*")).has_value());
  EXPECT_FALSE(in.global(intern("*NEVER-SET*")).has_value());
  EXPECT_TRUE(in.fboundp(intern("DEFINE-BLOCKS-DOMAIN")));
  EXPECT_THROW(in.define_function(intern("CAR"), [](std::span<const Value>, sc::SourceLoc) { return NIL; }), sc::Error);
  Value args[] = {Value::fixnum(2), Value::fixnum(1)};
  EXPECT_EQ(in.funcall(Heap::global().function(intern(">")), args), T);
  EXPECT_EQ(in.funcall(sym("<"), args), NIL);
}
