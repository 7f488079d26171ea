// State-variable timelines of CHIMP plans (chimp/search/state_timelines.hpp) on the bundled
// restaurant domain: the values the variables take must agree with the plan's actions.
#include <gtest/gtest.h>

#include <algorithm>
#include <string_view>

#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using test::kRestaurant;

struct Solved {
  Domain domain;
  Problem problem;
  std::unique_ptr<search::Planner> planner;
  plan::Plan plan;
};

std::unique_ptr<Solved> serve_coffee() {
  auto s = std::make_unique<Solved>();
  s->domain = load_domain(kRestaurant + "/restaurant.ddl");
  s->problem = load_problem(kRestaurant + "/serve_coffee.pdl", s->domain);
  s->planner = std::make_unique<search::Planner>(s->domain, s->problem, search::PlannerOptions{});
  if (s->planner->plan()) s->plan = search::export_plan(*s->planner, false);
  return s;
}

const plan::StateTimeline* find_timeline(const plan::Plan& plan, const std::string& name) {
  for (const auto& t : plan.timelines)
    if (t.name == name) return &t;
  return nullptr;
}

// The second argument of the problem's initial RobotAt(pr2 area) fluent.
std::string initial_robot_area(const Problem& problem) {
  for (const GroundFluent& f : problem.fluents) {
    if (problem.text(f.predicate) == "RobotAt" && problem.text(f.args.at(0)) == "pr2") return problem.text(f.args.at(1));
  }
  return {};
}

TEST(StateTimelines, RobotPositionFollowsTheMoveActions) {
  auto s = serve_coffee();
  ASSERT_FALSE(s->plan.actions.empty());
  const plan::StateTimeline* robot = find_timeline(s->plan, "RobotAt(pr2)");
  ASSERT_NE(robot, nullptr);
  // Expected: the initial area, then the destination of every !move_base / !move_base_blind
  // in earliest-start order (the robot moves one drive at a time: one navigation resource).
  std::vector<std::string> expected = {initial_robot_area(s->problem)};
  std::vector<int> moves;
  for (size_t i = 0; i < s->plan.actions.size(); ++i) {
    const plan::Action& a = s->plan.actions[i];
    if (a.name == "!move_base" || a.name == "!move_base_blind") {
      expected.push_back(a.args.at(0));
      moves.push_back(static_cast<int>(i));
    }
  }
  ASSERT_GE(moves.size(), 4u);
  std::vector<std::string> values;
  for (const auto& segment : robot->segments) values.push_back(segment.value);
  EXPECT_EQ(values, expected);
  ASSERT_EQ(robot->segments.size(), moves.size() + 1);
  EXPECT_EQ(robot->segments.front().opened_by, -1);  // the initial state
  EXPECT_EQ(robot->segments.back().closed_by, -1);   // where the robot stays
  for (size_t k = 0; k < moves.size(); ++k) {
    EXPECT_EQ(robot->segments[k].closed_by, moves[k]) << k;
    EXPECT_EQ(robot->segments[k + 1].opened_by, moves[k]) << k;
  }
}

TEST(StateTimelines, ValuesOfOneVariableDoNotOverlapAtTheEarliestStartSchedule) {
  auto s = serve_coffee();
  ASSERT_FALSE(s->plan.actions.empty());
  ASSERT_FALSE(s->plan.timelines.empty());
  for (const auto& timeline : s->plan.timelines) {
    for (size_t k = 0; k < timeline.segments.size(); ++k) {
      const plan::StateSegment& segment = timeline.segments[k];
      EXPECT_LE(segment.earliest_start, segment.earliest_end) << timeline.name << " " << k;
      if (k > 0) {
        EXPECT_LE(timeline.segments[k - 1].earliest_end, segment.earliest_start) << timeline.name << " " << k;
      }
      // A value set by an action starts no earlier than that action; one ended by an action
      // ends no later than it.
      if (segment.opened_by >= 0) {
        EXPECT_GE(segment.earliest_start, s->plan.actions[segment.opened_by].time->earliest_start) << timeline.name;
      }
      if (segment.closed_by >= 0) {
        EXPECT_LE(segment.earliest_end, s->plan.actions[segment.closed_by].time->earliest_end) << timeline.name;
      }
    }
  }
}

TEST(StateTimelines, OneTimelinePerDeclaredValueInDeclarationOrder) {
  auto s = serve_coffee();
  ASSERT_FALSE(s->plan.actions.empty());
  // Every declared value of the restaurant's state variables has an initial fluent.
  std::vector<std::string> expected;
  for (const StateVariable& sv : s->domain.state_variables) {
    ASSERT_EQ(sv.position, 1u);
    for (SymbolId value : sv.values) expected.push_back(s->domain.text(sv.predicate) + "(" + s->domain.text(value) + ")");
  }
  std::vector<std::string> names;
  for (const auto& timeline : s->plan.timelines) names.push_back(timeline.name);
  EXPECT_EQ(names, expected);
  // Each grasp and placement changes what the arm holds: Holding(arm) has one value more
  // than the pick-ups and placements with that arm.
  for (std::string arm : {"leftArm1", "rightArm1"}) {
    size_t changes = 0;
    for (const auto& a : s->plan.actions) {
      if ((a.name == "!pick_up_object" || a.name == "!place_object") && a.args.at(1) == arm) ++changes;
    }
    const plan::StateTimeline* holding = find_timeline(s->plan, "Holding(" + arm + ")");
    ASSERT_NE(holding, nullptr);
    EXPECT_EQ(holding->segments.size(), changes + 1) << arm;
  }
}

}  // namespace
}  // namespace sc::chimp
