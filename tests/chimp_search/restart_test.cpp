// Restarts (chimp/search/search.hpp): a run is abandoned after restart_unit x Luby(i) failed
// nodes and the search starts again from the root with another tie-break.
//
// Hand-made domain: one top-level task choose() with one method reading fact(?k) and then
// using a token of ?k; facts k0, k1, k2 (three values of equal rank), tokens only as the
// problem gives them. Without any token the whole tree is the root and its three children,
// each a dead end (!use(k) can never get a token): 4 failed nodes. With restart unit 1 the
// budgets are Luby's 1 1 2 1 1 2 4: the seventh run (budget 4) is the first with room for
// all 4, so there are 6 restarts, and a run with budget b stops at its (b+1)-th failure,
// after b+1 meta-values: (2+2+3+2+2+3) + 3 = 17 meta-values in all.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <functional>

#include "chimp/search/run_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kChoose = std::string{R"((HybridHTNDomain Choose)
(MaxArgs 2)
(PredicateSymbols fact token !use !make choose)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head choose())
 (Pre p0 fact(?k))
 (Sub s1 !use(?k)))
)";

std::string choose_problem(const std::string& tokens) {
  return fmt::format(
      "(Problem\n(ArgumentSymbols k0 k1 k2)\n(Fluent f0 fact(k0))\n(Fluent f1 fact(k1))\n(Fluent f2 fact(k2))\n{}"
      "(Task g1 choose())\n)\n",
      tokens);
}

search::RunResult run_choose(const std::string& tokens, uint64_t restart_unit) {
  std::string ddl = test::write_temp("choose.ddl", kChoose);
  std::string pdl = test::write_temp(fmt::format("choose{}.pdl", tokens.size()), choose_problem(tokens));
  search::PlannerOptions options;
  options.restart_unit = restart_unit;
  options.first_run_budget = 0;  // Luby's budgets from the first run on
  options.limits.time_seconds = 20;
  return search::run_problem(ddl, pdl, std::move(options), true);
}

// A problem whose first run plans: with restarts or serial runs on (`set(options, true)`)
// it gets the plan and the meta-values it gets with them off, and never restarts.
void expect_first_run_unchanged(const std::string& ddl, const std::string& pdl, search::PlannerOptions options,
                                const std::function<void(search::PlannerOptions&, bool)>& set) {
  auto [on, off] = test::solve_on_off(ddl, pdl, std::move(options), set);
  ASSERT_TRUE(on.found && off.found);
  EXPECT_EQ(on.stats.restarts, 0u);
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
}

TEST(Restarts, NoPlanIsStillProvenByARunWithinItsBudget) {
  search::RunResult plain = run_choose("", 0);
  EXPECT_FALSE(plain.found);
  EXPECT_FALSE(plain.limit_reached);
  EXPECT_EQ(plain.meta_values, 3u);  // the three facts, each a dead end below
  search::RunResult restarted = run_choose("", 1);
  EXPECT_FALSE(restarted.found);
  EXPECT_FALSE(restarted.limit_reached);
  EXPECT_EQ(restarted.meta_values, 17u);  // see the header
}

TEST(Restarts, RestartCountFollowsTheLubySequence) {
  std::string ddl = test::write_temp("choose.ddl", kChoose);
  std::string pdl = test::write_temp("choose_none.pdl", choose_problem(""));
  for (auto [unit, restarts] : {std::pair{1u, 6u}, std::pair{2u, 2u}, std::pair{4u, 0u}}) {
    // Unit 2: budgets 2 2 4, the third run has room for the 4 failures; unit 4: the first.
    search::PlannerOptions options;
    options.restart_unit = unit;
    options.first_run_budget = 0;
    test::Outcome out = test::solve(ddl, pdl, std::move(options));
    EXPECT_FALSE(out.found);
    EXPECT_EQ(out.stats.restarts, restarts) << "unit " << unit;
  }
}

TEST(Restarts, APlanFoundAfterRestartsIsAPlan) {
  // Only k2 has a token: the first run (budget 1) fails on k0 and k1 and is abandoned.
  search::RunResult r = run_choose("(Fluent t2 token(k2))\n", 1);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.check.ok());
  EXPECT_EQ(r.operators, 1u);  // !use(k2)
}

