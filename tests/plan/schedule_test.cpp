#include "plan/schedule.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace sc::plan {
namespace {

Plan timed(std::vector<TimeWindow> windows) {
  Plan plan;
  for (const auto& w : windows) {
    plan.actions.push_back(test::make_action("!A"));
    plan.actions.back().time = w;
  }
  return plan;
}

TEST(Schedule, SerialScheduleChainsTheActions) {
  Plan plan;
  plan.actions = {test::make_action("!A"), test::make_action("!BB"), test::make_action("!C")};
  schedule_serially(plan, [](const Action& a) { return static_cast<int64_t>(a.name.size()); });
  ASSERT_TRUE(plan.actions[2].time);
  EXPECT_EQ(plan.actions[0].time->earliest_start, 0);
  EXPECT_EQ(plan.actions[1].time->earliest_start, 2);
  EXPECT_EQ(plan.actions[2].time->earliest_start, 5);
  EXPECT_EQ(plan.actions[2].time->latest_end, 7);
  EXPECT_EQ(makespan(plan), 7);
  EXPECT_EQ(max_parallelism(plan), 1u);
  EXPECT_EQ(plan.precedences, (std::vector<std::pair<int, int>>{{0, 1}, {1, 2}}));
}

TEST(Schedule, UntimedPlansGetUnitSerialTimes) {
  Plan plan;
  plan.actions = {test::make_action("!A"), test::make_action("!B")};
  EXPECT_EQ(makespan(plan), 0);
  EXPECT_EQ(makespan(with_times(plan)), 2);
}

TEST(Schedule, ScalingTimesScalesTheMakespan) {
  Plan plan = timed({{0, 1, 2, 3}, {2, 3, 5, 6}});
  scale_times(plan, 1000, "ms");
  EXPECT_EQ(plan.time_unit, "ms");
  EXPECT_EQ(makespan(plan), 5000);
  EXPECT_EQ(plan.actions[0].time->latest_start, 1000);
  EXPECT_EQ(plan.actions[1].time->latest_end, 6000);
}

TEST(Schedule, MaxParallelismTreatsIntervalsAsHalfOpen) {
  // [0,2) [2,4) touch but do not overlap; [1,3) overlaps both.
  EXPECT_EQ(max_parallelism(timed({{0, 0, 2, 2}, {2, 2, 4, 4}})), 1u);
  EXPECT_EQ(max_parallelism(timed({{0, 0, 2, 2}, {2, 2, 4, 4}, {1, 1, 3, 3}})), 2u);
  EXPECT_EQ(max_parallelism(timed({{0, 0, 5, 5}, {1, 1, 2, 2}, {1, 1, 3, 3}, {4, 4, 6, 6}})), 3u);
  // Instantaneous actions count at their instant, also where another action ends.
  EXPECT_EQ(max_parallelism(timed({{0, 0, 2, 2}, {2, 2, 2, 2}, {2, 2, 2, 2}})), 2u);
  EXPECT_EQ(max_parallelism(timed({{0, 0, 2, 2}, {1, 1, 1, 1}})), 2u);
  EXPECT_EQ(max_parallelism(Plan{}), 0u);
}

}  // namespace
}  // namespace sc::plan
