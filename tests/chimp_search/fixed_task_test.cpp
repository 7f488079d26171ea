// Fixed tasks first (chimp/meta/htn_meta_constraint.hpp): a ready task that no unplanned task
// may supply, and owns the best-ranked value, is branched on alone. Hand-made domain: two
// unordered top-level tasks, pick() with 20 choices of a mark (all fine) and fetch() with 5
// methods, each reading a fact and needing a token no task can ever make (!make exists, but
// no task in the problem plans it); fetch's values rank first (method weight 10). Without the rule
// the root tries fetch's 5 methods, then pick's 20 marks and fetch's 5 methods below each;
// with it fetch is the meta-variable at the root, its 5 methods fail at once and "no plan" is
// proven after 5 meta-values.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "chimp/search/run_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kFetch = std::string{R"((HybridHTNDomain Fetch)
(MaxArgs 2)
(PredicateSymbols mark fact token !use !make pick fetch)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head pick())
 (Pre p0 mark(?x)))
(:method 10
 (Head fetch())
 (Pre p0 fact(?k))
 (Sub s1 !use(?k)))
)";

std::string fetch_problem(bool with_token) {
  std::string symbols;
  std::string fluents;
  for (int i = 0; i < 20; ++i) {
    symbols += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(x{0}))\n", i);
  }
  for (int i = 0; i < 5; ++i) {
    symbols += fmt::format(" k{}", i);
    fluents += fmt::format("(Fluent f{0} fact(k{0}))\n", i);
  }
  // With the token of the last fact, fetch's last method leads to a plan.
  if (with_token) fluents += "(Fluent t4 token(k4))\n";
  return fmt::format("(Problem\n(ArgumentSymbols{})\n{}(Task g1 pick())\n(Task g2 fetch())\n)\n", symbols, fluents);
}

search::RunResult run_fetch(bool with_token, bool fixed_first) {
  std::string ddl = test::write_temp("fetch.ddl", kFetch);
  std::string pdl = test::write_temp(with_token ? "fetch_token.pdl" : "fetch.pdl", fetch_problem(with_token));
  search::PlannerOptions options;
  options.fixed_task_first = fixed_first;
  options.limits.time_seconds = 20;
  return search::run_problem(ddl, pdl, std::move(options), true);
}

TEST(FixedTaskFirst, ATaskNothingCanSupplyIsBranchedOnAloneAndFailsOnce) {
  search::RunResult on = run_fetch(false, true);
  search::RunResult off = run_fetch(false, false);
  EXPECT_FALSE(on.found || off.found);
  EXPECT_FALSE(on.limit_reached || off.limit_reached);
  EXPECT_EQ(on.meta_values, 5u);       // fetch's methods at the root, each a dead end below
  EXPECT_EQ(off.meta_values, 125u);   // 5 + 20, and 5 again below each of pick's 20 marks
}

TEST(FixedTaskFirst, TheSamePlanWhenThereIsOne) {
  search::RunResult on = run_fetch(true, true);
  search::RunResult off = run_fetch(true, false);
  ASSERT_TRUE(on.found && off.found);
  EXPECT_TRUE(on.check.ok());
  EXPECT_EQ(on.operators, 1u);  // !use(k4)
  EXPECT_EQ(on.operators, off.operators);
  EXPECT_EQ(on.makespan, off.makespan);
  EXPECT_LE(on.meta_values, off.meta_values);
}

// On generated RACE problems, with and without guess-ordering, the rule leaves the first
// plan unchanged (actions and windows) where these configurations plan.
TEST(FixedTaskFirst, SamePlanOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (bool guess : {true, false}) {
    for (auto [goals, seed] : {std::pair{2, 1}, std::pair{2, 3}, std::pair{3, 1}, std::pair{4, 2}}) {
      if (!guess && goals == 4) continue;  // over 10 s without guess-ordering
      auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                          test::race_thesis_options(guess),
                                          [](search::PlannerOptions& o, bool f) { o.fixed_task_first = f; });
      ASSERT_TRUE(on.found && off.found) << goals << " goals, seed " << seed << ", guess " << guess;
      EXPECT_EQ(on.actions, off.actions) << goals << " goals, seed " << seed << ", guess " << guess;
      EXPECT_TRUE(on.check_problems.empty());
    }
  }
}

}  // namespace
}  // namespace sc::chimp
