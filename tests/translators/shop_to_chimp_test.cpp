// The SHOP2 -> CHIMP translator is checked end to end: the translated files load in the
// CHIMP reader, CHIMP finds a plan, and the SHOP engine accepts that plan (replayed in the
// CHIMP plan's earliest-start order) from the original SHOP problem.
#include <gtest/gtest.h>

#include "tests/translators/translation_harness.hpp"

namespace {

// A delivery robot: STRIPS-like operators, an ordered and an unordered method, a method
// with two branches and one Lisp test, an inequality of two bound variables (which the
// translation keeps as VarDifferent).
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

TEST(ShopToChimp, TranslationKeepsTheDomainsLogic) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "delivery", kDomain);
  EXPECT_TRUE(t.result.warnings.empty()) << t.result.warnings.front();
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_NE(t.result.domain_text.find("(VarDifferent ?FROM ?TO)"), std::string::npos) << t.result.domain_text;
  // Deletes of preconditions close them; ordered subtasks get planning and execution order.
  EXPECT_NE(t.result.domain_text.find("(Del p1)"), std::string::npos);
  EXPECT_NE(t.result.domain_text.find("(Ordering s1 s2)"), std::string::npos);
  EXPECT_NE(t.result.domain_text.find("(Constraint Before(s3,s4))"), std::string::npos);
  EXPECT_NE(t.result.problem_text.find("(Task t1 DELIVER-BOTH(PARCEL1 PARCEL2 HOME))"), std::string::npos);
}

TEST(ShopToChimp, ChimpPlanOfTranslationIsValidInShop) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "delivery", kDomain);
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value());
  ASSERT_FALSE(plan->actions.empty());
  EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
  // The SHOP plan has the same length: both planners deliver the two parcels the same way.
  EXPECT_EQ(sc::testing::shop_plan_length(t), plan->actions.size());
}
