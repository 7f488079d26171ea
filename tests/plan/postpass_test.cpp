#include "plan/postpass.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
#include <set>

#include "plan/operator_name.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

using Edges = std::vector<std::pair<int, int>>;

ExecutionModel model_of(const std::string& text, const std::string& name = "postpass.model") {
  return ExecutionModel::parse(test::add_source(name, text));
}

Plan serial_of(const std::vector<std::string>& names) {
  Plan plan;
  plan.planner = "shop";
  for (const auto& name : names) plan.actions.push_back(test::make_action(name));
  return plan;
}

// A: r1 (2), B: r2 (3), C: r1+r2 (1), D: r3 (4), E: r1 (2).
// Sharing pairs: A-C, A-E, C-E (r1), B-C (r2). Reduced: A->C, B->C, C->E.
// Earliest: A [0,2) B [0,3) C [3,4) D [0,4) E [4,6); makespan 6; serial 12.
// Latest at makespan 6: E [4,6); C ends by 4, starts by 3; A ends by 3, starts by 1;
// B ends by 3, starts by 0; D ends by 6, starts by 2.
TEST(Postpass, FiveActionsByHand) {
  ExecutionModel model = model_of(
      "# five operators\n"
      "resource r1\nresource r2\nresource r3\n"
      "operator !A\n  duration 2\n  uses r1\n"
      "operator !B\n  duration 3\n  uses r2\n"
      "operator !C\n  duration 1\n  uses r1 r2\n"
      "operator !D\n  duration 4\n  uses r3\n"
      "operator !E\n  duration 2\n  uses r1\n");
  PostpassResult result = parallelize(serial_of({"!A", "!B", "!C", "!D", "!E"}), model);
  EXPECT_EQ(result.plan.planner, "shop+postpass");
  EXPECT_EQ(result.serial_makespan, 12);
  EXPECT_EQ(result.makespan, 6);
  EXPECT_EQ(result.plan.precedences, (Edges{{0, 2}, {1, 2}, {2, 4}}));
  std::vector<TimeWindow> expected = {{0, 1, 2, 3}, {0, 0, 3, 3}, {3, 3, 4, 4}, {0, 2, 4, 6}, {4, 4, 6, 6}};
  for (size_t i = 0; i < expected.size(); ++i) {
    ASSERT_TRUE(result.plan.actions[i].time) << i;
    const TimeWindow& t = *result.plan.actions[i].time;
    EXPECT_EQ(t.earliest_start, expected[i].earliest_start) << i;
    EXPECT_EQ(t.latest_start, expected[i].latest_start) << i;
    EXPECT_EQ(t.earliest_end, expected[i].earliest_end) << i;
    EXPECT_EQ(t.latest_end, expected[i].latest_end) << i;
  }
  EXPECT_EQ(result.plan.actions[2].resources, (std::vector<std::string>{"r1", "r2"}));
}

// Operators are matched as SHOP prints them: case-insensitively, leading '!'s ignored; an
// action with no resource runs beside everything.
TEST(Postpass, MatchesOperatorsIgnoringCaseAndBangs) {
  ExecutionModel model = model_of("resource base\noperator move_base\n duration 3\n uses base\noperator !!Assert\n duration 0\n");
  PostpassResult result = parallelize(serial_of({"!MOVE_BASE", "!!ASSERT", "!Move_Base"}), model);
  EXPECT_EQ(result.serial_makespan, 6);
  EXPECT_EQ(result.makespan, 6);
  EXPECT_EQ(result.plan.precedences, (Edges{{0, 2}}));
  EXPECT_EQ(result.plan.actions[0].resources, (std::vector<std::string>{"base"}));
  EXPECT_TRUE(result.plan.actions[1].resources.empty());
  EXPECT_EQ(operator_key("!!Assert"), "ASSERT");
  EXPECT_EQ(operator_key("move_base"), operator_key("!MOVE_BASE"));
}

