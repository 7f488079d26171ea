#include "plan/postpass.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <random>
#include <set>

#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

using Edges = std::vector<std::pair<int, int>>;

ResourceMap map_of(const std::string& text, const std::string& name = "map.tsv") {
  return ResourceMap::parse(test::add_source(name, text));
}

Plan serial_of(const std::vector<std::string>& names) {
  Plan plan;
  plan.planner = "shop";
  for (const auto& name : names) plan.actions.push_back(test::make_action(name));
  return plan;
}

std::string error_of(const std::string& text, const std::string& name) {
  try {
    map_of(text, name);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

// A: r1 (2), B: r2 (3), C: r1+r2 (1), D: r3 (4), E: r1 (2).
// Sharing pairs: A-C, A-E, C-E (r1), B-C (r2). Reduced: A->C, B->C, C->E.
// Earliest: A [0,2) B [0,3) C [3,4) D [0,4) E [4,6); makespan 6; serial 12.
// Latest at makespan 6: E [4,6); C ends by 4, starts by 3; A ends by 3, starts by 1;
// B ends by 3, starts by 0; D ends by 6, starts by 2.
TEST(Postpass, FiveActionsByHand) {
  ResourceMap map = map_of(
      "# five operators\n"
      "!A\tr1\t2\n"
      "!B\tr2\t3\n"
      "!C\tr1,r2\t1\n"
      "!D\tr3\t4\n"
      "!E\tr1\t2\n");
  PostpassResult result = parallelize(serial_of({"!A", "!B", "!C", "!D", "!E"}), map);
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

TEST(Postpass, UnmappedOperatorsRunInParallelWithUnitDuration) {
  ResourceMap map = map_of("!a base 5\n");
  PostpassResult result = parallelize(serial_of({"!A", "!SAY", "!a"}), map);
  EXPECT_EQ(result.serial_makespan, 11);
  EXPECT_EQ(result.makespan, 10);
  EXPECT_EQ(result.plan.precedences, (Edges{{0, 2}}));
  EXPECT_EQ(result.plan.actions[1].time->earliest_start, 0);
  EXPECT_TRUE(result.plan.actions[1].resources.empty());
  EXPECT_FALSE(map.knows(result.plan.actions[1]));
}

TEST(Postpass, MatchesOperatorsIgnoringCaseAndBangs) {
  ResourceMap map = map_of("move_base base 3\n!!Assert - 0\n");
  EXPECT_EQ(map.duration_of(test::make_action("!MOVE_BASE")), 3);
  EXPECT_EQ(map.resources_of(test::make_action("!Move_Base")), (std::vector<std::string>{"base"}));
  EXPECT_EQ(map.duration_of(test::make_action("!!ASSERT")), 0);
  EXPECT_TRUE(map.resources_of(test::make_action("!!assert")).empty());
  EXPECT_EQ(map.duration_of(test::make_action("!other")), 1);
}

TEST(Postpass, SubstitutesArgumentsIntoResources) {
  ResourceMap map = map_of("!pick_up_object $2,base,grip_$2_$1\n!place $1,$1\n");
  Action pick = test::make_action("!PICK_UP_OBJECT", {"MUG1", "RIGHTARM1"});
  EXPECT_EQ(map.resources_of(pick), (std::vector<std::string>{"RIGHTARM1", "base", "grip_RIGHTARM1_MUG1"}));
  EXPECT_EQ(map.resources_of(test::make_action("!place", {"X"})), (std::vector<std::string>{"X"}));
  try {
    (void)map.resources_of(test::make_action("!PLACE"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(e.render().find("map.tsv:2:1: error: resource '$1' refers to argument 1, but (!PLACE) has 0"),
              std::string::npos)
        << e.render();
  }
}

TEST(Postpass, ArgumentResourcesSerialiseOnlyTheSameArm) {
  ResourceMap map = map_of("!move_arm_to_side $1 3\n");
  Plan plan = serial_of({});
  for (const char* arm : {"LEFTARM1", "RIGHTARM1", "LEFTARM1"})
    plan.actions.push_back(test::make_action("!MOVE_ARM_TO_SIDE", {arm}));
  PostpassResult result = parallelize(plan, map);
  EXPECT_EQ(result.makespan, 6);
  EXPECT_EQ(result.plan.precedences, (Edges{{0, 2}}));
}

TEST(Postpass, MapErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("# ok\n!a base\n!b\n", "m1.tsv"),
            "m1.tsv:3:1: error: expected 'operator resources [duration]' (2 or 3 fields), found 1 field(s)");
  EXPECT_EQ(error_of("!a base 2\n!b  arm   x1\n", "m2.tsv"),
            "m2.tsv:2:11: error: expected a duration (a non-negative integer), found 'x1'");
  EXPECT_EQ(error_of("!a base -3\n", "m3.tsv"),
            "m3.tsv:1:9: error: expected a duration (a non-negative integer), found '-3'");
  EXPECT_EQ(error_of("!a base,,arm\n", "m4.tsv"),
            "m4.tsv:1:9: error: expected a resource name before ',' or at the end of 'base,,arm'");
  EXPECT_EQ(error_of("!a base\n  A arm  # again\n", "m5.tsv"),
            "m5.tsv:2:3: error: operator 'A' is already mapped at m5.tsv:1:1");
  EXPECT_EQ(error_of("!!! x\n", "m6.tsv"), "m6.tsv:1:1: error: expected an operator name, found '!!!'");
}

TEST(Postpass, DurationsFileOverridesTheMap) {
  ResourceMap map = map_of("!a base 5\n!b base\n");
  map.parse_durations(test::add_source("d.tsv", "# seconds\n!B 7\n"));
  EXPECT_EQ(map.duration_of(test::make_action("!A")), 5);
  EXPECT_EQ(map.duration_of(test::make_action("!B")), 7);
  try {
    map.parse_durations(test::add_source("d2.tsv", "!a 1\n!A 2\n"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.render(), "d2.tsv:2:1: error: expected an operator not given before, found '!A'");
  }
}

// Independent check on random plans: the full "shares a resource" relation, its transitive
// closure by brute force, and the reduction as "no intermediate node"; earliest starts by
// longest path over the full relation.
TEST(Postpass, MatchesBruteForceOnRandomPlans) {
  std::mt19937 random(20160101);
  for (int round = 0; round < 60; ++round) {
    int n = 1 + static_cast<int>(random() % 40);
    int resource_count = 1 + static_cast<int>(random() % 6);
    std::string map_text;
    Plan plan = serial_of({});
    std::vector<std::set<int>> uses(static_cast<size_t>(n));
    std::vector<int64_t> duration(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      std::string resources;
      for (int r = 0; r < resource_count; ++r)
        if (random() % 3 == 0) {
          uses[i].insert(r);
          resources += (resources.empty() ? "r" : ",r") + std::to_string(r);
        }
      duration[i] = static_cast<int64_t>(random() % 4);
      map_text += fmt::format("op{} {} {}\n", i, resources.empty() ? "-" : resources, duration[i]);
      plan.actions.push_back(test::make_action(fmt::format("!op{}", i)));
    }
    PostpassResult result = parallelize(plan, map_of(map_text, fmt::format("random{}.tsv", round)));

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
