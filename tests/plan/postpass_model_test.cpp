// The post-pass under an execution model: capacities, amounts, required (causal) edges,
// time windows and range checks, against hand-computed orders and schedules.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "plan/execution_model.hpp"
#include "plan/partial_order.hpp"
#include "plan/postpass.hpp"
#include "plan/schedule.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

ExecutionModel model_of(const std::string& text) { return ExecutionModel::parse(test::add_source("pp.model", text)); }

Plan serial_of(const std::vector<std::string>& names) {
  Plan plan;
  plan.planner = "shop";
  for (const auto& name : names) plan.actions.push_back(test::make_action(name));
  return plan;
}

std::vector<int64_t> starts(const Plan& plan) {
  std::vector<int64_t> out;
  for (const auto& a : plan.actions) out.push_back(a.time->earliest_start);
  return out;
}

// Capacity 2: A [0,3) and B [0,2) take the two slots; C takes B's slot (free first, at 2)
// and runs [2,6); D takes A's slot (free at 3) and runs [3,4). Makespan 6, serial 10.
TEST(PostpassModel, CapacityTwoChainsToTheSlotThatFreesFirst) {
  ExecutionModel m = model_of(
      "unit s\nresource arms 2\n"
      "operator !a\n duration 3\n uses arms\noperator !b\n duration 2\n uses arms\n"
      "operator !c\n duration 4\n uses arms\noperator !d\n duration 1\n uses arms\n");
  PostpassResult r = parallelize(serial_of({"!A", "!B", "!C", "!D"}), m);
  EXPECT_EQ(r.plan.planner, "shop+postpass");
  EXPECT_EQ(r.plan.time_unit, "s");
  EXPECT_EQ(r.serial_makespan, 10);
  EXPECT_EQ(r.makespan, 6);
  EXPECT_EQ(r.plan.precedences, (Edges{{0, 3}, {1, 2}}));
  EXPECT_EQ(starts(r.plan), (std::vector<int64_t>{0, 0, 2, 3}));
  // Latest times at makespan 6: C [2,6) has no slack, D may start until 5, so A must end by 5.
  EXPECT_EQ(r.plan.actions[3].time->latest_start, 5);
  EXPECT_EQ(r.plan.actions[0].time->latest_end, 5);
  EXPECT_EQ(r.plan.actions[1].time->latest_end, 2);
}

// An amount of 2 takes both slots: C waits for A and B; D then waits for C.
TEST(PostpassModel, AmountsTakeSeveralSlots) {
  ExecutionModel m = model_of(
      "resource r 2\n"
      "operator !a\n duration 2\n uses r\noperator !b\n duration 3\n uses r:1\n"
      "operator !c\n duration 1\n uses r:2\noperator !d\n duration 1\n uses r\n");
  PostpassResult r = parallelize(serial_of({"!A", "!B", "!C", "!D"}), m);
  EXPECT_EQ(r.plan.precedences, (Edges{{0, 2}, {1, 2}, {2, 3}}));
  EXPECT_EQ(starts(r.plan), (std::vector<int64_t>{0, 0, 3, 4}));
  EXPECT_EQ(r.makespan, 5);
}

// With capacity k and unit amounts, at most k users overlap: checked on every instant.
TEST(PostpassModel, NeverOverusesACapacity) {
  ExecutionModel m = model_of(
      "resource r 3\n"
      "operator !a ?d\n uses r\n"
      "operator !a long\n duration 5\n"
      "operator !a mid\n duration 3\n"
      "operator !a x\n duration 1\n");
  for (unsigned seed = 1; seed <= 20; ++seed) {
    Plan plan = serial_of({});
    std::mt19937 rng(seed);
    for (int i = 0; i < 12; ++i) plan.actions.push_back(test::make_action("!A", {rng() % 3 == 0 ? "LONG" : rng() % 2 == 0 ? "MID" : "X"}));
    PostpassResult r = parallelize(plan, m);
    for (int64_t t = 0; t < r.makespan; ++t) {
      int running = 0;
      for (const auto& a : r.plan.actions) running += a.time->earliest_start <= t && t < a.time->earliest_end ? 1 : 0;
      EXPECT_LE(running, 3) << "seed " << seed << " t " << t;
    }
  }
}

TEST(PostpassModel, DurationRangesScheduleTheirMinimum) {
  ExecutionModel m = model_of("resource r\noperator !a\n duration [4, INF]\n uses r\noperator !b\n duration [1, 9]\n uses r\n");
  PostpassResult r = parallelize(serial_of({"!A", "!B"}), m);
  EXPECT_EQ(r.makespan, 5);
  EXPECT_EQ(r.serial_makespan, 5);
}

// Required edges are kept (and reduced) beside the resource edges.
TEST(PostpassModel, KeepsRequiredEdges) {
  ExecutionModel m = model_of(
      "resource r\noperator !a\n duration 2\noperator !b\n duration 3\noperator !c\n duration 1\n uses r\n"
      "operator !d\n duration 1\n uses r\n");
  Plan plan = serial_of({"!A", "!B", "!C", "!D"});
  PostpassResult plain = parallelize(plan, m);
  EXPECT_EQ(plain.plan.precedences, (Edges{{2, 3}}));
  EXPECT_EQ(plain.makespan, 3);
  PostpassResult kept = parallelize(plan, m, Edges{{0, 1}, {1, 3}, {0, 3}}, "shop+causal");
  EXPECT_EQ(kept.plan.planner, "shop+causal");
  EXPECT_EQ(kept.plan.precedences, (Edges{{0, 1}, {1, 3}, {2, 3}}));
  EXPECT_EQ(starts(kept.plan), (std::vector<int64_t>{0, 2, 0, 5}));
  EXPECT_EQ(kept.makespan, 6);
}

TEST(PostpassModel, OverflowingTimesAreErrorsNotWrongMakespans) {
  ExecutionModel m = model_of("operator !a\n duration 1000000000000000\n");
  Plan plan = serial_of(std::vector<std::string>(9300, "!A"));
  try {
    (void)parallelize(plan, m);
    FAIL() << "expected an overflow error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("overflows"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)checked_add(INT64_MAX, 1, "t"), Error);
  // The unit-free serial schedule is range-checked too.
  Plan two = serial_of({"!A", "!A"});
  EXPECT_THROW(schedule_serially(two, [](const Action&) { return INT64_MAX; }), Error);
  EXPECT_EQ(checked_add(INT64_MAX - 1, 1, "t"), INT64_MAX);
}

TEST(PartialOrder, ReductionClosureAndLinearisations) {
  Edges edges{{0, 1}, {1, 2}, {0, 2}, {0, 3}};
  EXPECT_EQ(transitive_reduction(4, edges), (Edges{{0, 1}, {0, 3}, {1, 2}}));
  Reachability reach(4, edges);
  EXPECT_TRUE(reach.before(0, 2));
  EXPECT_FALSE(reach.before(2, 0));
  EXPECT_FALSE(reach.before(1, 3));
  EXPECT_EQ(count_not_implied(Edges{{1, 3}, {0, 2}}, reach), 1U);
  // 0 first; then 1 < 2 with 3 anywhere among them: 3 linearisations.
  std::set<std::vector<int>> seen;
  EXPECT_EQ(for_each_linearisation(4, edges, [&](const std::vector<int>& o) { return seen.insert(o).second; }), 3U);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(seen.count(random_linearisation(4, edges, rng)), 1U);
  EXPECT_THROW(Reachability(3, Edges{{2, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace sc::plan
