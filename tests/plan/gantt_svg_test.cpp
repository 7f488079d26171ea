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
  ResourceMap map = ResourceMap::parse(test::add_source("gantt-map.tsv", "!A r 3\n!B s 5\n!C r 1\n"));
  PostpassResult parallel = parallelize(serial, map);
  Plan serial_timed = parallel.plan;
  serial_timed.planner = "shop";
  schedule_serially(serial_timed, [&](const Action& a) { return map.duration_of(a); });
  Plan untimed = serial;  // drawn with unit durations
  std::string svg = gantt_comparison_svg({&serial_timed, &parallel.plan, &untimed});
  EXPECT_EQ(test::xml_syntax_error(svg), "") << svg;
  EXPECT_EQ(test::count(svg, "<g class=\"plan\">"), 3u);
  EXPECT_EQ(test::count(svg, "<rect class=\"action\""), 9u);
  EXPECT_NE(svg.find("shop: 3 actions, makespan 9, max parallelism 1"), std::string::npos);
  EXPECT_NE(svg.find("shop+postpass: 3 actions, makespan 5, max parallelism 2"), std::string::npos);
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

TEST(GanttSvg, EmptyPlanStillDrawsAnAxis) {
  Plan empty;
  std::string svg = gantt_svg(empty);
  EXPECT_EQ(test::xml_syntax_error(svg), "");
  EXPECT_EQ(test::count(svg, "<rect class=\"action\""), 0u);
  EXPECT_EQ(test::count(svg, "<line class=\"axis\""), 1u);
}

}  // namespace
}  // namespace sc::plan
