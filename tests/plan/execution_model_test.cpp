#include "plan/execution_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "plan/plan_reader.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

ExecutionModel model_of(const std::string& text, const std::string& name = "m.model") {
  return ExecutionModel::parse(test::add_source(name, text));
}

std::string error_of(const std::string& text, const std::string& name) {
  try {
    model_of(text, name);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

Plan plan_of(const std::vector<Action>& actions) {
  Plan plan;
  plan.planner = "shop";
  plan.actions = actions;
  return plan;
}

TEST(ExecutionModel, ReadsUnitResourcesRulesAndTables) {
  ExecutionModel m = model_of(
      "unit s   # seconds\n"
      "resource base\n"
      "resource objMove 2\n"
      "bookkeeping CNT step\n"
      "causal At\n"
      "table travel 2\n"
      "  a b 4\n"
      "  * * [3, INF]\n"
      "end\n"
      "operator !move ?to\n"
      "  duration lookup travel ^$1 $1\n"
      "  uses base objMove:2\n");
  EXPECT_EQ(m.time_unit(), "s");
  EXPECT_EQ(m.ms_per_unit(), 1000);
  ASSERT_EQ(m.resources().size(), 2U);
  EXPECT_EQ(m.resources()[1].name, "objMove");
  EXPECT_EQ(m.resources()[1].capacity, 2);
  EXPECT_EQ(m.bookkeeping(), (std::vector<std::string>{"CNT", "STEP"}));
  EXPECT_EQ(m.causal(), (std::vector<std::string>{"AT"}));
  const LookupTable* t = m.table("travel");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->rows.size(), 2U);
  EXPECT_FALSE(t->rows[1].range.max.has_value());
  auto rules = m.rules_of("!MOVE");
  ASSERT_EQ(rules.size(), 1U);
  EXPECT_TRUE(rules[0]->args[0].variable);
  ASSERT_TRUE(rules[0]->duration);
  EXPECT_EQ(rules[0]->duration->kind, DurationSpec::Kind::Lookup);
  EXPECT_EQ(rules[0]->duration->keys[0].kind, LookupKey::Kind::PreviousArgument);
  EXPECT_EQ(rules[0]->uses[1].amount, 2);
}

// Uses add up over matching rules; the duration comes from the one rule that gives it;
// argument constants match case-insensitively.
TEST(ExecutionModel, GroundsActionsByArgumentPatterns) {
  ExecutionModel m = model_of(
      "unit ms\nresource base\nresource leftArm1\nresource rightArm1\n"
      "operator !pick ?o ?arm\n  duration [7, 9]\n  uses base\n"
      "operator !pick ?o leftArm1\n  uses leftArm1\n"
      "operator !pick ?o rightArm1\n  uses rightArm1\n");
  auto usage = m.ground(plan_of({test::make_action("!PICK", {"MUG1", "LEFTARM1"}),
                                 test::make_action("!PICK", {"MUG2", "RIGHTARM1"}),
                                 test::make_action("!PICK", {"MUG3", "THIRDARM"})}));
  ASSERT_EQ(usage.size(), 3U);
  EXPECT_EQ(resource_names(usage[0]), (std::vector<std::string>{"base", "leftArm1"}));
  EXPECT_EQ(resource_names(usage[1]), (std::vector<std::string>{"base", "rightArm1"}));
  EXPECT_EQ(resource_names(usage[2]), (std::vector<std::string>{"base"}));
  EXPECT_EQ(usage[0].duration.min, 7);
  EXPECT_EQ(usage[0].duration.max, 9);
}

// ^$1 reads the previous action that looked up the same table; the first lookup has no
// previous action and only matches '*'.
TEST(ExecutionModel, LooksUpDurationsFromThePreviousDestination) {
  ExecutionModel m = model_of(
      "unit ms\n"
      "table travel 2\n  a b 4\n  b a [6, 8]\n  * b 11\n  * * 20\nend\n"
      "operator !move ?to\n  duration lookup travel ^$1 $1\n"
      "operator !wait\n  duration 1\n");
  auto usage = m.ground(plan_of({test::make_action("!MOVE", {"B"}), test::make_action("!WAIT"),
                                 test::make_action("!MOVE", {"A"}), test::make_action("!MOVE", {"B"}),
                                 test::make_action("!MOVE", {"C"})}));
  EXPECT_EQ(usage[0].duration.min, 11);  // no previous drive: the '* b' row
  EXPECT_EQ(usage[1].duration.min, 1);
  EXPECT_EQ(usage[2].duration.min, 6);  // from b to a
  EXPECT_EQ(usage[2].duration.max, 8);
  EXPECT_EQ(usage[3].duration.min, 4);   // from a to b
  EXPECT_EQ(usage[4].duration.min, 20);  // from b to c: only '* *'
}

TEST(ExecutionModel, GroundingErrorsNameTheAction) {
  ExecutionModel m = model_of(
      "unit ms\nresource r 2\ntable t 1\n  a 1\nend\n"
      "operator !a\n  duration 1\n  uses r\n"
      "operator !a\n  uses r:2\n"
      "operator !b ?x\n  uses r\n"
      "operator !c ?x\n  duration lookup t $1\n",
      "g.model");
  auto error = [&](const Action& a) {
    try {
      (void)m.ground(plan_of({a}));
    } catch (const Error& e) {
      return e.render();
    }
    return std::string();
  };
  EXPECT_EQ(error(test::make_action("!Z")), "error: the execution model has no rule for (!Z)");
  EXPECT_EQ(error(test::make_action("!B", {"X"})),
            "error: no rule of the execution model that matches (!B X) gives its duration");
  EXPECT_EQ(error(test::make_action("!A")), "g.model:6:10: error: (!A) uses 3 of 'r', whose capacity is 2");
  EXPECT_EQ(error(test::make_action("!C", {"Q"})), "g.model:14:3: error: table 't' has no row for (Q) of (!C Q)");
}

TEST(ExecutionModel, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("unit ms\nresourse base\n", "e1.model"),
            "e1.model:2:1: error: expected unit, resource, bookkeeping, causal, table, operator, duration or uses, "
            "found 'resourse'");
  EXPECT_EQ(error_of("operator !a\n  duration 9223372036854775807\n", "e2.model"),
            "e2.model:2:12: error: a duration '9223372036854775807' is too large (at most 1000000000000000)");
  EXPECT_EQ(error_of("operator !a\n  duration 1000000000000001\n", "e3.model"),
            "e3.model:2:12: error: a duration '1000000000000001' is too large (at most 1000000000000000)");
  EXPECT_EQ(error_of("operator !a\n  duration [5, 3]\n", "e4.model"),
            "e4.model:2:16: error: the maximum 3 is below the minimum 5");
  EXPECT_EQ(error_of("operator !a\n  duration [5 3]\n", "e5.model"),
            "e5.model:2:15: error: expected ',' between the minimum and the maximum, found '3'");
  EXPECT_EQ(error_of("operator !a\n  duration [5,\n", "e6.model"),
            "e6.model:2:15: error: expected the maximum duration (or INF) after ','");
  EXPECT_EQ(error_of("resource r 1\noperator !a\n  uses r arm\n", "e7.model"),
            "e7.model:3:10: error: resource 'arm' is not declared (expected 'resource arm [CAPACITY]' before)");
  EXPECT_EQ(error_of("resource r 2\noperator !a\n  uses r:3\n", "e8.model"),
            "e8.model:3:8: error: amount 3 of 'r' exceeds its capacity 2");
  EXPECT_EQ(error_of("resource r 2\noperator !a\n  uses r:x\n", "e9.model"),
            "e9.model:3:10: error: expected a positive amount after ':', found 'x'");
  EXPECT_EQ(error_of("table t 1\n  a 3\n", "e10.model"), "e10.model:1:1: error: table 't' has no 'end'");
  EXPECT_EQ(error_of("  duration 3\n", "e11.model"),
            "e11.model:1:3: error: 'duration' outside an operator rule: expected 'operator NAME ARG...' before it");
  EXPECT_EQ(error_of("operator !a ?x\n  duration 1\noperator !A k\n  duration 2\n", "e12.model"),
            "e12.model:4:3: error: this rule and the one at e12.model:1:10 can match the same action and both give "
            "a duration");
  EXPECT_EQ(error_of("operator !a ?x\n  duration 1\noperator !a ?x ?y\n", "e13.model"),
            "e13.model:3:10: error: !a has 2 argument(s) here but 1 at e13.model:1:10");
  EXPECT_EQ(error_of("table t 2\n a b 1\nend\noperator !a ?x\n  duration lookup t $1\n", "e14.model"),
            "e14.model:5:21: error: table 't' has 2 keys, the lookup gives 1");
  EXPECT_EQ(error_of("operator !a ?x\n  duration lookup t $1\n", "e15.model"),
            "e15.model:2:19: error: no table 't' is defined before this line");
  EXPECT_EQ(error_of("table t 1\n a 1\nend\noperator !a ?x\n  duration lookup t $2\n", "e16.model"),
            "e16.model:5:21: error: expected $N with N between 1 and the rule's 1 argument(s), found '$2'");
  EXPECT_EQ(error_of("resource r 0\n", "e17.model"), "e17.model:1:12: error: expected a positive capacity, found 0");
  EXPECT_EQ(error_of("resource r\nresource r 2\n", "e18.model"),
            "e18.model:2:10: error: resource 'r' is already declared at e18.model:1:10");
  EXPECT_EQ(error_of("unit ms\nunit s\n", "e19.model"), "e19.model:2:1: error: the time unit is already given");
  EXPECT_EQ(error_of("operator !a\n  duration -1\n", "e20.model"),
            "e20.model:2:12: error: expected a duration (a non-negative integer), found '-1'");
}

