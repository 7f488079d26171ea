#include "plan/dot_tree.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace sc::plan {
namespace {

TEST(DotTree, DrawsTasksMethodsAndActionsInOrder) {
  Plan plan;
  plan.actions = {test::make_action("!PICK", {"\"a\\b\""}), test::make_action("!LOOSE")};
  plan.actions[0].task = 1;
  plan.tree = {TaskNode{"deliver", {"X"}, "m1", -1, {1}, -1}, TaskNode{"!PICK", {"\"a\\b\""}, "", 0, {}, 0}};
  EXPECT_EQ(decomposition_dot(plan),
            "digraph decomposition {\n"
            "  ordering=out;\n"
            "  node [fontname=\"monospace\", fontsize=10];\n"
            "  t0 [shape=box, label=\"deliver X\\nm1\"];\n"
            "  t1 [shape=ellipse, label=\"0: (!PICK \\\"a\\\\b\\\")\"];\n"
            "  plan [shape=plaintext, label=\"plan\"];\n"
            "  a1 [shape=ellipse, label=\"1: (!LOOSE)\"];\n"
            "  plan -> a1;\n"
            "  t0 -> t1;\n"
            "}\n");
}

TEST(DotTree, PlanWithoutTreeHangsActionsBelowPlan) {
  Plan plan;
  plan.actions = {test::make_action("!A"), test::make_action("!B")};
  std::string dot = decomposition_dot(plan);
  EXPECT_EQ(test::count(dot, "plan -> a"), 2u);
  EXPECT_EQ(test::count(dot, "[shape=plaintext"), 1u);
}

}  // namespace
}  // namespace sc::plan
