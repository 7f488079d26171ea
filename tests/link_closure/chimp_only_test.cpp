// A CHIMP program that links sc_chimp and nothing else of the project: it reads the bundled
// restaurant domain, plans, checks and exports the plan. That it links at all shows that
// CHIMP's reader, model, search and plan export need no Lisp; check_no_lisp.cmake shows
// that no Lisp symbol came along.
#include <gtest/gtest.h>

#include <string>

#include "chimp/search/plan_export.hpp"
#include "chimp/search/run_problem.hpp"

namespace sc::chimp {
namespace {

const std::string kRestaurant = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant";

TEST(ChimpOnly, PlansAndChecksTheBundledServeCoffeeProblem) {
  search::PlannerOptions options;
  options.limits.time_seconds = 60;
  const auto result =
      search::run_problem(kRestaurant + "/restaurant.ddl", kRestaurant + "/serve_coffee.pdl", std::move(options), true);
  ASSERT_TRUE(result.found);
  EXPECT_GT(result.operators, 0U);
  ASSERT_TRUE(result.checked);
  EXPECT_TRUE(result.check.ok()) << (result.check.problems.empty() ? "" : result.check.problems.front());
}

TEST(ChimpOnly, AMissingDomainFileIsAnErrorNotACrash) {
  EXPECT_THROW((void)search::run_problem(kRestaurant + "/no-such.ddl", kRestaurant + "/serve_coffee.pdl", {}, false),
               std::exception);
}

}  // namespace
}  // namespace sc::chimp