// The command line: `--restarts N` reaches the search (the count is printed with --stats), and
// a negative or non-numeric unit is refused with exit code 2.
TEST(Restarts, CommandLine) {
  std::string ddl = test::write_temp("choose.ddl", kChoose);
  // Only k2 has a token: with unit 1 the first run fails on k0 and k1 and is abandoned.
  std::string pdl = test::write_temp("choose_cli.pdl", choose_problem("(Fluent t2 token(k2))\n"));
  std::string out = test::write_temp("restarts_cli.out", "");
  auto run = [&](const std::string& unit) {
    int status = std::system(
        fmt::format("{} chimp {} {} --stats --first-run-budget 0 --restarts {} >{} 2>&1", SHOPCHIMP_BINARY, ddl,
                    pdl, unit, out)
            .c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("4"), 0);  // k0 and k1 fail within the first budget
  EXPECT_NE(test::read_text(out).find("#Restarts: 0\n"), std::string::npos) << test::read_text(out);
  EXPECT_EQ(run("1"), 0);
  EXPECT_NE(test::read_text(out).find("#Restarts: "), std::string::npos) << test::read_text(out);
  EXPECT_EQ(test::read_text(out).find("#Restarts: 0\n"), std::string::npos) << test::read_text(out);
  EXPECT_EQ(run("-3"), 2);
  EXPECT_NE(test::read_text(out).find("--restarts"), std::string::npos) << test::read_text(out);
  EXPECT_EQ(run("many"), 2);
}

// A problem the first run solves within its budget gets the plan it gets without restarts.
TEST(Restarts, SamePlanWhenTheFirstRunSolves) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (bool guess : {true, false}) {
    for (auto [goals, seed] : {std::pair{2, 1}, std::pair{2, 3}, std::pair{3, 1}}) {
      SCOPED_TRACE(fmt::format("{} goals, seed {}, guess {}", goals, seed, guess));
      expect_first_run_unchanged(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                 test::race_thesis_options(guess),
                                 [](search::PlannerOptions& o, bool r) { o.restart_unit = r ? 16 : 0; });
    }
  }
}

// race-g3-s2 without guess-ordering: the configured order is lost in one subtree for more
// than 3000 nodes (it takes over 10 s); with restarts (unit 16) a later run plans it.
TEST(Restarts, PlanRaceG3S2WithoutGuessOrdering) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  const std::string pdl = test::race_problem_file(2, 3);
  auto run = [&](uint64_t unit) {
    search::PlannerOptions options = test::race_thesis_options(false);
    options.limits.nodes = 3000;
    options.restart_unit = unit;
    return search::run_problem(ddl, pdl, std::move(options), true);
  };
  search::RunResult plain = run(0);
  EXPECT_TRUE(plain.limit_reached);
  search::RunResult restarted = run(16);
  ASSERT_TRUE(restarted.found);
  EXPECT_TRUE(restarted.check.ok());
}


// Serial goal runs (search.hpp): with restarts, every fourth run (the 4th, 8th, ...) orders
// the top-level tasks in planning order, creation order first and seeded orders after.
//
// Hand-made domain: need(?k) reads one of ten facts and uses a token of its ?k; only
// supply(k9), the second goal, makes a token (of k9), by any of four equal methods. Without
// the fact of k9 there is no plan: serial runs then end without a plan in their order, which
// must not end the search; "no plan" comes from an unrestricted run.
const std::string kNeedSupply = std::string{R"((HybridHTNDomain NeedSupply)
(MaxArgs 2)
(PredicateSymbols fact token !use !make need supply)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head need(?k))
 (Pre p0 fact(?k))
 (Sub s1 !use(?k)))
(:method
 (Head supply(?k))
 (Sub s1 !make(?k)))
(:method
 (Head supply(?k))
 (Sub s1 !make(?k)))
(:method
 (Head supply(?k))
 (Sub s1 !make(?k)))
(:method
 (Head supply(?k))
 (Sub s1 !make(?k)))
)";

