#include "plan/compare.hpp"

#include <gtest/gtest.h>

#include "plan/postpass.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

std::vector<PlanSummary> rows() {
  Plan serial;
  serial.planner = "shop";
  serial.actions = {test::make_action("!A"), test::make_action("!B"), test::make_action("!A")};
  for (auto& a : serial.actions) a.cost = "1.0";
  ExecutionModel model = ExecutionModel::parse(test::add_source(
      "compare.model", "resource arm\nresource base\nresource cam\n"
                       "operator !A\n duration 2\n uses arm\noperator !B\n duration 3\n uses base cam\n"));
  Plan chimp;
  chimp.planner = "chimp";
  chimp.time_unit = "ms";
  chimp.actions = {test::make_action("!move", {}, {"base"})};
  chimp.actions[0].time = TimeWindow{5, 9, 1005, 2000};
  return {summarize(serial), summarize(parallelize(serial, model).plan), summarize(chimp)};
}

TEST(Compare, SummarizesPlans) {
  auto summary = rows();
  // Serial: untimed, so unit durations; one "unassigned" lane.
  EXPECT_EQ(summary[0].actions, 3u);
  EXPECT_EQ(summary[0].makespan, 3);
  EXPECT_EQ(summary[0].lanes, 1u);
  EXPECT_EQ(summary[0].max_parallelism, 1u);
  EXPECT_EQ(summary[0].total_cost, "3.0");
  // Post-pass: A [0,2) B [0,3) A [2,4); lanes arm, base, cam.
  EXPECT_EQ(summary[1].makespan, 4);
  EXPECT_EQ(summary[1].lanes, 3u);
  EXPECT_EQ(summary[1].max_parallelism, 2u);
  EXPECT_EQ(summary[2].makespan, 1005);
  EXPECT_EQ(summary[2].total_cost, "");
}

TEST(Compare, WritesTextMarkdownAndJson) {
  auto summary = rows();
  EXPECT_EQ(comparison_text(summary),
            "planner        actions  makespan  lanes  max parallelism  total cost\n"
            "shop                 3         3      1                1         3.0\n"
            "shop+postpass        3    4 unit      3                2         3.0\n"
            "chimp                1   1005 ms      1                1           -\n");
  EXPECT_EQ(comparison_markdown(summary),
            "| planner | actions | makespan | lanes | max parallelism | total cost |\n"
            "|---|---:|---:|---:|---:|---:|\n"
            "| shop | 3 | 3 | 1 | 1 | 3.0 |\n"
            "| shop+postpass | 3 | 4 unit | 3 | 2 | 3.0 |\n"
            "| chimp | 1 | 1005 ms | 1 | 1 | - |\n");
  std::string json = comparison_json(summary);
  EXPECT_EQ(test::json_syntax_error(json), "") << json;
  EXPECT_NE(json.find("{\"planner\": \"chimp\", \"actions\": 1, \"makespan\": 1005, \"time_unit\": \"ms\", "
                      "\"lanes\": 1, \"max_parallelism\": 1, \"total_cost\": null}\n]"),
            std::string::npos)
      << json;
}

}  // namespace
}  // namespace sc::plan
