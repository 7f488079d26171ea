// The HTN look-ahead cuts only subtrees without a plan: with and without it the search finds
// the same plan (same actions, same windows), and on generated RACE problems without
// guess-ordering it visits far fewer meta-values.
#include <gtest/gtest.h>

#include "chimp/search/run_problem.hpp"
#include "generators/race_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using test::Outcome;
using test::solve;

search::PlannerOptions race_options(bool guess_ordering, bool lookahead) {
  search::PlannerOptions o = test::race_thesis_options(guess_ordering);
  o.lookahead = lookahead;
  return o;
}

TEST(Lookahead, SamePlanFewerMetaValuesOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  uint64_t with = 0;
  uint64_t without = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    auto problem = generators::generate_race(seed, 2);
    std::string pdl = test::write_temp(problem.name + ".pdl", generators::race_chimp_problem(problem));
    for (bool guess : {true, false}) {
      Outcome on = solve(ddl, pdl, race_options(guess, true));
      Outcome off = solve(ddl, pdl, race_options(guess, false));
      ASSERT_TRUE(on.found && off.found) << problem.name;
      EXPECT_EQ(on.actions, off.actions) << problem.name << (guess ? " guess-ordering" : "");
      EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << problem.name;
      if (!guess) {
        with += on.stats.meta_values;
        without += off.stats.meta_values;
      }
    }
  }
  // Measured: 137 + 157 + ... against 28205 + 28057 + ... (seeds 2 and 3 thrash without it).
  EXPECT_LT(with * 10, without);
}

TEST(Lookahead, SamePlanOnTheOracleCoffeeAndDwrProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  for (test::OracleSample& c : test::oracle_samples()) {
    Outcome on = solve(c.domain, c.problem, c.options);
    c.options.lookahead = false;
    Outcome off = solve(c.domain, c.problem, c.options);
    EXPECT_EQ(on.found, off.found) << c.name;
    EXPECT_EQ(on.actions, off.actions) << c.name;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << c.name;
  }
}

}  // namespace
}  // namespace sc::chimp
