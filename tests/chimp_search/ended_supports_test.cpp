// Supports that ended too early (chimp/meta/htn_meta_constraint.hpp, SupportEnds): an HTN value
// whose precondition fluent the network already ends before the task may start is left out.
//
// Hand-made domain: tour() drives !go(b), !go(c), !go(d) (each deletes the robot's at(?from)
// and adds at(?to)) and then !look(), which reads at(?x). When the method orders !look() after
// the drives in time (Before), the fluents at(a), at(b) and at(c) are closed by drives that end
// before !look() starts, yet their bounds alone still call them active. With the values ranked
// oldest support first, the search without the filter tries those three and has them
// rejected; with it only at(d) is offered. Without the Before, !look() may run first, and no
// fluent is left out.
#include <gtest/gtest.h>

#include "chimp/heuristics/value_ordering.hpp"
#include "chimp/search/run_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kTour = R"((HybridHTNDomain Tour)
(MaxArgs 1)
(PredicateSymbols at !go !look tour)
(:operator
 (Head !go(?to))
 (Pre p0 at(?from))
 (Del p0)
 (Add e0 at(?to))
 (Constraint Duration[10,10](task)))
(:operator
 (Head !look())
 (Pre p0 at(?x))
 (Constraint Duration[10,10](task)))
(:method
 (Head tour())
 (Sub s1 !go(b))
 (Sub s2 !go(c))
 (Sub s3 !go(d))
 (Sub s4 !look())
 (Ordering s1 s2)
 (Ordering s2 s3)
 (Ordering s3 s4)
 (Constraint Before(s1,s2))
 (Constraint Before(s2,s3))
 (Constraint Before(s3,s4)))
)";

const std::string kTourProblem = R"((Problem
(ArgumentSymbols a b c d)
(Fluent f0 at(a))
(Constraint Release[0,0](f0))
(Task g1 tour())
)
)";

test::OnOff tour_on_off(const std::string& domain, const std::string& name) {
  search::PlannerOptions o;
  o.limits.time_seconds = 20;
  o.ordering = heuristics::ValueOrdering::parse("oldest");
  return test::solve_on_off(test::write_temp(name + ".ddl", domain), test::write_temp(name + ".pdl", kTourProblem), o,
                            [](search::PlannerOptions& p, bool on) { p.drop_ended_supports = on; });
}

TEST(EndedSupports, FluentsClosedBeforeTheTaskStartsAreNotOffered) {
  auto [on, off] = tour_on_off(kTour, "tour");
  ASSERT_TRUE(on.found && off.found);
  EXPECT_EQ(on.actions, off.actions);
  ASSERT_EQ(on.actions.size(), 4u);
  // at(a), at(b), at(c): offered and rejected without the filter, not offered with it.
  EXPECT_EQ(off.stats.meta_values, on.stats.meta_values + 3);
  EXPECT_EQ(off.stats.inconsistent, on.stats.inconsistent + 3);
}

TEST(EndedSupports, AFluentThatMayStillHoldIsKept) {
  // !look() planned last but not ordered in time: every at fluent may hold when it starts.
  std::string domain = test::replace_once(kTour, " (Constraint Before(s3,s4)))", ")");
  auto [on, off] = tour_on_off(domain, "tour_unordered");
  ASSERT_TRUE(on.found && off.found);
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
  EXPECT_EQ(on.stats.inconsistent, off.stats.inconsistent);
}

TEST(EndedSupports, AnExplicitRelationIsReadFromTheSchemasOwnNetwork) {
  // With an explicit relation the default one is not posted: how late the support must end
  // comes from During(task,p0) (at(?x) outlasts !look()), and the same three are left out.
  std::string domain = test::replace_once(kTour, " (Pre p0 at(?x))\n (Constraint Duration[10,10](task)))",
                                          " (Pre p0 at(?x))\n (Constraint During(task,p0))\n"
                                          " (Constraint Duration[10,10](task)))");
  auto [on, off] = tour_on_off(domain, "tour_during");
  ASSERT_TRUE(on.found && off.found);
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(off.stats.meta_values, on.stats.meta_values + 3);
}

// Generated RACE problems (hand-written thesis domain) with and without guess-ordering: the
// same first plan, never more meta-values.
TEST(EndedSupports, SamePlanOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed, guess] : {std::tuple{2, 1, false}, std::tuple{3, 1, false}, std::tuple{2, 1, true},
                                     std::tuple{4, 2, true}, std::tuple{6, 3, true}, std::tuple{8, 5, true}}) {
    auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                        test::race_thesis_options(guess),
                                        [](search::PlannerOptions& o, bool m) { o.drop_ended_supports = m; });
    ASSERT_TRUE(on.found && off.found) << goals << " goals, seed " << seed << ", guess " << guess;
    EXPECT_EQ(on.actions, off.actions) << goals << " goals, seed " << seed << ", guess " << guess;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << goals << " goals, seed " << seed;
  }
}

// Problems of the CHIMP oracle in their recorded configurations: the same plan.
TEST(EndedSupports, SamePlanOnOracleProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  for (test::OracleSample& c : test::oracle_samples()) {
    auto [on, off] = test::solve_on_off(c.domain, c.problem, c.options,
                                        [](search::PlannerOptions& o, bool m) { o.drop_ended_supports = m; });
    EXPECT_TRUE(on.found) << c.name;
    EXPECT_EQ(on.actions, off.actions) << c.name;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values) << c.name;
  }
}

}  // namespace
}  // namespace sc::chimp
