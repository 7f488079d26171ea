// The SHOP2 -> CHIMP translator is checked end to end: the translated files load in the
// CHIMP reader, CHIMP finds a plan, and the SHOP engine accepts that plan (replayed in the
// CHIMP plan's earliest-start order) from the original SHOP problem.
#include <gtest/gtest.h>

#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "lisp/interpreter.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "translators/shop_to_chimp.hpp"

using namespace sc;

namespace {

// A delivery robot: STRIPS-like operators, an ordered and an unordered method, a method
// with two branches and one Lisp test (which the translation must report, not keep).
const char* kDomain = R"(
(defdomain delivery (
  (:operator (!drive ?r ?from ?to)
     ((at ?r ?from) (road ?from ?to))
     ((at ?r ?from))
     ((at ?r ?to)))
  (:operator (!load ?r ?p ?l)
     ((at ?r ?l) (at ?p ?l) (free ?r))
     ((at ?p ?l) (free ?r))
     ((in ?p ?r)))
  (:operator (!unload ?r ?p ?l)
     ((at ?r ?l) (in ?p ?r))
     ((in ?p ?r))
     ((at ?p ?l) (free ?r)))
  (:method (goto ?r ?to)
     here ((at ?r ?to)) ()
     away ((at ?r ?from) (road ?from ?to) (eval (not (eq '?from '?to)))) ((!drive ?r ?from ?to)))
  (:method (deliver ?p ?to)
     ((at ?p ?from) (at ?r ?any))
     (:ordered (goto ?r ?from) (!load ?r ?p ?from) (goto ?r ?to) (!unload ?r ?p ?to)))
  (:method (deliver-both ?p ?q ?to)
     ()
     (:ordered (deliver ?p ?to) (deliver ?q ?to)))))

(defproblem two-parcels delivery
  ((at robot depot) (free robot) (at parcel1 depot) (at parcel2 shop)
   (road depot shop) (road shop depot) (road shop home) (road home shop)
   (road depot home) (road home depot))
  ((deliver-both parcel1 parcel2 home)))
)";


}  // namespace

TEST(ShopToChimp, TranslationReportsWhatCannotBeKept) {
  shop::Loader loader;
  loader.load_text("delivery.lisp", kDomain);
  const shop::Problem& problem = loader.problems().front();
  auto result = translators::translate_shop_to_chimp(loader.domain_for(problem), problem);
  bool eval_dropped = false, branches = false;
  for (const auto& w : result.warnings) {
    eval_dropped |= w.find("precondition (EVAL") != std::string::npos;
    branches |= w.find("GOTO: 2 if-then-else branches") != std::string::npos;
  }
  EXPECT_TRUE(eval_dropped);
  EXPECT_TRUE(branches);
  // Deletes of preconditions close them; ordered subtasks get planning and execution order.
  EXPECT_NE(result.domain_text.find("(Del p1)"), std::string::npos);
  EXPECT_NE(result.domain_text.find("(Ordering s1 s2)"), std::string::npos);
  EXPECT_NE(result.domain_text.find("(Constraint Before(s3,s4))"), std::string::npos);
  EXPECT_NE(result.problem_text.find("(Task t1 DELIVER-BOTH(PARCEL1 PARCEL2 HOME))"), std::string::npos);
}

TEST(ShopToChimp, ChimpPlanOfTranslationIsValidInShop) {
  shop::Loader loader;
  loader.load_text("delivery.lisp", kDomain);
  const shop::Problem& problem = loader.problems().front();
  const shop::Domain& domain = loader.domain_for(problem);
  auto result = translators::translate_shop_to_chimp(domain, problem);

  chimp::Domain chimp_domain = chimp::load_domain_source(SourceManager::global().add("delivery.ddl", result.domain_text));
  chimp::Problem chimp_problem =
      chimp::load_problem_source(SourceManager::global().add("delivery.pdl", result.problem_text), chimp_domain);
  chimp::search::Planner chimp_planner(chimp_domain, chimp_problem, chimp::search::PlannerOptions{});
  ASSERT_TRUE(chimp_planner.plan());
  plan::Plan plan = chimp::search::export_plan(chimp_planner, false);
  ASSERT_FALSE(plan.actions.empty());

  std::vector<lisp::Value> actions;
  for (const auto& a : plan.actions) {
    std::vector<lisp::Value> items{lisp::sym(a.name)};
    for (const auto& arg : a.args) items.push_back(lisp::sym(arg));
    actions.push_back(lisp::list_from(items));
  }
  lisp::Interpreter interpreter;
  shop::Planner shop_planner(domain, interpreter);
  auto replay = shop_planner.replay(problem, actions);
  EXPECT_TRUE(replay.ok) << "step " << replay.failed_step << ": " << replay.reason;
  // The SHOP plan has the same length: both planners deliver the two parcels the same way.
  shop::PlanOptions options;
  auto shop_result = shop_planner.plan(problem, options);
  ASSERT_EQ(shop_result.plans.size(), 1u);
  EXPECT_EQ(shop_result.plans[0].steps.size(), plan.actions.size());
}
