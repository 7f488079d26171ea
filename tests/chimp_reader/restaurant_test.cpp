// The bundled restaurant-waiter CHIMP domain (domains/chimp/restaurant) and its problems load
// without warnings, and their structure is what the modelling notes promise.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "chimp/model/load.hpp"
#include "tests/chimp_reader/test_support.hpp"

namespace sc::chimp {
namespace {

using testing::text;

const std::string kDir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant/";

const Domain& restaurant() {
  static const Domain domain = load_domain(kDir + "restaurant.ddl");
  return domain;
}

const ProblemConstraint* constraint_on_task(const Problem& p, Relation relation) {
  for (const auto& c : p.constraints)
    if (c.relation == relation && c.from.kind == ProblemRef::Kind::Task) return &c;
  return nullptr;
}

bool on(const Problem& p, const std::string& object, const std::string& area) {
  return std::any_of(p.fluents.begin(), p.fluents.end(), [&](const GroundFluent& f) {
    return p.text(f.predicate) == "On" && p.text(f.args[0]) == object &&
           p.text(f.args[1]) == area;
  });
}

TEST(RestaurantDomain, LoadsWithoutWarnings) {
  const Domain& d = restaurant();
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_EQ(text(d, d.name), "RestaurantWaiter");
  EXPECT_EQ(d.operators.size(), 11u);  // (:operator lines in the file
  EXPECT_EQ(d.methods.size(), 24u);    // (:method lines
  EXPECT_EQ(d.resources.size(), 6u);
  EXPECT_EQ(d.state_variables.size(), 5u);
  EXPECT_TRUE(d.fluent_resource_usages.empty());
  std::set<SymbolId> actions, tasks;
  for (const auto& op : d.operators) actions.insert(op.name());
  for (const auto& m : d.methods) tasks.insert(m.name());
  EXPECT_EQ(actions.size(), 8u);
  EXPECT_EQ(tasks.size(), 12u);
  // Grasping with the left arm uses leftArm: (Param 2 leftArm1) on !pick_up_object(?o ?arm).
  const Schema& pick = d.operators[d.operators_for(d.symbols->intern("!pick_up_object"))[0]];
  ASSERT_EQ(pick.resource_usages.size(), 4u);
  EXPECT_EQ(text(d, d.resources[pick.resource_usages[2].resource].name), "leftArm");
  ASSERT_EQ(pick.resource_usages[2].params.size(), 1u);
  EXPECT_EQ(pick.resource_usages[2].params[0].position, 2u);
  EXPECT_EQ(d.operators_for(d.symbols->intern("!move_base")).size(), 2u);
  EXPECT_EQ(d.methods_for(d.symbols->intern("drive_robot")).size(), 3u);
}

// Every subtask names a task whose schemas take the same number of arguments, so no
// decomposition can fail for a reason the reader cannot see.
TEST(RestaurantDomain, SubtasksMatchHeadArities) {
  const Domain& d = restaurant();
  for (const auto& method : d.methods) {
    for (const auto& sub : method.subtasks) {
      SCOPED_TRACE(text(d, sub.fluent.predicate));
      std::vector<const Schema*> schemas;
      for (uint32_t i : d.operators_for(sub.fluent.predicate)) schemas.push_back(&d.operators[i]);
      for (uint32_t i : d.methods_for(sub.fluent.predicate)) schemas.push_back(&d.methods[i]);
      ASSERT_FALSE(schemas.empty());
      for (const Schema* s : schemas) EXPECT_EQ(s->head.args.size(), sub.fluent.args.size());
    }
  }
}

// The far drive is what keeps the kitchen sugar out of a 20 minute plan: one far drive alone
// fills the whole deadline.
TEST(RestaurantDomain, FarDrivesExceedTheDeadline) {
  const Domain& d = restaurant();
  const auto& drives = d.operators_for(d.symbols->intern("!move_base"));
  ASSERT_EQ(drives.size(), 2u);
  const Schema& far = d.operators[drives[1]];
  const auto& duration = far.temporal.back();
  ASSERT_EQ(duration.relation, Relation::Duration);
  EXPECT_EQ(duration.bounds, (std::vector<Bounds>{{1200000, kInf}}));
  // Its Route precondition is restricted to `far`.
  ASSERT_EQ(far.preconditions.size(), 2u);
  EXPECT_EQ(text(d, far.preconditions[1].fluent.predicate), "Route");
  auto restriction = std::find_if(far.restrictions.begin(), far.restrictions.end(),
                                  [&](const ValueRestriction& r) {
                                    return far.variables[r.variable] == "far";
                                  });
  ASSERT_NE(restriction, far.restrictions.end());
  EXPECT_EQ(restriction->symbols, (std::vector<SymbolId>{d.symbols->intern("far")}));
}

TEST(RestaurantProblems, ServeCoffeeWithMilkAndSugar) {
  Problem p = load_problem(kDir + "serve_coffee.pdl", restaurant());
  EXPECT_TRUE(p.warnings.empty());
  ASSERT_EQ(p.tasks.size(), 1u);
  EXPECT_EQ(p.text(p.tasks[0].predicate), "serve_coffee_to_guest");
  const auto* deadline = constraint_on_task(p, Relation::Deadline);
  ASSERT_NE(deadline, nullptr);
  EXPECT_EQ(deadline->bounds, (std::vector<Bounds>{{0, 1200000}}));  // 20 minutes
  EXPECT_TRUE(on(p, "coffeeJug1", "placingAreaCounter1"));
  EXPECT_TRUE(on(p, "milkPot1", "placingAreaCounter1"));
  EXPECT_TRUE(on(p, "sugarPot2", "placingAreaTable1"));
  EXPECT_TRUE(on(p, "sugarPot1", "placingAreaCounter2"));
  // The sugar pot is chosen through the Sugar type, bound late by move_object.
  EXPECT_EQ(p.instances_of(p.symbols->intern("Sugar")),
            (std::vector<SymbolId>{p.symbols->intern("sugarPot1"), p.symbols->intern("sugarPot2")}));
  const Domain& d = restaurant();
  const Schema& serve = d.methods[d.methods_for(d.symbols->intern("serve_coffee_to_guest"))[0]];
  auto by_type = std::count_if(serve.restrictions.begin(), serve.restrictions.end(),
                               [](const ValueRestriction& r) { return r.by_type(); });
  EXPECT_EQ(by_type, 2);  // ?sugar Sugar, ?placingArea GuestPlacingArea
  // Every fluent is released at 0.
  for (uint32_t i = 0; i < p.fluents.size(); ++i) {
    auto on_fluent = p.constraints_on({ProblemRef::Kind::Fluent, i});
    ASSERT_EQ(on_fluent.size(), 1u) << p.text(p.fluents[i].label);
    EXPECT_EQ(p.constraints[on_fluent[0]].relation, Relation::Release);
  }
}

TEST(RestaurantProblems, FarSugarVariant) {
  Problem p = load_problem(kDir + "serve_coffee_far_sugar.pdl", restaurant());
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_TRUE(on(p, "sugarPot1", "placingAreaCounter2"));
  EXPECT_FALSE(on(p, "sugarPot2", "placingAreaTable1"));
  const auto* deadline = constraint_on_task(p, Relation::Deadline);
  ASSERT_NE(deadline, nullptr);
  EXPECT_EQ(deadline->bounds, (std::vector<Bounds>{{0, 3000000}}));  // 50 minutes
  EXPECT_EQ(p.instances_of(p.symbols->intern("Sugar")).size(), 1u);
}

TEST(RestaurantProblems, MilkTaskAddedDuringExecution) {
  Problem initial = load_problem(kDir + "move_coffee.pdl", restaurant());
  EXPECT_TRUE(initial.warnings.empty());
  ASSERT_EQ(initial.tasks.size(), 1u);
  EXPECT_EQ(initial.text(initial.tasks[0].predicate), "move_object");
  EXPECT_EQ(initial.text(initial.tasks[0].args[0]), "coffeeJug1");

  Problem added = load_problem(kDir + "add_milk_task.pdl", restaurant());
  EXPECT_TRUE(added.warnings.empty());
  EXPECT_TRUE(added.fluents.empty());
  ASSERT_EQ(added.tasks.size(), 1u);
  EXPECT_EQ(added.text(added.tasks[0].args[0]), "milkPot1");
  const auto* release = constraint_on_task(added, Relation::Release);
  ASSERT_NE(release, nullptr);
  EXPECT_EQ(release->bounds, (std::vector<Bounds>{{20000, kInf}}));
  // The inserted task's constants all occur in the running problem.
  for (SymbolId arg : added.tasks[0].args) EXPECT_TRUE(initial.is_argument_symbol(arg));
}

}  // namespace
}  // namespace sc::chimp
