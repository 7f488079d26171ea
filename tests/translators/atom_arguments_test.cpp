// Operators called with an atom as an argument (logistic's (!add-protection (truck-at ?t ?l))):
// each call calls a specialisation per predicate, its protection is kept exactly, and the
// plan maps back to SHOP2's steps with the atom as the argument.
#include <gtest/gtest.h>

#include "tests/translators/translation_harness.hpp"

using namespace sc;

namespace {

// A robot protects its place while it works there. `leave` moves it on (it deletes the
// protected atom, so SHOP2's !move fails and the search backtracks to `stay`); the other
// tasks ask for a move while the place is protected once, twice (SHOP counts protections)
// or after the protection is revoked.
const char* kGuard = R"(
(defdomain guard (
  (:operator (!add-protection ?g) () ((:protection ?g)) 0)
  (:operator (!delete-protection ?g) ((:protection ?g)) () 0)
  (:operator (!move ?r ?from ?to) ((at ?r ?from)) ((at ?r ?from)) ((at ?r ?to)))
  (:operator (!work ?r ?l) ((at ?r ?l)) () ((done ?r ?l)))
  (:method (work-here ?r)
    ((at ?r ?l))
    (:ordered (:task :immediate !add-protection (at ?r ?l)) (try-leave ?r) (!work ?r ?l)
              (!delete-protection (at ?r ?l))))
  (:method (try-leave ?r) leave ((at ?r ?l) (next ?l ?to)) ((!move ?r ?l ?to)))
  (:method (try-leave ?r) stay () ())
  (:method (protected-once ?r)
    ((at ?r ?l) (next ?l ?to)) ((!add-protection (at ?r ?l)) (!move ?r ?l ?to)))
  (:method (protected-twice ?r)
    ((at ?r ?l) (next ?l ?to))
    ((!add-protection (at ?r ?l)) (!add-protection (at ?r ?l)) (!delete-protection (at ?r ?l)) (!move ?r ?l ?to)))
  (:method (revoked ?r)
    ((at ?r ?l) (next ?l ?to))
    ((!add-protection (at ?r ?l)) (!delete-protection (at ?r ?l)) (!move ?r ?l ?to)))))
(defproblem work guard ((at r1 a) (next a b)) ((work-here r1)))
(defproblem protected-once guard ((at r1 a) (next a b)) ((protected-once r1)))
(defproblem protected-twice guard ((at r1 a) (next a b)) ((protected-twice r1)))
(defproblem revoked guard ((at r1 a) (next a b)) ((revoked r1)))
)";

TEST(TranslateAtomArguments, ProtectionOfAnAtomArgumentIsExactAndMapsBack) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "guard", kGuard, "WORK");
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  const std::string& ddl = t.result.domain_text;
  EXPECT_NE(ddl.find("(Head !ADD-PROTECTION__AT(?G-1 ?G-2))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(Add e1 PROTECTED_AT(?G-1 ?G-2))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("!ADD-PROTECTION__AT(?R ?L)"), std::string::npos) << ddl;  // the call site
  EXPECT_EQ(ddl.find("(Head !ADD-PROTECTION("), std::string::npos) << ddl;    // the generic one is left out
  EXPECT_NE(t.result.summary.find("!DELETE-PROTECTION takes an atom argument"), std::string::npos) << t.result.summary;
  // SHOP2: the move fails on the protection, `stay` works; CHIMP finds the same plan, and
  // it maps back to SHOP2's steps, a decomposition of the problem.
  auto shop = sc::testing::shop_first_plan(t);
  ASSERT_TRUE(shop.has_value());
  EXPECT_EQ(*shop, (std::vector<std::string>{"(!ADD-PROTECTION (AT R1 A))", "(!WORK R1 A)",
                                             "(!DELETE-PROTECTION (AT R1 A))"}));
  sc::testing::expect_shop2s_first_plan(t);
}

TEST(TranslateAtomArguments, ACountedProtectionForbidsTheDeleteAsInShop2) {
  for (const char* problem : {"PROTECTED-ONCE", "PROTECTED-TWICE"}) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "guard", kGuard, problem);
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    EXPECT_FALSE(sc::testing::shop_plan_length(t).has_value());  // the move violates the protection
    EXPECT_FALSE(sc::testing::chimp_plan(t, 10).has_value()) << t.result.domain_text;
  }
  sc::testing::Translated t;
  sc::testing::translate_text(t, "guard", kGuard, "REVOKED");
  EXPECT_EQ(sc::testing::shop_plan_length(t), 3u);
  sc::testing::expect_shop2s_first_plan(t);
}

}  // namespace
