// The HTN forward check (chimp/meta/htn_supply.hpp): a task none of whose meta-values applies
// and which only tasks forced to start after it, or planned after it, could supply is a dead
// end as soon as it exists. Hand-made domain: job() = look(k1), look(k2), !use(t), in planning order; the only
// way to get token(t) is !make(t) under later(), which the problem puts after job() or
// before it. The looks have 20 choices each, so a search that notices the starved !use only
// when it is ready tries 400 combinations first.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "chimp/meta/htn_schema.hpp"
#include "chimp/meta/htn_supply.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/run_problem.hpp"
#include "chimp/temporal/allen.hpp"
#include "generators/race_problem.hpp"
#include "generators/seeded_random.hpp"
#include "plan/plan_text.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kErrands = std::string{R"((HybridHTNDomain Errands)
(MaxArgs 2)
(PredicateSymbols mark token !use !make look job later)
)"} + test::kUseAndMakeOperators + R"((:method
 (Head look(?k))
 (Pre p0 mark(?k ?x)))
(:method
 (Head job())
 (Sub s1 look(?a))
 (Sub s2 look(?b))
 (Sub s3 !use(?t))
 (Values ?a k1)
 (Values ?b k2)
 (Values ?t t)
 (Ordering s1 s2)
 (Ordering s2 s3))
(:method
 (Head later())
 (Sub s1 !make(?t))
 (Values ?t t))
)";

std::string errands_problem(const char* order) {
  std::string marks;
  std::string fluents;
  for (int i = 0; i < 20; ++i) {
    marks += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(k1 x{0}))\n(Fluent n{0} mark(k2 x{0}))\n", i);
  }
  return fmt::format("(Problem\n(ArgumentSymbols k1 k2 t{})\n{}(Task g1 job())\n(Task g2 later())\n{}\n)\n", marks,
                     fluents, order);
}

search::RunResult run_errands(const char* order, const char* file, bool forward_check) {
  std::string ddl = test::write_temp("errands.ddl", kErrands);
  std::string pdl = test::write_temp(file, errands_problem(order));
  search::PlannerOptions options;
  options.forward_check = forward_check;
  options.limits.time_seconds = 20;
  return search::run_problem(ddl, pdl, std::move(options), true);
}

TEST(ForwardCheck, ATaskOnlyALaterOrLaterPlannedTaskCouldSupplyIsADeadEndAtOnce) {
  struct Case {
    const char* order;
    const char* file;
    uint64_t meta_values;
  };
  const std::vector<Case> cases = {
      // later() forced to start after job(): later, !make, job (cut); every expansion of job
      // is cut before any look is tried. Both top-level tasks read nothing, so neither can
      // gain a value: the search branches on later() alone (fixed tasks first), and on !make
      // alone below it, which proves "no plan" without trying job first (5 values before).
      {"(Constraint Before(g1,g2))", "errands_after.pdl", 3},
      // No temporal order, but later() is expanded only after job() and all its subtasks are
      // planned (planning order, as guess-ordering makes it): job's expansion, cut at once.
      {"(Ordering g1 g2)", "errands_planned_after.pdl", 1},
  };
  for (const Case& c : cases) {
    search::RunResult on = run_errands(c.order, c.file, true);
    search::RunResult off = run_errands(c.order, c.file, false);
    EXPECT_FALSE(on.found || off.found) << c.order;
    EXPECT_FALSE(on.limit_reached || off.limit_reached) << c.order;
    EXPECT_GE(off.meta_values, 400u) << c.order;  // every pair of looks before !use is reached
    EXPECT_EQ(on.meta_values, c.meta_values) << c.order;
  }
}

// The same with the starved task compound and ready at once: job() = look(k1), look(k2),
// take(t) with take unordered, and take's only method reads token(t). A ready compound task
// is checked only for having no value at all, which is the case here: later() is planned
// only after job().
TEST(ForwardCheck, ACompoundTaskWithoutValuesThatOnlyALaterTaskCouldSupplyIsADeadEndAtOnce) {
  std::string domain = test::replace_once(kErrands, "(Sub s3 !use(?t))", "(Sub s3 take(?t))");
  domain = test::replace_once(domain, "!make look job later)", "!make look job later take)");
  domain = test::replace_once(domain, " (Ordering s2 s3)", "");
  domain = test::replace_once(domain, "(:method\n (Head later())",
                              "(:method\n (Head take(?k))\n (Pre p0 token(?k))\n (Sub s1 !use(?k)))\n"
                              "(:method\n (Head later())");
  std::string ddl = test::write_temp("errands_take.ddl", domain);
  std::string pdl = test::write_temp("errands_take.pdl", errands_problem("(Ordering g1 g2)"));
  for (bool check : {true, false}) {
    search::PlannerOptions options;
    options.forward_check = check;
    options.limits.time_seconds = 20;
    search::RunResult r = search::run_problem(ddl, pdl, std::move(options), true);
    EXPECT_FALSE(r.found || r.limit_reached);
    if (check) {
      EXPECT_LE(r.meta_values, 10u);  // every expansion of job is cut before any look is tried
    } else {
      EXPECT_GE(r.meta_values, 400u);
    }
  }
}

