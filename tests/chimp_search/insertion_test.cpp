// Online task insertion (thesis §5.5, §6.2.2): a new goal task is added to a solved network
// and merged by continuing the search, not by planning from scratch.
#include <gtest/gtest.h>

#include "chimp/search/run_problem.hpp"
#include "support/diagnostic.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using test::kInputs;
using test::kOracle;
using test::kRestaurant;

search::PlannerOptions unifying() {
  search::PlannerOptions options;
  options.htn_unification = true;
  return options;
}

// A merged insertion: the plan passes the check, and the new task added actions of its own
// (its grasp and placement) while sharing the drives already planned.
void expect_merged(const search::RunResult& r) {
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.check.ok()) << (r.check.problems.empty() ? "" : r.check.problems.front());
  EXPECT_GT(r.operators, r.operators_before_insertion);
  EXPECT_LT(r.operators, 2 * r.operators_before_insertion);
  ::testing::Test::RecordProperty("insertion_ms", std::to_string(r.insertion_seconds * 1000.0));
  ::testing::Test::RecordProperty("actions", std::to_string(r.operators));
  ::testing::Test::RecordProperty("compound_tasks", std::to_string(r.compound_tasks));
}

TEST(OnlineInsertion, MilkTaskMergedIntoRunningCoffeePlan) {
  auto r = search::run_problem(kRestaurant + "/restaurant.ddl", kRestaurant + "/move_coffee.pdl", unifying(), true,
                               {std::nullopt, kRestaurant + "/add_milk_task.pdl"});
  expect_merged(r);
}

TEST(OnlineInsertion, ThesisScenarioOnTheRepositoryDomain) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  std::string text = test::read_text(kInputs + "/problems/test_m_serve_coffee_problem_1.pdl");
  text = test::replace_once(text, " (Task t0 serve_coffee_to_guest(placingAreaNorthLeftTable2))",
                            " (Task t0 move_object(coffeeJug1 placingAreaNorthLeftTable2))");
  std::string pdl = test::write_temp("move_coffee_only.pdl", text);
  auto r = search::run_problem(kInputs + "/domains/ordered_domain.ddl", pdl, unifying(), true,
                               {"move_object(milkPot1 placingAreaNorthLeftTable2)", std::nullopt});
  expect_merged(r);
}

TEST(OnlineInsertion, UnknownTaskIsBadInput) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  EXPECT_THROW(search::run_problem(kInputs + "/domains/ordered_domain.ddl",
                                   kInputs + "/problems/test_m_adapt_torso.pdl", {}, false,
                                   {"fly_to(moon)", std::nullopt}),
               Error);
}

}  // namespace
}  // namespace sc::chimp
