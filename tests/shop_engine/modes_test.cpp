// :which modes, branch and bound, limits, plan trees and replay.
#include <gtest/gtest.h>

#include <map>

#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "support/diagnostic.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

using W = PlanOptions::Which;

// (t) has a deep reduction first (3 steps, cost 3.0) and a shallow one (1 step, cost 5).
const char* kChoice = R"(
(defdomain d (
  (:operator (!a) () () ())
  (:operator (!b) () () ())
  (:operator (!c) () () ())
  (:operator (!big) () () () 5)
  (:method (t) () ((!a) (!b) (!c)))
  (:method (t) () ((!big)))))
(defproblem p d () ((t)))
)";

TEST(Modes, FirstAndAll) {
  EXPECT_EQ(plans(kChoice, W::First), (std::vector<std::string>{"(!A) (!B) (!C)"}));
  EXPECT_EQ(plans(kChoice, W::All), (std::vector<std::string>{"(!A) (!B) (!C)", "(!BIG)"}));
}

TEST(Modes, ShallowestKeepsTheShallowestPlan) {
  EXPECT_EQ(plans(kChoice, W::Shallowest), (std::vector<std::string>{"(!BIG)"}));
  EXPECT_EQ(plans(kChoice, W::AllShallowest), (std::vector<std::string>{"(!BIG)"}));
}

TEST(Modes, IterativeDeepening) {
  EXPECT_EQ(plans(kChoice, W::IdFirst), (std::vector<std::string>{"(!BIG)"}));
  EXPECT_EQ(plans(kChoice, W::IdAll), (std::vector<std::string>{"(!BIG)", "(!A) (!B) (!C)"}));
}

TEST(Modes, OptimizeCostFindsTheCheapest) {
  PlanOptions o;
  o.optimize_cost = true;
  PlanResult r;
  EXPECT_EQ(plans(kChoice, W::First, &r, o), (std::vector<std::string>{"(!A) (!B) (!C)"}));
  EXPECT_EQ(r.plans[0].total_cost, Value::single(3.0f));
  const char* cheap_second = R"(
(defdomain d (
  (:operator (!a) () () () 7)
  (:operator (!big) () () () 5)
  (:method (t) () ((!a)))
  (:method (t) () ((!big)))))
(defproblem p d () ((t)))
)";
  EXPECT_EQ(plans(cheap_second, W::First, nullptr, o), (std::vector<std::string>{"(!BIG)"}));
}

TEST(Modes, NodeLimitStopsTheSearch) {
  const char* loop = R"(
(defdomain d (
  (:operator (!step) () () ())
  (:method (forever) () ((!step) (forever)))))
(defproblem p d () ((forever)))
)";
  PlanOptions o;
  o.limits.nodes = 1000;
  EXPECT_THROW(plans(loop, W::First, nullptr, o), sc::LimitReached);
}

TEST(Modes, DeepRecursionDoesNotOverflow) {
  const char* count = R"(
(defdomain d (
  (:operator (!dec ?n) ((n ?n)) ((n ?n)) ((n (call - ?n 1))))
  (:operator (!tick ?n ?m) ((n ?n)) ((n ?n)) ((n ?m)))
  (:method (down) ((n 0)) () ((n ?k) (assign ?m (- ?k 1))) ((!tick ?k ?m) (down)))))
(defproblem p d ((n 20000)) ((down)))
)";
  PlanResult r;
  auto p = plans(count, W::First, &r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(r.plans[0].steps.size(), 20000u);
}

TEST(Modes, PlanTreeRecordsReductions) {
  PlanOptions o;
  o.record_tree = true;
  PlanResult r;
  plans(kChoice, W::First, &r, o);
  const PlanTree& t = r.plans.at(0).tree;
  ASSERT_EQ(t.roots.size(), 1u);
  const PlanTreeNode& root = t.nodes[t.roots[0]];
  EXPECT_EQ(root.children.size(), 3u);
  EXPECT_EQ(t.nodes[root.children[2]].step, 2);
}

// The tree of a plan shares one list among equal task values, and a primitive's node shares
// its step's action list (a deep recursion repeats few task values: the tree's memory is
// then its nodes, not a list per node). Values stay what they were: equal content.
TEST(Modes, PlanTreeSharesEqualTaskValues) {
  const char* d = R"(
(defdomain d (
  (:operator (!step ?x) () () ())
  (:method (twice ?x) () ((once ?x) (once ?x)))
  (:method (once ?x) () ((!step ?x)))))
(defproblem p d () ((twice a) (twice a) (once b)))
)";
  PlanOptions o;
  o.record_tree = true;
  PlanResult r;
  ASSERT_EQ(plans(d, W::First, &r, o), (std::vector<std::string>{"(!STEP A) (!STEP A) (!STEP A) (!STEP A) (!STEP B)"}));
  const FoundPlan& plan = r.plans.at(0);
  std::map<std::string, Value> first;  // printed compound task -> the first node's list
  size_t primitives = 0, compounds = 0;
  for (const PlanTreeNode& n : plan.tree.nodes) {
    if (n.step >= 0) {
      ++primitives;
      EXPECT_EQ(n.task, plan.steps[static_cast<size_t>(n.step)].action) << "a primitive's node and its step differ";
      continue;
    }
    ++compounds;
    auto [it, fresh] = first.emplace(lisp::print(n.task), n.task);
    if (!fresh) {
      EXPECT_EQ(it->second, n.task) << it->first << " is not shared";
    }
  }
  EXPECT_EQ(primitives, 5u);
  EXPECT_EQ(compounds, 7u);     // 2 (TWICE A), 4 (ONCE A), (ONCE B)
  EXPECT_EQ(first.size(), 3u);  // one list each
  EXPECT_EQ(plan.tree.roots.size(), 3u);
}

TEST(Replay, ReportsTheFirstFailingAction) {
  const char* d = R"(
(defdomain d (
  (:operator (!pick ?x) ((on-table ?x)) ((on-table ?x)) ((holding ?x)))
  (:operator (!drop ?x) ((holding ?x)) ((holding ?x)) ((on-table ?x)))))
(defproblem p d ((on-table a)) ())
)";
  Loaded l = load(d);
  TinyEvaluator ev;
  Planner planner(l.domain, ev);
  auto act = [](const char* s) { return parsers::read_lisp_string("a", s).at(0).value; };
  ReplayResult ok = planner.replay(l.problems[0], {act("(!pick a)"), act("(!drop a)")});
  EXPECT_TRUE(ok.ok);
  EXPECT_EQ(ok.total_cost, Value::single(2.0f));
  ReplayResult bad = planner.replay(l.problems[0], {act("(!pick a)"), act("(!pick a)")});
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.failed_step, 1u);
  EXPECT_NE(bad.reason.find("precondition"), std::string::npos);
}

}  // namespace
}  // namespace sc::shop::testing
