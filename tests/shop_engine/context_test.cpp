// Planner contexts (lisp/context.hpp): each context has its own symbol table, sources and heap,
// so two contexts in one process must plan as the CLI does (which plans in the process's
// default context), keep their names apart, release them when dropped, and plan on two
// threads at once as one after the other. The first test must run first in its process: it
// interns many names in a context before anything else has run, so any id a static caches
// from that context would be wrong in the next one (whose plans would then differ).
// ThreadSanitizer: docs/library.md.
#include <gtest/gtest.h>
#include <malloc.h>

#include <array>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "lisp/context.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "tests/shop_engine/suite_files.hpp"

namespace sc::shop::testing {
namespace {

namespace fs = std::filesystem;

struct Suite {
  std::vector<fs::path> files;
  fs::path expected_dir;  // <problem>.plan per problem
};

Suite restaurant() {
  const fs::path dir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  return Suite{restaurant_files(dir), dir / "expected"};
}

std::optional<Suite> race() {
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/shop3/race";
  if (!fs::exists(dir / "shop2_domain.lisp")) return std::nullopt;
  return Suite{{dir / "shop2_domain.lisp", dir / "race_problems_expanded.lisp"}, dir / "plans"};
}

// Loads `suite` in the calling thread's current context and plans each problem `rounds` times;
// the first plans by problem, in file order, with the expected plan of each ("" when the
// problem has no expected file). A plan that differs between rounds is reported as "unstable".
struct Planned {
  std::vector<std::string> plans, expected;
};
Planned plan_suite(const Suite& suite, int rounds = 1) {
  const WarningCollector quiet;
  lisp::Interpreter interpreter;
  Loader loader(&interpreter);
  for (const fs::path& f : suite.files) loader.load_file(f.string());
  Planned out;
  for (const Problem& p : loader.problems()) {
    Planner planner(loader.domain_for(p), interpreter);
    std::string plan = first_plan(planner, p);
    for (int r = 1; r < rounds; ++r)
      if (first_plan(planner, p) != plan) plan = "unstable";
    out.plans.push_back(plan);
    const fs::path e = suite.expected_dir / (lower(lisp::symbol_name(Value::symbol(p.name))) + ".plan");
    out.expected.push_back(fs::exists(e) ? expected_actions(e) : "");
  }
  return out;
}

void expect_as_expected(const Planned& p, const std::string& where) {
  ASSERT_FALSE(p.plans.empty()) << where;
  for (size_t i = 0; i < p.plans.size(); ++i) {
    ASSERT_FALSE(p.expected[i].empty()) << where << ": problem " << i << " has no expected plan";
    EXPECT_EQ(p.plans[i], p.expected[i]) << where << ": problem " << i;
  }
}

// Lisp that uses every name whose id a static caches: the special forms, lambda-list keywords,
// the evaluator's fast calls and the sequence functions' keyword arguments. If a static kept
// an id of the context that first ran it, another context would compile these forms as calls
// of other functions (or of none).
constexpr const char* kEveryCachedName = R"(
(defmacro twice (&body body) `(progn ,@body ,@body))
(defun opt (a &optional (b 2) &rest r) (list a b r))
(defun keys (&key (x 1) y &allow-other-keys) (list x y))
(defun aux (a &aux (b (* a 2))) (declare (ignorable a)) b)
(defvar *v* 0)
(defparameter *p* 10)
(defun classify (n) (cond ((< n 0) 'neg) ((= n 0) 'zero) (t (case n (1 'one) (otherwise 'many)))))
(defun sum-to (n) (let ((s 0)) (dotimes (i n) (incf s i)) s))
(list
  (if (> 2 1) 'yes 'no) (when (>= 2 2) 'w) (unless (<= 3 2) 'u) (and 1 2) (or nil 3)
  (classify -1) (classify 0) (classify 1) (classify 5) (ecase 2 (1 'a) (2 'b))
  (prog1 1 2) (prog2 1 2 3) (the fixnum 4)
  (let ((x 1)) (setq x (1+ x)) (setf x (1- (* x 10))) x)
  (block b (return-from b 7) 8) (dolist (e '(1 2 3)) (when (= e 2) (return e)))
  (opt 1) (opt 1 3 4 5) (keys :y 2) (keys :x 5 :z 6 :allow-other-keys t) (aux 3)
  (let* ((a 1) (b (+ a 1))) (list a b))
  (flet ((f (x) (* x x))) (f 3)) (labels ((fact (n) (if (<= n 1) 1 (* n (fact (1- n)))))) (fact 5))
  (destructuring-bind (a (b &optional c) &rest d) '(1 (2) 3 4) (list a b c d))
  (multiple-value-bind (q) (floor 7 2) q)
  (let ((x 0)) (unwind-protect (setq x 1) (setq x (+ x 1))) x)
  (let ((l (list 1))) (push 0 l) (pushnew 1 l) (pushnew 5 l) (pop l) l)
  (let ((n 5)) (decf n 2) n)
  (sum-to 5) (do ((i 0 (1+ i)) (acc nil (cons i acc))) ((= i 3) acc)) (do* ((i 0 (1+ i)) (j i i)) ((= i 2) j))
  (loop for x in '(1 2 3) collect (* x x))
  (eq 'a 'a) (eql 1 1) (not nil) (null '()) (car '(1 2)) (cdr '(1 2)) (first '(1 2)) (rest '(1 2))
  (second '(1 2 3)) (cadr '(1 2 3)) (third '(1 2 3)) (caddr '(1 2 3)) (equal '(1 (2)) '(1 (2)))
  (aref (vector 1 2 3) 1) (intern (format nil "~A-~A" 'ab 1)) (format nil "~A" (- 5 3))
  (member 2 '(1 2 3) :test #'=) (find 2 '((1) (2)) :key #'car) (position 1 '(1 0 1) :from-end t)
  (reduce #'+ '(1 2) :initial-value 10) (remove 1 '(1 2 1) :test-not #'eql)
  (twice (incf *v*)) *v* *p*
  (funcall (lambda (x) (+ x 1)) 1) (funcall #'car '(9)) `(1 ,(+ 1 1) ,@(list 3)) (quote q))
)";
// What kEveryCachedName gives, checked by hand.
constexpr const char* kEveryCachedNameValue =
    "(YES W U 2 3 NEG ZERO ONE MANY B 1 2 4 19 7 2 (1 2 NIL) (1 3 (4 5)) (1 2) (5 NIL) 6 (1 2) 9 120 (1 2 NIL (3 4)) "
    "3 2 (0 1) 3 10 (2 1 0) 2 (1 4 9) T T T T 1 (2) 1 (2) 2 2 3 3 T 2 AB-1 \"2\" (2 3) (2) 2 13 (1 1) 2 2 10 2 9 (1 2 3) Q)";

std::string evaluate_every_cached_name() {
  lisp::Interpreter interpreter;
  Value last = lisp::NIL;
  for (const auto& f : parsers::read_lisp_string("cached.lisp", kEveryCachedName)) last = interpreter.eval(f.value, f.loc);
  return lisp::print(last);
}

// Interns `n` names that no domain uses, so the names interned after them get other ids than
// in a fresh context.
void intern_other_names(size_t n) {
  for (size_t i = 0; i < n; ++i) lisp::intern(fmt::format("UNRELATED-NAME-{}", i));
}

TEST(PlannerContexts, AFreshContextAfterOneWithManyOtherNamesPlansAsTheCli) {
  std::vector<Suite> suites{restaurant()};
  if (auto r = race()) suites.push_back(*r);
  std::vector<Planned> first;
  {
    lisp::Context a;
    const lisp::ContextScope scope(a);
    intern_other_names(5000);
    EXPECT_EQ(evaluate_every_cached_name(), kEveryCachedNameValue) << "context A";
    for (const Suite& s : suites) first.push_back(plan_suite(s));
  }
  lisp::Context b;
  const lisp::ContextScope scope(b);
  EXPECT_EQ(evaluate_every_cached_name(), kEveryCachedNameValue) << "context B";
  for (size_t i = 0; i < suites.size(); ++i) {
    expect_as_expected(first[i], "context A");
    const Planned second = plan_suite(suites[i]);
    expect_as_expected(second, "context B");
    EXPECT_EQ(second.plans, first[i].plans);
  }
  if (suites.size() == 1) GTEST_SKIP() << "RACE (../shared/oracle/shop3/race) absent: restaurant only";
}

TEST(PlannerContexts, TheDefaultContextPlansAsTheOthers) {
  EXPECT_EQ(evaluate_every_cached_name(), kEveryCachedNameValue) << "default context";
  const Planned in_default = plan_suite(restaurant());
  expect_as_expected(in_default, "default context");
  lisp::Context c;
  const lisp::ContextScope scope(c);
  EXPECT_EQ(plan_suite(restaurant()).plans, in_default.plans);
}

TEST(PlannerContexts, ANameOfOneContextIsNotInAnother) {
  lisp::Context a, b;
  lisp::SymbolId in_a = 0;
  {
    const lisp::ContextScope scope(a);
    in_a = lisp::intern("ONLY-IN-CONTEXT-A");
    EXPECT_EQ(&lisp::SymbolTable::global(), &a.symbols());
    EXPECT_EQ(&SourceManager::global(), &a.sources());
    EXPECT_EQ(&lisp::Heap::global(), &a.heap());
    const uint32_t file = SourceManager::global().add("a.lisp", "(a)");
    EXPECT_EQ(a.sources().file(file).path, "a.lisp");
    {
      // Scopes nest, and the outer one is back when the inner ends.
      const lisp::ContextScope inner(b);
      EXPECT_EQ(&lisp::SymbolTable::global(), &b.symbols());
    }
    EXPECT_EQ(&lisp::SymbolTable::global(), &a.symbols());
  }
  EXPECT_EQ(a.symbols().find("ONLY-IN-CONTEXT-A"), in_a);
  EXPECT_EQ(b.symbols().find("ONLY-IN-CONTEXT-A"), ~0u);
  EXPECT_EQ(lisp::SymbolTable::global().find("ONLY-IN-CONTEXT-A"), ~0u);  // the default context
  EXPECT_EQ(b.sources().size(), 1u);  // only id 0, "no file"
  // The well-known names are at the same ids in every table, and only they pass well_known().
  EXPECT_EQ(a.symbols().well_known_end(), b.symbols().well_known_end());
  for (lisp::SymbolId id = 0; id < a.symbols().well_known_end(); ++id) {
    EXPECT_EQ(a.symbols().name(id), b.symbols().name(id));
    EXPECT_EQ(lisp::SymbolTable::global().name(id), a.symbols().name(id));
  }
  EXPECT_EQ(lisp::well_known("LAMBDA"), a.symbols().find("LAMBDA"));
  EXPECT_THROW(lisp::well_known("ONLY-IN-CONTEXT-A"), std::logic_error);
  EXPECT_THROW(lisp::well_known("NOT-A-NAME-ANYWHERE"), std::logic_error);
}

constexpr int kSteps = 10;

// Loads and plans round `round` in a context of its own; the last step as printed.
std::string plan_generated_in_a_context(long round) {
  lisp::Context context;
  const lisp::ContextScope scope(context);
  const WarningCollector quiet;
  lisp::Interpreter interpreter;
  Loader loader(&interpreter);
  loader.load_text(fmt::format("gen-{}.lisp", round), generated_domain(round, kSteps));
  if (loader.problems().size() != 1) return "no problem";
  Planner planner(loader.domain_for(loader.problems().front()), interpreter);
  const PlanResult r = planner.plan(loader.problems().front(), {});
  if (r.plans.size() != 1 || r.plans[0].steps.size() != static_cast<size_t>(kSteps)) return "not the plan";
  return lisp::print(r.plans[0].steps.back().action);
}

TEST(PlannerContexts, DroppingAContextReleasesItsNames) {
  const size_t default_symbols = lisp::SymbolTable::global().size();
  const uint32_t default_sources = SourceManager::global().size();
  constexpr long kRounds = 600;
  size_t malloc_at_middle = 0;
  for (long round = 0; round < kRounds; ++round) {
    ASSERT_EQ(plan_generated_in_a_context(round), fmt::format("(!STEP-{}-{} OBJ-{})", round, kSteps - 1, round));
    if (round == kRounds / 2) malloc_at_middle = mallinfo2().uordblks;
  }
  // Nothing of the rounds is in the default context.
  EXPECT_EQ(lisp::SymbolTable::global().size(), default_symbols);
  EXPECT_EQ(SourceManager::global().size(), default_sources);
  EXPECT_EQ(lisp::SymbolTable::global().find("GEN-7"), ~0u);
#if defined(__SANITIZE_ADDRESS__)
  static_cast<void>(malloc_at_middle);
  GTEST_SKIP() << "memory is not measured under AddressSanitizer";
#else
  // Each round's 36 new names cost the process-wide table about 110 bytes each (4 KB a round)
  // before contexts; malloc's bytes in use may now grow by no more than a few bytes a round.
  const double per_round =
      (static_cast<double>(mallinfo2().uordblks) - static_cast<double>(malloc_at_middle)) / (kRounds - kRounds / 2 - 1);
  EXPECT_LT(per_round, 64.0) << "malloc's bytes in use grew by " << per_round << " a round";
#endif
}

// Two threads, each in a context of its own (the second after interning other names, so its
// ids differ), load and plan the same suites kRounds times: every plan is the serial one.
TEST(PlannerContexts, TwoThreadsEachInAContextOfItsOwnPlanAsSerial) {
  std::vector<Suite> suites{restaurant()};
  if (auto r = race()) suites.push_back(*r);
  constexpr int kRounds = 10;
  std::array<std::vector<Planned>, 2> planned;
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      lisp::Context context;
      const lisp::ContextScope scope(context);
      if (t == 1) intern_other_names(3000);
      for (const Suite& s : suites) planned[t].push_back(plan_suite(s, kRounds));
    });
  }
  for (std::thread& th : threads) th.join();
  for (size_t t = 0; t < 2; ++t) {
    ASSERT_EQ(planned[t].size(), suites.size());
    for (const Planned& p : planned[t]) expect_as_expected(p, fmt::format("thread {}", t));
  }
  if (suites.size() == 1) GTEST_SKIP() << "RACE (../shared/oracle/shop3/race) absent: restaurant only";
}

}  // namespace
}  // namespace sc::shop::testing
