// Interchangeable precondition supports (chimp/meta/htn_symmetry.hpp): values that differ only
// in which of two equivalent fluents supports a precondition are offered once. At the end, the
// forward check's wider probe (HtnOptions::probe_limit).
//
// Hand-made domain: visit(?a) reads link(?a ?via), where ?via is read nowhere else, then plans
// pick() (one of four marks) and !use(?a), which needs a token(?a). The problem has five links
// of a, all released at 0, so visit has five values that lead to the same network. Without a
// token there is no plan: each of visit's values fails, and with the forward check off each
// fails only after pick's four marks, whose !use(a) has no value.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "chimp/search/run_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

constexpr int kLinks = 5;
constexpr int kMarks = 4;

const std::string kVisit = std::string{R"((HybridHTNDomain Visit)
(MaxArgs 2)
(PredicateSymbols link mark token !use !make visit pick)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head visit(?a))
 (Pre p0 link(?a ?via))
 (Sub s1 pick())
 (Sub s2 !use(?a))
 (Ordering s1 s2))
(:method
 (Head pick())
 (Pre p0 mark(?x)))
)";

struct ProblemShape {
  bool token = false;          // token(a): a plan exists
  bool released = true;        // the links start at 0 (fixed), else anywhere
};

std::string visit_problem(ProblemShape shape) {
  std::string symbols = " a";
  std::string fluents;
  for (int i = 0; i < kLinks; ++i) {
    symbols += fmt::format(" v{}", i);
    fluents += fmt::format("(Fluent l{0} link(a v{0}))\n", i);
    if (shape.released) fluents += fmt::format("(Constraint Release[0,0](l{}))\n", i);
  }
  for (int i = 0; i < kMarks; ++i) {
    symbols += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(x{0}))\n", i);
  }
  if (shape.token) fluents += "(Fluent t0 token(a))\n(Constraint Release[0,0](t0))\n";
  return fmt::format("(Problem\n(ArgumentSymbols{})\n{}(Task g1 visit(a))\n)\n", symbols, fluents);
}

test::OnOff visit_on_off(const std::string& domain, ProblemShape shape, bool forward_check) {
  std::string ddl = test::write_temp("visit.ddl", domain);
  std::string pdl = test::write_temp(fmt::format("visit_{}_{}.pdl", shape.token, shape.released), visit_problem(shape));
  search::PlannerOptions o;
  o.limits.time_seconds = 20;
  o.forward_check = forward_check;
  return test::solve_on_off(ddl, pdl, o, [](search::PlannerOptions& p, bool on) { p.merge_supports = on; });
}

TEST(MergeSupports, InterchangeableLinksAreTriedOnce) {
  auto [on, off] = visit_on_off(kVisit, {}, true);
  EXPECT_FALSE(on.found || off.found);
  // The forward check fails each of visit's values at once (!use(a) can never have a value).
  EXPECT_EQ(off.stats.meta_values, static_cast<uint64_t>(kLinks));
  EXPECT_EQ(on.stats.meta_values, 1u);
}

TEST(MergeSupports, EachMergedValueTakesItsFailingSubtreeWithIt) {
  auto [on, off] = visit_on_off(kVisit, {}, false);
  EXPECT_FALSE(on.found || off.found);
  // Per value of visit: the value and pick's four marks, below each a dead end.
  EXPECT_EQ(off.stats.meta_values, static_cast<uint64_t>(kLinks * (1 + kMarks)));
  EXPECT_EQ(on.stats.meta_values, static_cast<uint64_t>(1 + kMarks));
  EXPECT_EQ(off.stats.dead_ends, static_cast<uint64_t>(kLinks * kMarks));
  EXPECT_EQ(on.stats.dead_ends, static_cast<uint64_t>(kMarks));
}

TEST(MergeSupports, TheSamePlanWhenThereIsOne) {
  for (bool forward_check : {true, false}) {
    auto [on, off] = visit_on_off(kVisit, {.token = true}, forward_check);
    ASSERT_TRUE(on.found && off.found);
    EXPECT_EQ(on.actions, off.actions);
    ASSERT_EQ(on.actions.size(), 1u);  // !use(a)
    EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);  // the first values succeed
  }
}

// Links that may start anywhere are not interchangeable (their starts are not fixed).
TEST(MergeSupports, LinksWithoutFixedStartsAreAllTried) {
  auto [on, off] = visit_on_off(kVisit, {.released = false}, true);
  EXPECT_FALSE(on.found || off.found);
  EXPECT_EQ(on.stats.meta_values, static_cast<uint64_t>(kLinks));
  EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
}

// A variable another part of the schema reads makes the links' values differ.
TEST(MergeSupports, AVariableReadElsewhereKeepsEveryLink) {
  std::string domain = test::replace_once(kVisit, " (Sub s1 pick())", " (Sub s1 pick())\n (VarDifferent ?via ?a)");
  auto [on, off] = visit_on_off(domain, {}, true);
  EXPECT_EQ(on.stats.meta_values, static_cast<uint64_t>(kLinks));
  EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
}

