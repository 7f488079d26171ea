// The RACE generator: fixed by its seed, goals well formed, both forms describe one scenario.
#include <gtest/gtest.h>

#include <set>

#include "generators/race_problem.hpp"
#include "generators/race_world.hpp"
#include "support/diagnostic.hpp"

namespace sc::generators {
namespace {

TEST(RaceGenerator, SameSeedSameBytes) {
  for (uint64_t seed : {1ULL, 7ULL, 123456789ULL}) {
    RaceProblem a = generate_race(seed, 6);
    RaceProblem b = generate_race(seed, 6);
    EXPECT_EQ(race_chimp_problem(a), race_chimp_problem(b));
    EXPECT_EQ(race_shop2_problem(a), race_shop2_problem(b));
  }
}

TEST(RaceGenerator, SeedsGiveDifferentProblems) {
  std::set<std::string> texts;
  for (uint64_t seed = 1; seed <= 20; ++seed) texts.insert(race_chimp_problem(generate_race(seed, 4)));
  EXPECT_EQ(texts.size(), 20U);
}

TEST(RaceGenerator, GoalsMoveEachObjectToAnotherPlacingArea) {
  std::set<std::string> names;
  for (const PlacingArea& a : race_placing_areas()) names.insert(a.name);
  std::set<std::string> furniture;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    RaceProblem p = generate_race(seed, 10);
    ASSERT_EQ(p.goals.size(), 10U);
    EXPECT_EQ(p.name, "race-g10-s" + std::to_string(seed));
    for (size_t i = 0; i < p.goals.size(); ++i) {
      const RaceGoal& g = p.goals[i];
      EXPECT_EQ(g.object, "mug" + std::to_string(i + 1));
      EXPECT_NE(g.from, g.to);
      EXPECT_TRUE(names.count(g.from) && names.count(g.to)) << g.from << " " << g.to;
      for (const PlacingArea& a : race_placing_areas()) {
        if (a.name == g.from) furniture.insert(a.furniture);
      }
    }
  }
  // Objects start on the counter and on both tables.
  EXPECT_EQ(furniture, (std::set<std::string>{"counter1", "table1", "table2"}));
}

TEST(RaceGenerator, BothFormsNameEveryGoalAndStart) {
  RaceProblem p = generate_race(5, 3);
  std::string chimp = race_chimp_problem(p);
  std::string shop = race_shop2_problem(p);
  EXPECT_NE(chimp.find("RobotAt(" + p.robot_start + ")"), std::string::npos);
  EXPECT_NE(shop.find("(HasArea robotAtInit " + p.robot_start + ")"), std::string::npos);
  for (size_t i = 0; i < p.goals.size(); ++i) {
    const RaceGoal& g = p.goals[i];
    EXPECT_NE(chimp.find("move_object(" + g.object + " " + g.to + ")"), std::string::npos);
    EXPECT_NE(chimp.find("On(" + g.object + " " + g.from + ")"), std::string::npos);
    EXPECT_NE(shop.find("(:task move_object " + g.object + " " + g.to + ")"), std::string::npos);
    std::string on = "on" + std::to_string(i + 1);
    EXPECT_NE(shop.find("(HasArea " + on + " " + g.from + ")"), std::string::npos);
  }
  EXPECT_EQ(chimp.find("Ordering"), std::string::npos);  // goals without ordering
  EXPECT_NE(shop.find("(:unordered"), std::string::npos);
}

TEST(RaceGenerator, RejectsSizesOutsideTheRange) {
  EXPECT_THROW(generate_race(1, 0), Error);
  EXPECT_THROW(generate_race(1, kMaxRaceGoals + 1), Error);
}

}  // namespace
}  // namespace sc::generators
