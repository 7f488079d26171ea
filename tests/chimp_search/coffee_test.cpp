// Serve coffee with milk and sugar (thesis §6.2.1, Listing 6.3) on the thesis' domain D.1,
// on the repository variant the Java oracle ran, and on the bundled restaurant domain.
#include <gtest/gtest.h>

#include <algorithm>

#include "chimp/check/plan_check.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/run_problem.hpp"
#include "plan/plan_text.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using test::kInputs;
using test::kListings;
using test::kOracle;
using test::kRestaurant;

struct Solved {
  Domain domain;
  Problem problem;
  std::unique_ptr<search::Planner> planner;
  bool found = false;
  plan::Plan plan;
};

std::unique_ptr<Solved> solve(const std::string& ddl, const std::string& pdl, search::PlannerOptions options = {}) {
  auto s = std::make_unique<Solved>();
  s->domain = load_domain(ddl);
  s->problem = load_problem(pdl, s->domain);
  s->planner = std::make_unique<search::Planner>(s->domain, s->problem, std::move(options));
  s->found = s->planner->plan();
  if (s->found) s->plan = search::export_plan(*s->planner, false);
  return s;
}

std::vector<const plan::Action*> named(const plan::Plan& plan, const std::string& name) {
  std::vector<const plan::Action*> out;
  for (const auto& a : plan.actions) {
    if (a.name == name) out.push_back(&a);
  }
  return out;
}

bool overlap(const plan::Action& a, const plan::Action& b) {
  return std::max(a.time->earliest_start, b.time->earliest_start) < std::min(a.time->earliest_end, b.time->earliest_end);
}

int64_t makespan(const plan::Plan& plan) {
  int64_t m = 0;
  for (const auto& a : plan.actions) m = std::max(m, a.time->earliest_end);
  return m;
}

// The properties Listing 6.3 shows, checked on any serve-coffee plan.
void expect_thesis_properties(const Solved& s, int64_t deadline) {
  ASSERT_TRUE(s.found);
  check::CheckReport report = check::check_plan(*s.planner);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems.front());
  EXPECT_GE(s.plan.actions.size(), 37u);
  EXPECT_LE(s.plan.actions.size(), 40u);
  EXPECT_LE(makespan(s.plan), deadline);
  // Torso and arm motions in parallel: a !move_torso starting with a !tuck_arms.
  bool parallel = false;
  for (const auto* torso : named(s.plan, "!move_torso")) {
    for (const auto* arms : named(s.plan, "!tuck_arms")) parallel |= torso->time->earliest_start == arms->time->earliest_start;
  }
  EXPECT_TRUE(parallel);
  // Both grasps at the counter, separated by the objManCapacity scheduler.
  auto picks = named(s.plan, "!pick_up_object");
  ASSERT_EQ(picks.size(), 3u);
  for (size_t i = 0; i < picks.size(); ++i) {
    for (size_t j = i + 1; j < picks.size(); ++j) EXPECT_FALSE(overlap(*picks[i], *picks[j]));
  }
}

TEST(ServeCoffee, ThesisDomainD1WithOracleProblem) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  auto s = solve(kListings + "/race_domain_D1.ddl", kInputs + "/problems/test_m_serve_coffee_problem_1.pdl");
  expect_thesis_properties(*s, 1'650'000);
  double ms = s->planner->last_plan_seconds() * 1000.0;
  RecordProperty("planning_ms", std::to_string(ms));
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(ms, 100.0);
#endif
}

TEST(ServeCoffee, RepositoryDomainMatchesJavaSizeAndMakespan) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  auto s = solve(kInputs + "/domains/ordered_domain.ddl", kInputs + "/problems/test_m_serve_coffee_problem_1.pdl");
  expect_thesis_properties(*s, 1'650'000);
  // Java CHIMP (results.tsv, cli): 37 operators, makespan 104049 ms.
  EXPECT_LE(s->plan.actions.size(), 37u);
  EXPECT_LE(makespan(s->plan), 104'049);
}

TEST(ServeCoffee, FarSugarIsNotChosenBecauseOfTheDeadline) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  std::string text = test::read_text(kInputs + "/problems/test_m_serve_coffee_problem_1.pdl");
  text = test::replace_once(text, "#(Fluent f10 On(sugarPot1 placingAreaEastRightCounterOS1))",
                            "(Fluent f10 On(sugarPot1 placingAreaEastRightCounterOS1))");
  text = test::replace_once(text, "(Constraint Deadline[0,1650000](t0))", "(Constraint Deadline[0,1200000](t0))");
  std::string pdl = test::write_temp("coffee_far_sugar.pdl", text);
  auto options = search::oracle_options("test", kOracle + "/move_duration_lookup.tsv");
  auto s = solve(kInputs + "/domains/ordered_domain.ddl", pdl, std::move(options));
  ASSERT_TRUE(s->found);
  EXPECT_TRUE(check::check_plan(*s->planner).ok());
  bool near_sugar = false;
  for (const auto& a : s->plan.actions) {
    for (const auto& arg : a.args) {
      EXPECT_NE(arg, "sugarPot1") << plan::action_text(a);
      EXPECT_EQ(arg.find("CounterOS1"), std::string::npos) << plan::action_text(a);
      near_sugar |= arg == "sugarPot2";
    }
  }
  EXPECT_TRUE(near_sugar);
  EXPECT_LE(makespan(s->plan), 1'200'000);
}

TEST(ServeCoffee, BundledRestaurantDomain) {
  auto s = solve(kRestaurant + "/restaurant.ddl", kRestaurant + "/serve_coffee.pdl");
  ASSERT_TRUE(s->found);
  check::CheckReport report = check::check_plan(*s->planner);
  EXPECT_TRUE(report.ok()) << (report.problems.empty() ? "" : report.problems.front());
  EXPECT_LE(makespan(s->plan), 1'200'000);
  for (const auto& a : s->plan.actions) {
    for (const auto& arg : a.args) EXPECT_EQ(arg.find("Counter2"), std::string::npos) << plan::action_text(a);
  }
}

TEST(ServeCoffee, BundledRestaurantFarSugarUsesCounter2) {
  auto s = solve(kRestaurant + "/restaurant.ddl", kRestaurant + "/serve_coffee_far_sugar.pdl");
  ASSERT_TRUE(s->found);
  EXPECT_TRUE(check::check_plan(*s->planner).ok());
  bool counter2 = false;
  for (const auto& a : s->plan.actions) {
    for (const auto& arg : a.args) counter2 |= arg.find("Counter2") != std::string::npos;
  }
  EXPECT_TRUE(counter2);
  EXPECT_LE(makespan(s->plan), 3'000'000);
}

TEST(ServeCoffee, SameInputSamePlan) {
  auto a = solve(kRestaurant + "/restaurant.ddl", kRestaurant + "/serve_coffee.pdl");
  auto b = solve(kRestaurant + "/restaurant.ddl", kRestaurant + "/serve_coffee.pdl");
  ASSERT_TRUE(a->found && b->found);
  ASSERT_EQ(a->plan.actions.size(), b->plan.actions.size());
  for (size_t i = 0; i < a->plan.actions.size(); ++i) {
    EXPECT_EQ(plan::action_text(a->plan.actions[i]), plan::action_text(b->plan.actions[i]));
    EXPECT_EQ(a->plan.actions[i].time->earliest_start, b->plan.actions[i].time->earliest_start);
  }
}

}  // namespace
}  // namespace sc::chimp
