#include "plan/gantt_svg.hpp"

#include <gtest/gtest.h>

#include <set>

#include "plan/postpass.hpp"
#include "plan/schedule.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

Plan timed_plan() {
  // base: MOVE [0,4) then PICK [4,6); arm: PICK; nothing: SAY [0,1), NOTE [0,2) overlap.
  Plan plan;
  plan.planner = "shop+postpass";
  plan.actions = {test::make_action("!MOVE", {"A"}, {"base"}), test::make_action("!PICK", {"<cup&\"1\">"}, {"base", "arm"}),
                  test::make_action("!SAY"), test::make_action("!NOTE")};
  std::vector<TimeWindow> times = {{0, 0, 4, 4}, {4, 4, 6, 6}, {0, 5, 1, 6}, {0, 4, 2, 6}};
  for (size_t i = 0; i < times.size(); ++i) plan.actions[i].time = times[i];
  return plan;
}

// Values of `attribute` in every tag that starts with `element_start`, in document order.
// (Plain scanning: <regex> trips GCC 12's -Wmaybe-uninitialized under the sanitizers.)
std::vector<std::string> attribute_values(const std::string& svg, const std::string& element_start,
                                          const std::string& attribute) {
  std::vector<std::string> values;
  std::string key = " " + attribute + "=\"";
  for (size_t at = svg.find(element_start); at != std::string::npos; at = svg.find(element_start, at + 1)) {
    size_t tag_end = svg.find('>', at);
    size_t value = svg.find(key, at);
    if (value == std::string::npos || value > tag_end) continue;
    value += key.size();
    values.push_back(svg.substr(value, svg.find('"', value) - value));
  }
  return values;
}

TEST(GanttSvg, IsWellFormedWithOneRectanglePerActionAndLane) {
  std::string svg = gantt_svg(timed_plan(), "title <&>");
  EXPECT_EQ(test::xml_syntax_error(svg), "") << svg;
  // MOVE in base, PICK in base and arm, SAY and NOTE in unassigned.
  EXPECT_EQ(test::count(svg, "<rect class=\"action\""), 5u);
  EXPECT_EQ(test::count(svg, "<rect class=\"lane\""), 3u);
  EXPECT_EQ(test::count(svg, ">unassigned</text>"), 1u);
  EXPECT_EQ(test::count(svg, ">base</text>"), 1u);
  EXPECT_EQ(test::count(svg, "(!PICK &lt;cup&amp;&quot;1&quot;&gt;) [4, 6)</title>"), 2u);
  EXPECT_EQ(gantt_svg(timed_plan(), "title <&>"), svg);  // deterministic
}

TEST(GanttSvg, ParallelActionsShareTheirStartColumnAndOverlapsGetRows) {
  std::string svg = gantt_svg(timed_plan());
  std::vector<std::string> x = attribute_values(svg, "<rect class=\"action\"", "x");
  std::vector<std::string> y = attribute_values(svg, "<rect class=\"action\"", "y");
  ASSERT_EQ(x.size(), 5u);
  // Drawing order: lane base (MOVE, PICK), lane arm (PICK), lane unassigned (SAY, NOTE).
  EXPECT_EQ(x[1], x[2]);  // PICK at the same time in both lanes
  EXPECT_EQ(x[0], x[3]);  // MOVE, SAY and NOTE all start at 0
  EXPECT_EQ(x[3], x[4]);
  EXPECT_NE(y[3], y[4]);  // SAY and NOTE overlap in one lane: two rows
  EXPECT_EQ(y[0], y[1]);  // MOVE then PICK: one row
  std::set<std::string> lane_heights;
  for (const auto& h : attribute_values(svg, "<rect class=\"lane\"", "height")) lane_heights.insert(h);
  EXPECT_EQ(lane_heights.size(), 2u);  // one-row lanes and the two-row lane
}