TEST(ExecutionModel, SerialScheduleRejectsOverflowingMakespans) {
  ExecutionModel m = model_of("unit ms\noperator !a\n  duration 1000000000000000\n");
  Plan plan;
  for (int i = 0; i < 9300; ++i) plan.actions.push_back(test::make_action("!A"));
  EXPECT_THROW(schedule_serially(plan, m), Error);
  plan.actions.resize(9000);
  EXPECT_EQ(schedule_serially(plan, m), 9'000'000'000'000'000'000);
}

// The bundled models describe every action of the plans they are for.
TEST(ExecutionModel, RestaurantModelCoversEveryExpectedPlan) {
  const std::filesystem::path dir = std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  ExecutionModel m = ExecutionModel::load((dir / "restaurant.model").string());
  EXPECT_EQ(m.ms_per_unit(), 1000);
  size_t plans = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "expected")) {
    if (entry.path().extension() != ".plan") continue;
    Plan plan = load_shop_plan(entry.path().string(), 1);
    int64_t serial = schedule_serially(plan, m);
    EXPECT_GT(serial, 0) << entry.path();
    ++plans;
  }
  EXPECT_EQ(plans, 8U);
}

TEST(ExecutionModel, Pr2ModelCoversTheRacePlans) {
  const std::filesystem::path plans = std::filesystem::path(test::shared_dir()) / "oracle/shop3/race/plans";
  if (!std::filesystem::exists(plans)) GTEST_SKIP() << "no " << plans;
  ExecutionModel m =
      ExecutionModel::load((std::filesystem::path(SHOPCHIMP_SOURCE_DIR) / "examples/race/pr2.model").string());
  size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(plans)) {
    Plan plan = load_shop_plan(entry.path().string(), 1);
    EXPECT_GT(schedule_serially(plan, m), 0) << entry.path();
    ++count;
  }
  EXPECT_EQ(count, 6U);
}

}  // namespace
}  // namespace sc::plan