std::string need_supply_problem(const std::string& goals) {
  std::string out = "(Problem\n(ArgumentSymbols k0 k1 k2 k3 k4 k5 k6 k7 k8 k9)\n";
  for (int i = 0; i < 10; ++i) out += fmt::format("(Fluent f{0} fact(k{0}))\n", i);
  return out + goals + ")\n";
}

test::Outcome run_need_supply(const std::string& goals, uint64_t unit, bool serial) {
  std::string ddl = test::write_temp("need_supply.ddl", kNeedSupply);
  std::string pdl = test::write_temp(fmt::format("need_supply{}.pdl", goals.size()), need_supply_problem(goals));
  search::PlannerOptions options;
  options.restart_unit = unit;
  options.first_run_budget = 0;
  options.serial_goal_runs = serial;
  options.limits.time_seconds = 20;
  return test::solve(ddl, pdl, std::move(options));
}

TEST(SerialRestarts, EveryFourthRunIsSerialAndEveryPlanIsAPlan) {
  const std::string goals = "(Task g0 need(?k))\n(Task g1 supply(k9))\n";
  for (uint64_t unit = 1; unit <= 16; ++unit) {
    test::Outcome out = run_need_supply(goals, unit, true);
    ASSERT_TRUE(out.found) << "unit " << unit;
    EXPECT_TRUE(out.check_problems.empty()) << "unit " << unit;
    EXPECT_EQ(out.actions.size(), 2u) << "unit " << unit;  // !make(k9), !use(k9)
    EXPECT_EQ(out.stats.serial_runs, (out.stats.restarts + 1) / 4) << "unit " << unit;  // runs 3, 7, ...
  }
}

TEST(SerialRestarts, NoPlanIsStillProvenOnlyByAnUnrestrictedRun) {
  // Without the fact of k9, need can read only k0..k8, and only tokens of k9 are made: no plan.
  std::string ddl = test::write_temp("need_supply.ddl", kNeedSupply);
  std::string problem = need_supply_problem("(Task g0 need(?k))\n(Task g1 supply(k9))\n");
  problem = test::replace_once(problem, "(Fluent f9 fact(k9))\n", "");
  std::string pdl = test::write_temp("need_supply_none.pdl", problem);
  EXPECT_FALSE(test::solve(ddl, pdl, search::PlannerOptions{}).found);
  for (bool serial : {false, true}) {
    search::PlannerOptions options;
    options.restart_unit = 1;
    options.first_run_budget = 0;
    options.serial_goal_runs = serial;
    test::Outcome out = test::solve(ddl, pdl, std::move(options));
    EXPECT_FALSE(out.found) << "serial " << serial;
    EXPECT_GT(out.stats.restarts, 0u) << "serial " << serial;
    EXPECT_EQ(out.stats.serial_runs > 0, serial);
    // Serial runs that searched their whole order without a plan did not end the search
    // (with unit 1: 15 of 31 after 126 restarts).
    if (serial) {
      EXPECT_GE(out.stats.serial_runs_exhausted, 1u);
    }
  }
}

TEST(SerialRestarts, SamePlanWithAndWithoutThemWhenTheFirstRunSolves) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed] : {std::pair{2, 1}, std::pair{3, 1}, std::pair{2, 4}}) {
    SCOPED_TRACE(fmt::format("{} goals, seed {}", goals, seed));
    expect_first_run_unchanged(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                               test::race_thesis_options(false), [](search::PlannerOptions& o, bool s) {
                                 o.restart_unit = 16;
                                 o.serial_goal_runs = s;
                               });
  }
}

// race-g8-s3 without guess-ordering: tie-break restarts alone spend 10 s without a plan (the
// goals' steps are interleaved in every run); the first serial run (creation order) plans it.
TEST(SerialRestarts, PlanRaceG8S3WithoutGuessOrdering) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  const std::string pdl = test::race_problem_file(3, 8);
  auto run = [&](bool serial) {
    search::PlannerOptions options = test::race_thesis_options(false);
    options.limits.nodes = 3000;
    options.restart_unit = 16;
    options.serial_goal_runs = serial;
    return search::run_problem(ddl, pdl, std::move(options), true);
  };
  search::RunResult ties_only = run(false);
  EXPECT_TRUE(ties_only.limit_reached);
  search::RunResult serial = run(true);
  ASSERT_TRUE(serial.found);
  EXPECT_TRUE(serial.check.ok());
  EXPECT_LT(serial.meta_values, 3000u);
}