// A link that an operator may delete is not inert: no merging.
TEST(MergeSupports, APredicateAnOperatorChangesIsNotMerged) {
  std::string domain = test::replace_once(kVisit, "(:method\n (Head visit(?a))",
                                          "(:operator\n (Head !unlink(?a ?b))\n (Pre p0 link(?a ?b))\n (Del p0)\n"
                                          " (Constraint Duration[10,10](task)))\n(:method\n (Head visit(?a))");
  domain = test::replace_once(domain, "!use !make", "!use !make !unlink");
  auto [on, off] = visit_on_off(domain, {}, true);
  EXPECT_EQ(on.stats.meta_values, static_cast<uint64_t>(kLinks));
  EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
}

// Generated RACE problems in both configurations: the same first plan (actions and windows),
// never more meta-values.
TEST(MergeSupports, SamePlanOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed, guess] : {std::tuple{2, 1, false}, std::tuple{2, 3, false}, std::tuple{3, 1, false},
                                     std::tuple{2, 1, true}, std::tuple{3, 2, true}, std::tuple{4, 2, true},
                                     std::tuple{6, 3, true}, std::tuple{8, 5, true}}) {
    auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                        test::race_thesis_options(guess),
                                        [](search::PlannerOptions& o, bool m) { o.merge_supports = m; });
    ASSERT_TRUE(on.found && off.found) << goals << " goals, seed " << seed << ", guess " << guess;
    EXPECT_EQ(on.actions, off.actions) << goals << " goals, seed " << seed << ", guess " << guess;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << goals << " goals, seed " << seed;
  }
}

// Problems of the CHIMP oracle in their recorded configurations: the same plan.
TEST(MergeSupports, SamePlanOnOracleProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  for (test::OracleSample& c : test::oracle_samples()) {
    auto [on, off] = test::solve_on_off(c.domain, c.problem, c.options,
                                        [](search::PlannerOptions& o, bool m) { o.merge_supports = m; });
    EXPECT_TRUE(on.found) << c.name;
    EXPECT_EQ(on.actions, off.actions) << c.name;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << c.name;
  }
}

// The forward check's probe (HtnOptions::probe_limit). job() = pick() (20 marks), then
// !use(?k) twice with the same ?k; there are two tokens, k0 and k1, one each, and no task
// makes tokens. The first !use can gain no value and two of its values apply; each of them
// closes its token, which starves the second !use. Probing up to two values finds that right
// after job's expansion; probing only single values, the search tries the 20 marks first,
// and below each both tokens.
const std::string kJob = std::string{R"((HybridHTNDomain Job)
(MaxArgs 2)
(PredicateSymbols mark token !use !make job pick)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head job())
 (Sub s1 pick())
 (Sub s2 !use(?k))
 (Sub s3 !use(?k))
 (Ordering s1 s2)
 (Ordering s2 s3))
(:method
 (Head pick())
 (Pre p0 mark(?x)))
)";

search::RunResult run_job(size_t probe_limit, bool second_token) {
  std::string symbols = " k0 k1";
  std::string fluents = "(Fluent t0 token(k0))\n(Fluent t1 token(k1))\n";
  if (second_token) fluents += "(Fluent t2 token(k1))\n";
  for (int i = 0; i < 20; ++i) {
    symbols += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(x{0}))\n", i);
  }
  std::string ddl = test::write_temp("job.ddl", kJob);
  std::string pdl = test::write_temp(second_token ? "job2.pdl" : "job.pdl",
                                     fmt::format("(Problem\n(ArgumentSymbols{})\n{}(Task g1 job())\n)\n", symbols, fluents));
  search::PlannerOptions options;
  options.probe_limit = probe_limit;
  options.limits.time_seconds = 20;
  return search::run_problem(ddl, pdl, std::move(options), true);
}

TEST(ForwardProbe, ATaskWhoseFewValuesAllStarveAnotherIsADeadEnd) {
  search::RunResult two = run_job(2, false);
  search::RunResult one = run_job(1, false);
  EXPECT_FALSE(two.found || one.found);
  EXPECT_FALSE(two.limit_reached || one.limit_reached);
  EXPECT_EQ(two.meta_values, 1u);             // job's method; the next node is a dead end
  EXPECT_EQ(one.meta_values, 1u + 20u * 3u);  // and below each mark both tokens
}

TEST(ForwardProbe, TheSamePlanWhenThereIsOne) {
  search::RunResult two = run_job(4, true);
  search::RunResult one = run_job(1, true);
  ASSERT_TRUE(two.found && one.found);
  EXPECT_TRUE(two.check.ok());
  EXPECT_EQ(two.operators, 2u);
  EXPECT_EQ(two.operators, one.operators);
  EXPECT_EQ(two.makespan, one.makespan);
  EXPECT_LE(two.meta_values, one.meta_values);
}

}  // namespace
}  // namespace sc::chimp
