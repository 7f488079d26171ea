// Planning the same problem again and again (a robot replanning, a benchmark) must not grow
// the process-wide Lisp heap or the symbol table, must give the same bytes every time, and
// a plan copied out of its result must stay valid after the result is gone.
#include <gtest/gtest.h>

#include <optional>

#include "lisp/printer.hpp"
#include "lisp/value.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

// (deliver) leaves ?pkg unbound in the reduction: the planner makes a task variable for it,
// which the operator's precondition then binds. The tree records the compound task.
const char* const kDomain = R"(
(defdomain d (
  (:operator (!load ?p ?t) ((at ?p) (truck ?t)) ((at ?p)) ((in ?p ?t)))
  (:method (deliver) ((truck ?t)) ((!load ?pkg ?t)))))
(defproblem p d ((at (box 1)) (at (box 2)) (truck t1)) ((deliver) (deliver))))";

std::string printed(const FoundPlan& plan) {
  std::string s;
  for (const PlanStep& step : plan.steps) s += lisp::print(step.action) + " ";
  for (const PlanTreeNode& n : plan.tree.nodes) s += lisp::print(n.task) + " ";
  return s;
}

class RepeatedPlanning : public ::testing::Test {
 protected:
  RepeatedPlanning() { options.record_tree = true; }
  Loaded l = load(kDomain);
  TinyEvaluator ev;
  Planner planner{l.domain, ev};
  PlanOptions options;
};

TEST_F(RepeatedPlanning, NeitherHeapNorSymbolTableGrowsAndOutputIsTheSame) {
  const std::string first = printed(planner.plan(l.problems.at(0), options).plans.at(0));
  EXPECT_EQ(first.rfind("(!LOAD (BOX 2) T1) (!LOAD (BOX 1) T1) ", 0), 0u) << first;

  const size_t heap_bytes = lisp::Heap::global().bytes_allocated();
  const size_t symbols = lisp::SymbolTable::global().size();
  for (int i = 0; i < 100; ++i) {
    PlanResult r = planner.plan(l.problems.at(0), options);
    ASSERT_EQ(r.plans.size(), 1u);
    EXPECT_EQ(printed(r.plans[0]), first);
  }
  EXPECT_EQ(lisp::Heap::global().bytes_allocated(), heap_bytes);
  EXPECT_EQ(lisp::SymbolTable::global().size(), symbols);
}

TEST_F(RepeatedPlanning, ACopiedPlanOutlivesItsResult) {
  std::optional<FoundPlan> kept;
  std::string expected;
  {
    PlanResult r = planner.plan(l.problems.at(0), options);
    expected = printed(r.plans.at(0));
    kept = r.plans.at(0);
  }
  // Planning again reuses the planner's scratch memory; the kept plan has its own.
  planner.plan(l.problems.at(0), options);
  EXPECT_EQ(printed(*kept), expected);
}

// Protections are atoms the search builds (guarded_jobs adds and revokes them, and one of
// them refuses a step): they go with the search, not into the process heap.
TEST(RepeatedPlanningWithProtections, NothingStaysInTheProcessHeap) {
  const Loaded l = load(guarded_jobs("?n"));
  TinyEvaluator ev;
  Planner planner(l.domain, ev);
  const std::string first = first_plan_and_tree(planner, l.problems.at(1));
  EXPECT_EQ(first.rfind("(!GUARD B) (!COVER B C) (!NOTE 7) (!GUARD B) (!COVER B D) (!NOTE 8) ", 0), 0u) << first;
  const size_t heap_bytes = lisp::Heap::global().bytes_allocated();
  for (int i = 0; i < 50; ++i) EXPECT_EQ(first_plan_and_tree(planner, l.problems.at(1)), first);
  EXPECT_EQ(lisp::Heap::global().bytes_allocated(), heap_bytes);
}

}  // namespace
}  // namespace sc::shop::testing
