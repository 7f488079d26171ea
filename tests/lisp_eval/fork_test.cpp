// Interpreter::fork: a fork starts with its origin's definitions and global values, keeps
// its own values from then on, and runs the origin's compiled forms with its own state, also
// on another thread at the same time as another fork. Expected values are worked out by hand.
#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "eval_helpers.hpp"

using sc::lisp::CompiledForm;
using sc::lisp::Heap;
using sc::lisp::HeapScope;
using sc::lisp::Interpreter;
using sc::lisp::SymbolId;
using sc::lisp::Value;
using sc::lisp::testing::eval_text;
using sc::lisp::testing::read_one;

namespace {

constexpr const char* kCounter =
    "(defvar *count* 0) (defun bump () (incf *count*)) (defmacro twice (f) `(progn ,f ,f))";

// `text` compiled on `in` with the SHOP variable ?X in slot 0.
CompiledForm compile_with_x(Interpreter& in, const std::string& text) {
  const SymbolId x = sc::lisp::intern("?X");
  return in.compile(read_one(text), [x](SymbolId v) -> std::optional<uint32_t> {
    if (v == x) return 0;
    return std::nullopt;
  });
}

TEST(LispFork, SeesTheOriginsDefinitionsAndKeepsItsOwnGlobals) {
  Interpreter origin;
  eval_text(origin, kCounter);
  eval_text(origin, "(bump)");
  const std::unique_ptr<Interpreter> fork = origin.fork();
  EXPECT_EQ(eval_text(*fork, "*count*"), "1");
  EXPECT_EQ(eval_text(*fork, "(twice (bump))"), "3");
  EXPECT_EQ(eval_text(origin, "*count*"), "1");
  EXPECT_EQ(eval_text(origin, "(bump)"), "2");
  EXPECT_EQ(eval_text(*fork, "*count*"), "3");
  // A function defined on the fork is the fork's only.
  eval_text(*fork, "(defun only-here () 7)");
  EXPECT_EQ(eval_text(*fork, "(only-here)"), "7");
  EXPECT_FALSE(origin.fboundp(sc::lisp::intern("ONLY-HERE")));
}

// (let ((*count* ...)) ...) binds dynamically on the fork that runs it, and a form compiled
// on the origin reads the SHOP slots handed to the fork's run().
TEST(LispFork, RunsTheOriginsCompiledFormsWithItsOwnState) {
  Interpreter origin;
  eval_text(origin, kCounter);
  eval_text(origin, "(defun depth (n) (if (= n 0) *count* (let ((*count* (+ *count* n))) (depth (1- n)))))");
  const CompiledForm form = compile_with_x(origin, "(list (depth ?x) (intern (format nil \"N~A\" ?x)))");
  const std::unique_ptr<Interpreter> fork = origin.fork();
  eval_text(*fork, "(setq *count* 100)");
  const Value four[1] = {Value::fixnum(4)};
  // 100 + 4 + 3 + 2 + 1 on the fork, 0 + 10 on the origin; *count* is unchanged after it.
  EXPECT_EQ(sc::lisp::print(fork->run(form, four)), "(110 N4)");
  EXPECT_EQ(sc::lisp::print(origin.run(form, four)), "(10 N4)");
  EXPECT_EQ(eval_text(*fork, "*count*"), "100");
}

// Two forks on two threads run the origin's forms at once (under ThreadSanitizer too): each
// gets what one interpreter alone gets, and they intern fresh names concurrently.
TEST(LispFork, TwoForksOnTwoThreadsGetTheSerialResults) {
  Interpreter origin;
  eval_text(origin, kCounter);
  eval_text(origin, "(defun name-of (i) (bump) (intern (format nil \"FORK-NAME-~A-~A\" i (mod *count* 7))))");
  const CompiledForm form = compile_with_x(origin, "(name-of ?x)");
  constexpr int kCalls = 3000;
  auto run_all = [&](Interpreter& in) {
    std::vector<Value> names;
    for (int i = 0; i < kCalls; ++i) {
      const Value arg[1] = {Value::fixnum(i)};
      names.push_back(in.run(form, arg));
    }
    return names;
  };
  std::array<std::unique_ptr<Interpreter>, 3> forks{origin.fork(), origin.fork(), origin.fork()};
  const std::vector<Value> serial = run_all(*forks[2]);
  EXPECT_EQ(sc::lisp::print(serial[9]), "FORK-NAME-9-3");  // the tenth call: *count* 10, 10 mod 7
  std::array<std::vector<Value>, 2> threaded;
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      Heap heap;
      HeapScope scope(heap);
      threaded[t] = run_all(*forks[t]);
    });
  }
  for (std::thread& th : threads) th.join();
  EXPECT_EQ(threaded[0], serial);
  EXPECT_EQ(threaded[1], serial);
  EXPECT_EQ(eval_text(origin, "*count*"), "0");
}

}  // namespace
