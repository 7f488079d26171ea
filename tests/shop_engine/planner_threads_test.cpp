// Two threads plan two problems on one shared compiled domain and get the plans that one
// planner after the other gets. Each thread conses in a heap of its own (lisp::HeapScope)
// and plans through its own evaluator; the compiled domain, the symbol table and the data
// read before the threads started are shared. Run it under ThreadSanitizer to see that
// nothing else is shared: cmake -DCMAKE_CXX_FLAGS=-fsanitize=thread, target
// shop_threads_test.
#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "lisp/value.hpp"
#include "shop/engine/compiled.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

// The domain has no Lisp forms (p1's task argument is one, compiled with the problem into
// the thread's own evaluator): a compiled form belongs to the evaluator that compiled it,
// so a domain with forms cannot yet be planned through several evaluators.
const std::string kText = guarded_jobs("?n");

constexpr int kRounds = 200;

TEST(PlannerThreads, TwoThreadsOnOneSharedDomainPlanAsOneAfterTheOther) {
  const Loaded l = load(kText);
  TinyEvaluator compiling;
  const std::shared_ptr<const engine::CompiledDomain> shared = Planner::compile(l.domain, compiling);
  std::array<std::string, 2> serial;
  for (size_t i = 0; i < 2; ++i) {
    TinyEvaluator ev;
    Planner planner(shared, ev);
    serial[i] = first_plan_and_tree(planner, l.problems.at(i));
  }
  // Hand-checked (test_support.hpp): a goes onto b; b onto c, then onto d.
  EXPECT_EQ(serial[0].rfind("(!GUARD A) (!COVER A B) (!NOTE 3) ", 0), 0u) << serial[0];
  EXPECT_EQ(serial[1].rfind("(!GUARD B) (!COVER B C) (!NOTE 7) (!GUARD B) (!COVER B D) (!NOTE 8) ", 0), 0u)
      << serial[1];

  std::array<std::vector<std::string>, 2> threaded;
  std::vector<std::thread> threads;
  for (size_t i = 0; i < 2; ++i) {
    threads.emplace_back([&, i] {
      lisp::Heap heap;
      lisp::HeapScope scope(heap);
      TinyEvaluator ev;
      Planner planner(shared, ev);
      for (int round = 0; round < kRounds; ++round) threaded[i].push_back(first_plan_and_tree(planner, l.problems.at(i)));
    });
  }
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(threaded[i].size(), size_t{kRounds});
    for (int round = 0; round < kRounds; ++round) EXPECT_EQ(threaded[i][round], serial[i]) << "p" << i + 1 << " round " << round;
  }
}

// The heap a thread conses in is the innermost scope's, and the process heap again after it.
TEST(PlannerThreads, HeapScopeSelectsTheThreadsHeap) {
  lisp::Heap& process = lisp::Heap::global();
  lisp::Heap mine;
  {
    lisp::HeapScope scope(mine);
    EXPECT_EQ(&lisp::Heap::global(), &mine);
    const size_t before = mine.bytes_allocated();
    (void)lisp::list({lisp::T, lisp::T});
    EXPECT_GT(mine.bytes_allocated(), before);
    std::thread other([&] { EXPECT_EQ(&lisp::Heap::global(), &process); });
    other.join();
  }
  EXPECT_EQ(&lisp::Heap::global(), &process);
}

}  // namespace
}  // namespace sc::shop::testing
