// The DWR generator: fixed by its seed; every task brings a distinct container from the
// stacks on p12/p22 to its robot's pile (r1 to p3, r2 to p4); the stacks are consistent.
#include <gtest/gtest.h>

#include <set>

#include "generators/dwr_problem.hpp"
#include "support/diagnostic.hpp"

namespace sc::generators {
namespace {

TEST(DwrGenerator, SameSeedSameBytes) {
  for (uint64_t seed : {1ULL, 2ULL, 99ULL}) {
    EXPECT_EQ(dwr_chimp_problem(generate_dwr(seed, 5)), dwr_chimp_problem(generate_dwr(seed, 5)));
  }
  std::set<std::string> texts;
  for (uint64_t seed = 1; seed <= 20; ++seed) texts.insert(dwr_chimp_problem(generate_dwr(seed, 3)));
  EXPECT_GT(texts.size(), 15U);
}

TEST(DwrGenerator, TasksBringDistinctContainersToTheOtherDocks) {
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    for (int k = 2; k <= kMaxDwrTasks; ++k) {
      DwrProblem p = generate_dwr(seed, k);
      ASSERT_EQ(p.tasks.size(), static_cast<size_t>(k));
      std::set<std::string> placed;
      for (const auto& [pile, stack] : p.stacks) {
        EXPECT_TRUE(pile == "p11" || pile == "p12" || pile == "p21" || pile == "p22");
        if (pile == "p11" || pile == "p21") {
          EXPECT_TRUE(stack.empty()) << pile << " is kept free for uncovering";
        }
        EXPECT_LE(stack.size(), 5U);
        for (size_t i = 0; i < stack.size(); ++i) {
          EXPECT_EQ(stack[i], "c" + std::string(1, pile[1]) + std::to_string(i + 1));
          EXPECT_TRUE(placed.insert(stack[i]).second) << stack[i] << " placed twice";
        }
      }
      EXPECT_GE(placed.size(), p.tasks.size());
      for (size_t i = 1; i < p.tasks.size(); ++i) EXPECT_NE(p.tasks[i].robot, p.tasks[i - 1].robot);
      std::set<std::string> brought;
      for (const DwrTask& t : p.tasks) {
        EXPECT_TRUE(placed.count(t.container)) << t.container;
        EXPECT_TRUE(brought.insert(t.container).second);
        EXPECT_TRUE((t.robot == "r1" && t.pile == "p3") || (t.robot == "r2" && t.pile == "p4")) << t.robot << t.pile;
      }
    }
  }
}

TEST(DwrGenerator, WritesTheStacksBottomFirst) {
  DwrProblem p = generate_dwr(3, 4);
  std::string text = dwr_chimp_problem(p);
  for (const auto& [pile, stack] : p.stacks) {
    std::string top = stack.empty() ? "empty" : stack.back();
    EXPECT_NE(text.find("p_top(" + pile + " " + top + ")"), std::string::npos) << pile;
    for (size_t i = 0; i < stack.size(); ++i) {
      std::string below = i == 0 ? "empty" : stack[i - 1];
      EXPECT_NE(text.find("c_on(" + stack[i] + " " + below + ")"), std::string::npos);
      EXPECT_NE(text.find("c_in(" + stack[i] + " " + pile + ")"), std::string::npos);
    }
  }
  EXPECT_THROW(generate_dwr(1, 0), Error);
  EXPECT_THROW(generate_dwr(1, kMaxDwrTasks + 1), Error);
}

}  // namespace
}  // namespace sc::generators
