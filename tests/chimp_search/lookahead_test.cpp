// The HTN look-ahead cuts only subtrees without a plan: with and without it the search finds
// the same plan (same actions, same windows), and on generated RACE problems without
// guess-ordering it visits far fewer meta-values.
#include <gtest/gtest.h>

#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

void set_lookahead(search::PlannerOptions& o, bool on) { o.lookahead = on; }

TEST(Lookahead, SamePlanFewerMetaValuesOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  uint64_t with = 0;
  uint64_t without = 0;
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    std::string pdl = test::race_problem_file(seed, 2);
    for (bool guess : {true, false}) {
      // The merged supports and the wider probe (htn_symmetry.hpp, HtnOptions::probe_limit)
      // cut most of the same thrash: off, to count what the look-ahead alone saves.
      search::PlannerOptions options = test::race_thesis_options(guess);
      options.merge_supports = false;
      options.probe_limit = 1;
      auto [on, off] = test::solve_on_off(ddl, pdl, options, set_lookahead);
      ASSERT_TRUE(on.found && off.found) << pdl;
      EXPECT_EQ(on.actions, off.actions) << pdl << (guess ? " guess-ordering" : "");
      EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << pdl;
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
    auto [on, off] = test::solve_on_off(c.domain, c.problem, c.options, set_lookahead);
    EXPECT_EQ(on.found, off.found) << c.name;
    EXPECT_EQ(on.actions, off.actions) << c.name;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << c.name;
  }
}

}  // namespace
}  // namespace sc::chimp
