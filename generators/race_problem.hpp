#pragma once
// Seeded RACE problems like the thesis's Table C.2: K move_object goals without ordering,
// objects spread over the counter and both tables, the robot at a random pre-manipulation
// area with arms tucked and torso down. One scenario is written in two forms: a CHIMP
// problem for the thesis domain D.1 (ordered_domain.ddl) and a SHOP2 problem for the
// legacy RACE domain (shop2_domain.lisp, :unordered goals).
#include <cstdint>
#include <string>
#include <vector>

namespace sc::generators {

struct RaceGoal {
  std::string object;
  std::string from;  // placing area the object starts on
  std::string to;    // placing area it must end on (never `from`)
};

struct RaceProblem {
  uint64_t seed = 0;
  std::string name;  // race-g<K>-s<seed>
  std::string robot_start;
  std::vector<RaceGoal> goals;
};

inline constexpr int kMaxRaceGoals = 10;

// Throws sc::Error unless 1 <= goals <= kMaxRaceGoals.
RaceProblem generate_race(uint64_t seed, int goals);

std::string race_chimp_problem(const RaceProblem& problem);
std::string race_shop2_problem(const RaceProblem& problem);

}  // namespace sc::generators
