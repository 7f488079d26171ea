// The SHOP hot-path compiler: running a compiled form with slot values must behave exactly
// like substituting the values into the form and evaluating it (SHOP's semantics).
#include <gtest/gtest.h>

#include <random>

#include "eval_helpers.hpp"

using namespace sc::lisp;
using sc::lisp::testing::read_one;

namespace {

// ?X -> 0, ?Y -> 1, ?Z -> 2; every other variable is unbound (no slot).
std::optional<uint32_t> three_slots(SymbolId id) {
  const std::string& n = SymbolTable::global().name(id);
  if (n == "?X") return 0;
  if (n == "?Y") return 1;
  if (n == "?Z") return 2;
  return std::nullopt;
}

// SHOP's reference semantics: replace the bound variables by their values, then EVAL.
Value substitute(Value form, const Value* slots) {
  if (form.is_symbol()) {
    auto slot = three_slots(form.as_symbol());
    return slot ? slots[*slot] : form;
  }
  if (!form.is_cons()) return form;
  return Heap::global().cons(substitute(as_cons(form).car, slots), substitute(as_cons(form).cdr, slots), as_cons(form).car_loc);
}

// The value (PRIN1) or the error message of one way of evaluating.
template <typename F>
std::string outcome(F&& f) {
  try {
    return print(f());
  } catch (const sc::Error& e) {
    return std::string("error: ") + e.what();
  }
}

}  // namespace

TEST(LispCompiler, SlotsInEvaluatedAndQuotedPositions) {
  Interpreter in;
  Value slots[3] = {Value::fixnum(2), sym("B"), list({sym("A"), Value::fixnum(1)})};
  auto run = [&](const char* src) { return outcome([&] { return in.run(in.compile(read_one(src), three_slots), slots); }); };
  EXPECT_EQ(run("(< ?x 3)"), "T");
  EXPECT_EQ(run("(+ ?x 1)"), "3");
  EXPECT_EQ(run("'?y"), "B");
  EXPECT_EQ(run("'(p ?x (q ?y))"), "(P 2 (Q B))");
  EXPECT_EQ(run("(list '?z (length '?z))"), "((A 1) 2)");
  EXPECT_EQ(run("?y"), "error: The variable B is unbound");
  EXPECT_EQ(run("?z"), "error: The function A is undefined");
  EXPECT_EQ(run("'?w"), "?W");
  EXPECT_EQ(run("(+ ?w 1)"), "error: The variable ?W is unbound");
  EXPECT_EQ(run("(mapcar (lambda (e) (+ e ?x)) '(1 2 3))"), "(3 4 5)");
  EXPECT_EQ(run("(mapcar (lambda (e) (list e '?y)) '(1 2))"), "((1 B) (2 B))");
  EXPECT_EQ(run("(call + ?x 1)"), "3");
  EXPECT_EQ(run("(let ((k (* ?x 10))) (+ k ?x))"), "22");
  // A global variable named by a slot's value is evaluated, as EVAL of the substituted form would.
  sc::lisp::testing::eval_text(in, "(defparameter b 42)");
  EXPECT_EQ(run("?y"), "42");
}

TEST(LispCompiler, ConstantsAndSlotCounts) {
  Interpreter in;
  CompiledForm c = in.compile(read_one("'(a b)"), three_slots);
  EXPECT_TRUE(c.is_constant());
  EXPECT_EQ(print(c.constant_value()), "(A B)");
  EXPECT_TRUE(in.compile(read_one("42"), three_slots).is_constant());
  CompiledForm d = in.compile(read_one("(max ?x ?z)"), three_slots);
  EXPECT_FALSE(d.is_constant());
  EXPECT_EQ(d.slots_needed(), 3u);
  EXPECT_EQ(in.compile(read_one("(+ 1 2)"), three_slots).slots_needed(), 0u);
}

TEST(LispCompiler, AgreesWithSubstitutionOnRandomValues) {
  Interpreter in;
  sc::lisp::testing::eval_text(in, "(defun helper (a b) (if (> a b) (- a b) (list a b)))");
  const char* forms[] = {
      "(< ?x ?y)", "(+ ?x ?y ?z)", "(* ?x ?y)", "(- ?x ?y)", "(/ ?x ?y)", "(max ?x ?y ?z)", "(min ?x ?y)",
      "(+ (max ?x ?y) 0.01)", "(float (/ ?x ?y))", "(if (> ?x ?y) ?x ?y)", "(>= ?x (* ?y ?z))", "(= ?x ?y)",
      "(helper ?x ?y)", "(list '?x '?y)", "(eql '?x '?y)", "(equal '(a ?x) '(a ?y))", "(1+ ?x)",
      "(call <= (call + ?x ?y) ?z)", "(and (numberp ?x) (< ?x 0))", "(cons ?x '?y)", "(floor ?x ?y)",
      "(let* ((s (+ ?x ?y)) (d (- s ?z))) (list s d))", "(member '?x '(1 2 3))", "(eval (if (< ?x ?y) ?x ?y))"};
  std::mt19937 rng(12345);
  auto random_value = [&]() -> Value {
    switch (rng() % 5) {
      case 0: return Value::fixnum(static_cast<int64_t>(rng() % 21) - 10);
      case 1: return Value::single(static_cast<float>(rng() % 1000) / 8.0f - 50.0f);
      case 2: return Heap::global().make_double(static_cast<double>(rng() % 1000) / 7.0);
      case 3: return Heap::global().ratio(static_cast<int64_t>(rng() % 9) + 1, static_cast<int64_t>(rng() % 5) + 2);
      default: return Value::fixnum(static_cast<int64_t>(rng() % 3));
    }
  };
  for (const char* src : forms) {
    Value form = read_one(src);
    CompiledForm compiled = in.compile(form, three_slots);
    for (int trial = 0; trial < 50; ++trial) {
      Value slots[3] = {random_value(), random_value(), random_value()};
      std::string expected = outcome([&] { return in.eval(substitute(form, slots)); });
      std::string got = outcome([&] { return in.run(compiled, slots); });
      ASSERT_EQ(got, expected) << src << " with " << print(slots[0]) << " " << print(slots[1]) << " " << print(slots[2]);
    }
  }
}

TEST(LispCompiler, RunDoesNotConsForArithmetic) {
  Interpreter in;
  CompiledForm c = in.compile(read_one("(and (< ?x 100) (>= (+ ?x ?y) ?z))"), three_slots);
  Value slots[3] = {Value::fixnum(5), Value::fixnum(7), Value::fixnum(3)};
  size_t before = Heap::global().bytes_allocated();
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(in.run(c, slots), T);
  EXPECT_EQ(Heap::global().bytes_allocated(), before);
}
