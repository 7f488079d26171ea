// How SHOP3 reads a list of goals with a bare symbol in it: the symbol and everything after
// it form one atom ((different ?a ?b) hoist ?h) = (different ?a ?b), (hoist ?h), as in
// IPC-2002 Depots/Time tdepots.lisp. Other non-goals are errors only when the prover reaches
// them.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/diagnostic.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

// Method (t): first branch with `precondition`, planning (!a ?h); else (!a none) twice.
std::string domain_with(const std::string& precondition, const std::string& state) {
  return R"lisp(
(defdomain d (
  (:operator (!a ?x) () () ())
  (:method (t)
    )lisp" + precondition + R"lisp( ((!a ?h))
    () ((!a none) (!a none)))))
(defproblem p d )lisp" + state + " ((t)))";
}

TEST(GoalLists, ABareSymbolStartsAnAtomOfTheRestOfTheList) {
  EXPECT_EQ(plans(domain_with("((yes) hoist ?h)", "((yes) (hoist h1))")), (std::vector<std::string>{"(!A H1)"}));
  EXPECT_EQ(plans(domain_with("((yes) hoist ?h)", "((yes))")), (std::vector<std::string>{"(!A NONE) (!A NONE)"}));
}

TEST(GoalLists, InsideANestedConjunctionTheAtomEndsWithIt) {
  const std::string pre = "(((yes) hoist ?h) (ok ?h))";
  EXPECT_EQ(plans(domain_with(pre, "((yes) (hoist h1) (hoist h2) (ok h2))")),
            (std::vector<std::string>{"(!A H2)"}));
  EXPECT_EQ(plans(domain_with(pre, "((yes) (hoist h1))")), (std::vector<std::string>{"(!A NONE) (!A NONE)"}));
}

TEST(GoalLists, ANumberIsHarmlessUntilReached) {
  EXPECT_EQ(plans(domain_with("((no) 3 (h ?h))", "((yes))")), (std::vector<std::string>{"(!A NONE) (!A NONE)"}));
}

TEST(GoalLists, ReachedANumberIsAnErrorWithItsLocation) {
  try {
    plans(domain_with("((yes) 3 (h ?h))", "((yes))"));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("3"), std::string::npos) << e.what();
    EXPECT_TRUE(e.where().known());
  }
}

}  // namespace
}  // namespace sc::shop::testing