// Restarts are on by default (search::PlannerOptions and the command line): unit 16, a first
// run of 256 failed nodes. Campaign-like problems without guess-ordering that plan only with
// them: race-g3-s2 (the first run thrashes in one subtree) and race-g8-s3 (planned by the
// first serial run); without restarts both hit a 3 000-node limit.
TEST(RestartsByDefault, PlanCampaignProblemsWithoutGuessOrdering) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  EXPECT_EQ(search::PlannerOptions{}.restart_unit, 16u);
  EXPECT_EQ(search::PlannerOptions{}.first_run_budget, 256u);
  EXPECT_TRUE(search::PlannerOptions{}.serial_goal_runs);
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed] : {std::pair{3, 2}, std::pair{8, 3}}) {
    SCOPED_TRACE(fmt::format("{} goals, seed {}", goals, seed));
    const std::string pdl = test::race_problem_file(static_cast<uint64_t>(seed), goals);
    auto run = [&](bool restarts) {
      search::PlannerOptions options = test::race_thesis_options(false);  // defaults otherwise
      options.limits.nodes = 3000;
      if (!restarts) options.restart_unit = 0;
      return search::run_problem(ddl, pdl, std::move(options), true);
    };
    search::RunResult plain = run(false);
    EXPECT_TRUE(plain.limit_reached);
    search::RunResult by_default = run(true);
    ASSERT_TRUE(by_default.found);
    EXPECT_TRUE(by_default.check.ok());
  }
}

// The first run's budget keeps long first runs: race-g10-s1 in the thesis configuration has
// 63 failed nodes before its plan. With the default budget it does not restart and plans what
// the search without restarts plans; a first run of only the unit (16) is abandoned.
TEST(RestartsByDefault, TheFirstRunBudgetKeepsALongThesisSearch) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  const std::string pdl = test::race_problem_file(1, 10);
  test::Outcome plain = test::solve(ddl, pdl, [] {
    search::PlannerOptions o = test::race_thesis_options(true);
    o.restart_unit = 0;
    return o;
  }());
  ASSERT_TRUE(plain.found);
  EXPECT_GT(plain.stats.first_run_failed_nodes, 16u);
  EXPECT_LE(plain.stats.first_run_failed_nodes, search::PlannerOptions{}.first_run_budget);
  test::Outcome by_default = test::solve(ddl, pdl, test::race_thesis_options(true));
  ASSERT_TRUE(by_default.found);
  EXPECT_EQ(by_default.stats.restarts, 0u);
  EXPECT_EQ(by_default.actions, plain.actions);
  EXPECT_EQ(by_default.stats.meta_values, plain.stats.meta_values);
  search::PlannerOptions short_first = test::race_thesis_options(true);
  short_first.first_run_budget = 0;
  EXPECT_GT(test::solve(ddl, pdl, std::move(short_first)).stats.restarts, 0u);
}

// The command line restarts by default and `--restarts 0` turns them off (race-g3-s2 without
// guess-ordering: with a node limit of 3 000 it plans only with restarts).
TEST(RestartsByDefault, CommandLine) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  const std::string pdl = test::race_problem_file(2, 3);
  std::string out = test::write_temp("restarts_default_cli.out", "");
  auto run = [&](const std::string& flags) {
    int status = std::system(fmt::format("{} chimp {} {} --htn-unification --move-durations {} --stats --check "
                                         "--node-limit 3000 {} >{} 2>&1",
                                         SHOPCHIMP_BINARY, ddl, pdl, test::kOracle + "/move_duration_lookup.tsv",
                                         flags, out)
                                 .c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run(""), 0) << test::read_text(out);
  EXPECT_NE(test::read_text(out).find("Check: passed"), std::string::npos) << test::read_text(out);
  EXPECT_EQ(test::read_text(out).find("#Restarts: 0\n"), std::string::npos) << test::read_text(out);
  EXPECT_NE(run("--restarts 0"), 0);
  EXPECT_NE(test::read_text(out).find("limit"), std::string::npos) << test::read_text(out);
}

}  // namespace
}  // namespace sc::chimp
