#include "plan/check.hpp"

#include <gtest/gtest.h>

#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

Plan two_level_plan() {
  Plan plan;
  plan.actions = {test::make_action("!A"), test::make_action("!B")};
  plan.actions[0].task = 1;
  plan.actions[1].task = 2;
  plan.tree = {TaskNode{"top", {}, "m", -1, {1, 2}, -1}, TaskNode{"!A", {}, "", 0, {}, 0},
               TaskNode{"!B", {}, "", 0, {}, 1}};
  return plan;
}

std::string message_of(const Plan& plan) {
  try {
    check_plan(plan);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CheckPlan, AcceptsConsistentPlans) {
  EXPECT_EQ(message_of(Plan{}), "");
  EXPECT_EQ(message_of(two_level_plan()), "");
}

TEST(CheckPlan, NamesTheFirstInconsistency) {
  Plan plan = two_level_plan();
  plan.actions[1].task = 1;  // task 1 points at action 0
  EXPECT_NE(message_of(plan).find("action 1 refers to task 1, which does not refer back"), std::string::npos);

  plan = two_level_plan();
  plan.tree[2].parent = -1;  // still listed as child of 0
  EXPECT_NE(message_of(plan).find("lists child 2, whose parent is -1"), std::string::npos);

  plan = two_level_plan();
  plan.precedences = {{1, 1}};
  EXPECT_NE(message_of(plan).find("precedes itself"), std::string::npos);

  plan = two_level_plan();
  plan.actions[0].time = TimeWindow{0, 0, 1, 1};
  EXPECT_NE(message_of(plan).find("1 of 2 actions have time windows"), std::string::npos);

  plan = two_level_plan();
  plan.actions[0].time = TimeWindow{5, 4, 6, 6};
  plan.actions[1].time = TimeWindow{0, 0, 1, 1};
  EXPECT_NE(message_of(plan).find("empty time window"), std::string::npos);
}

TEST(CheckPlan, FindsCyclesInTheTree) {
  Plan plan;
  plan.tree = {TaskNode{"a", {}, "m", 1, {1}, -1}, TaskNode{"b", {}, "m", 0, {0}, -1}};
  EXPECT_NE(message_of(plan).find("cycle"), std::string::npos);
}

}  // namespace
}  // namespace sc::plan