TEST(ForwardCheck, ASupplierThatMayComeFirstKeepsTheTaskAlive) {
  search::RunResult on = run_errands("(Constraint Before(g2,g1))", "errands_before.pdl", true);
  search::RunResult off = run_errands("(Constraint Before(g2,g1))", "errands_before.pdl", false);
  ASSERT_TRUE(on.found);
  EXPECT_TRUE(on.check.ok());
  EXPECT_EQ(on.operators, 2u);  // !make then !use
  ASSERT_TRUE(off.found);
  EXPECT_EQ(on.makespan, off.makespan);
  EXPECT_EQ(on.meta_values, off.meta_values);  // nothing to cut
}

// On generated RACE problems in the thesis configuration the forward check cuts only
// subtrees without a plan: the same plan (actions and windows), with fewer meta-values.
// race-g3-s2 thrashed over old arm postures under a blind move that could never happen.
TEST(ForwardCheck, SamePlanFewerMetaValuesOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed] : {std::pair{2, 1}, std::pair{3, 2}}) {
    auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                        test::race_thesis_options(true),
                                        [](search::PlannerOptions& o, bool check) { o.forward_check = check; });
    ASSERT_TRUE(on.found && off.found) << goals << " goals, seed " << seed;
    EXPECT_EQ(on.actions, off.actions) << goals << " goals, seed " << seed;
    EXPECT_LE(on.stats.meta_values, off.stats.meta_values);
    if (goals == 3) {
      EXPECT_LT(on.stats.meta_values * 10, off.stats.meta_values);  // measured 430 against 22213
    }
  }
}

// A domain whose effects may start before their action breaks the containment the test
// relies on, so the check switches itself off there.
TEST(ForwardCheck, DomainsThatPlaceEffectsBeforeTheirTaskAreNotChecked) {
  std::string sound_ddl = test::write_temp("errands.ddl", kErrands);
  std::string odd = kErrands;
  odd.replace(odd.find("(Add e0 token(?k))"), 18, "(Add e0 token(?k))\n (Constraint Before(e0,task))");
  std::string odd_ddl = test::write_temp("errands_odd.ddl", odd);
  std::string pdl = test::write_temp("errands_after.pdl", errands_problem("(Constraint Before(g1,g2))"));
  for (auto [ddl, sound] : {std::pair{sound_ddl, true}, std::pair{odd_ddl, false}}) {
    Domain domain = load_domain(ddl);
    Problem problem = load_problem(pdl, domain);
    meta::CompiledDomain compiled = meta::compile_domain(domain, problem);
    EXPECT_EQ(meta::TaskSupply(compiled, false, 3'600'000).sound(), sound) << ddl;
  }
}

// distance_at_most agrees with the exact max_distance on random networks.
TEST(ForwardCheck, DistanceAtMostAgreesWithMaxDistance) {
  generators::SeededRandom random(7);
  for (int round = 0; round < 30; ++round) {
    Stn stn(1000);
    std::vector<PointId> points;
    for (int i = 0; i < 12; ++i) points.push_back(stn.add_point());
    for (int i = 0; i < 25; ++i) {
      PointId a = points[random.below(points.size())];
      PointId b = points[random.below(points.size())];
      if (a == b) continue;
      Time lo = static_cast<Time>(random.below(200)) - 100;
      (void)stn.add_constraint({a, b, lo, lo + static_cast<Time>(random.below(300))});
    }
    for (PointId a : points) {
      for (PointId b : points) {
        Time exact = stn.max_distance(a, b);
        for (Time bound : {exact - 1, exact, exact + 1}) {
          EXPECT_EQ(stn.distance_at_most(a, b, bound), exact <= bound) << a << " " << b << " " << bound;
        }
      }
    }
  }
}

}  // namespace
}  // namespace sc::chimp