// A resource named by an argument (each arm its own) is one rule per argument value.
TEST(Postpass, ArgumentResourcesSerialiseOnlyTheSameArm) {
  ExecutionModel model = model_of(
      "resource LEFTARM1\nresource RIGHTARM1\n"
      "operator !move_arm_to_side ?arm\n  duration 3\n"
      "operator !move_arm_to_side leftArm1\n  uses LEFTARM1\n"
      "operator !move_arm_to_side rightArm1\n  uses RIGHTARM1\n");
  Plan plan = serial_of({});
  for (const char* arm : {"LEFTARM1", "RIGHTARM1", "LEFTARM1"})
    plan.actions.push_back(test::make_action("!MOVE_ARM_TO_SIDE", {arm}));
  PostpassResult result = parallelize(plan, model);
  EXPECT_EQ(result.makespan, 6);
  EXPECT_EQ(result.plan.precedences, (Edges{{0, 2}}));
}

// Independent check on random plans: the full "shares a resource" relation, its transitive
// closure by brute force, and the reduction as "no intermediate node"; earliest starts by
// longest path over the full relation.
TEST(Postpass, MatchesBruteForceOnRandomPlans) {
  std::mt19937 random(20160101);
  for (int round = 0; round < 60; ++round) {
    int n = 1 + static_cast<int>(random() % 40);
    int resource_count = 1 + static_cast<int>(random() % 6);
    std::string model_text;
    for (int r = 0; r < resource_count; ++r) model_text += fmt::format("resource r{}\n", r);
    Plan plan = serial_of({});
    std::vector<std::set<int>> uses(static_cast<size_t>(n));
    std::vector<int64_t> duration(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      std::string resources;
      for (int r = 0; r < resource_count; ++r)
        if (random() % 3 == 0) {
          uses[i].insert(r);
          resources += fmt::format(" r{}", r);
        }
      duration[i] = static_cast<int64_t>(random() % 4);
      model_text += fmt::format("operator op{}\n  duration {}\n", i, duration[i]);
      if (!resources.empty()) model_text += "  uses" + resources + "\n";
      plan.actions.push_back(test::make_action(fmt::format("!op{}", i)));
    }
    PostpassResult result = parallelize(plan, model_of(model_text, fmt::format("random{}.model", round)));

    std::vector<std::vector<bool>> edge(n, std::vector<bool>(n, false));
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int r : uses[a])
          if (uses[b].count(r) != 0) edge[a][b] = true;
    auto reach = edge;
    for (int k = 0; k < n; ++k)
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          if (reach[a][k] && reach[k][b]) reach[a][b] = true;
    Edges reduced;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        if (!reach[a][b]) continue;
        bool implied = false;
        for (int k = 0; k < n && !implied; ++k) implied = reach[a][k] && reach[k][b];
        if (!implied) reduced.emplace_back(a, b);
      }
    EXPECT_EQ(result.plan.precedences, reduced) << "round " << round;

    std::vector<int64_t> start(static_cast<size_t>(n), 0);
    int64_t span = 0;
    int64_t serial = 0;
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < b; ++a)
        if (edge[a][b]) start[b] = std::max(start[b], start[a] + duration[a]);
      span = std::max(span, start[b] + duration[b]);
      serial += duration[b];
      EXPECT_EQ(result.plan.actions[b].time->earliest_start, start[b]) << "round " << round;
    }
    EXPECT_EQ(result.makespan, span);
    EXPECT_EQ(result.serial_makespan, serial);
    // Latest times leave every precedence satisfiable and end by the makespan.
    for (const auto& [a, b] : result.plan.precedences)
      EXPECT_LE(result.plan.actions[a].time->latest_end, result.plan.actions[b].time->latest_start);
    for (const auto& action : result.plan.actions) {
      EXPECT_LE(action.time->latest_end, span);
      EXPECT_LE(action.time->earliest_start, action.time->latest_start);
    }
  }
}

}  // namespace
}  // namespace sc::plan