TEST(GanttSvg, ComparisonStacksPlansOnOneTimeAxis) {
  Plan serial;
  serial.planner = "shop";
  serial.actions = {test::make_action("!A", {}, {"r"}), test::make_action("!B", {}, {"s"}),
                    test::make_action("!C", {}, {"r"})};
  ExecutionModel model = ExecutionModel::parse(test::add_source(
      "gantt.model", "resource r\nresource s\noperator !A\n duration 3\n uses r\n"
                     "operator !B\n duration 5\n uses s\noperator !C\n duration 1\n uses r\n"));
  PostpassResult parallel = parallelize(serial, model);
  Plan serial_timed = serial;
  schedule_serially(serial_timed, model);
  Plan untimed = serial;  // drawn with unit durations
  std::string svg = gantt_comparison_svg({&serial_timed, &parallel.plan, &untimed});
  EXPECT_EQ(test::xml_syntax_error(svg), "") << svg;
  EXPECT_EQ(test::count(svg, "<g class=\"plan\">"), 3u);
  EXPECT_EQ(test::count(svg, "<rect class=\"action\""), 9u);
  EXPECT_NE(svg.find("shop: 3 actions, makespan 9 unit, max parallelism 1"), std::string::npos);
  EXPECT_NE(svg.find("shop+postpass: 3 actions, makespan 5 unit, max parallelism 2"), std::string::npos);
  EXPECT_NE(svg.find("shop: 3 actions, makespan 3, max parallelism 1"), std::string::npos);
  // Common axis: every section gets the same ticks 0..9 at the same x positions.
  std::vector<std::string> tick_x = attribute_values(svg, "<text class=\"tick-label\"", "x");
  ASSERT_EQ(tick_x.size(), 30u);
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_EQ(tick_x[i], tick_x[i + 10]);
    EXPECT_EQ(tick_x[i], tick_x[i + 20]);
  }
  EXPECT_EQ(test::count(svg, "text-anchor=\"middle\">9</text>"), 3u);
}

// timed_plan() with a state variable: "pos" starts at A (initial), MOVE sets it to B, which
// still holds at the end; "hand" is empty until PICK ends it at 6 and never gets a value.
Plan plan_with_timelines() {
  Plan plan = timed_plan();
  plan.planner = "chimp";
  plan.timelines = {StateTimeline{"pos(robot)", {StateSegment{"A", 0, 2, -1, 0}, StateSegment{"B", 4, 5, 0, -1}}},
                    StateTimeline{"hand(<arm>)", {StateSegment{"empty", 0, 6, -1, 1}}}};
  return plan;
}

TEST(GanttSvg, StateVariablesGetTheirOwnLanesBelowTheResources) {
  std::string svg = gantt_svg(plan_with_timelines());
  EXPECT_EQ(test::xml_syntax_error(svg), "") << svg;
  EXPECT_EQ(test::count(svg, "<rect class=\"lane\""), 3u);  // resources as before
  EXPECT_EQ(test::count(svg, "<rect class=\"state-lane\""), 2u);
  EXPECT_EQ(test::count(svg, ">hand(&lt;arm&gt;)</text>"), 1u);
  EXPECT_EQ(test::count(svg, "<rect class=\"segment\""), 3u);
  // Only B still holds at the end: it continues dashed from its earliest end to the makespan.
  std::vector<std::string> open_x = attribute_values(svg, "<rect class=\"segment-open\"", "x");
  std::vector<std::string> segment_x = attribute_values(svg, "<rect class=\"segment\"", "x");
  std::vector<std::string> segment_width = attribute_values(svg, "<rect class=\"segment\"", "width");
  ASSERT_EQ(open_x.size(), 1u);
  ASSERT_EQ(segment_x.size(), 3u);
  EXPECT_DOUBLE_EQ(std::stod(open_x[0]), std::stod(segment_x[1]) + std::stod(segment_width[1]));
  EXPECT_NE(svg.find("pos(robot) = B [4, 5), set by (!MOVE A), still holding at the end</title>"), std::string::npos);
  // The changing actions in the lanes' strips: MOVE ends A and sets B (once), PICK ends "empty".
  EXPECT_EQ(test::count(svg, "<rect class=\"change\""), 2u);
  // Segments share the actions' time axis: A starts with MOVE, B with PICK.
  std::vector<std::string> action_x = attribute_values(svg, "<rect class=\"action\"", "x");
  EXPECT_EQ(segment_x[0], action_x[0]);
  EXPECT_EQ(segment_x[1], action_x[1]);
  // The state lanes come after the resource lanes.
  EXPECT_LT(svg.rfind("<rect class=\"lane\""), svg.find("<rect class=\"state-lane\""));
}

TEST(GanttSvg, PlansWithoutTimelinesHaveNoStateVariableSection) {
  std::string svg = gantt_svg(timed_plan());
  EXPECT_EQ(svg.find("state variables"), std::string::npos);
  EXPECT_EQ(svg.find("state-lane"), std::string::npos);
  // The section grows by the state lanes only.
  double plain = std::stod(attribute_values(svg, "<svg", "height").at(0));
  double with = std::stod(attribute_values(gantt_svg(plan_with_timelines()), "<svg", "height").at(0));
  EXPECT_GT(with, plain);
}

TEST(GanttSvg, EmptyPlanStillDrawsAnAxis) {
  Plan empty;
  std::string svg = gantt_svg(empty);
  EXPECT_EQ(test::xml_syntax_error(svg), "");
  EXPECT_EQ(test::count(svg, "<rect class=\"action\""), 0u);
  EXPECT_EQ(test::count(svg, "<line class=\"axis\""), 1u);
}

}  // namespace
}  // namespace sc::plan
