// Search-order rules of docs/shop3-semantics.md §1-§3, each on a tiny domain whose first plan
// SHOP3 gives as stated there (the test names end in the tag of the SHOP3 experiment).
#include <gtest/gtest.h>

#include "support/diagnostic.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

using W = PlanOptions::Which;

const char* kTwoTasks = R"(
(defdomain d (
  (:operator (!a1) () () ())
  (:operator (!a2) () () ())
  (:operator (!b1) () () ())
  (:operator (!b2) () () ())
  (:operator (!x) () () ())
  (:operator (!y) () () ())
  (:operator (!z) () () ())
  (:method (ta) () ((!a1) (!a2)))
  (:method (tb) () ((!b1) (!b2)))
  (:method (three) () (:unordered (!x) (!y) (!z)))))
)";

std::string with_problem(const char* domain, const std::string& state, const std::string& tasks) {
  return std::string(domain) + "(defproblem p d (" + state + ") " + tasks + ")";
}

TEST(SearchOrder, TopLevelUnorderedInterleavesFifo_e4) {
  auto p = plans(with_problem(kTwoTasks, "", "(:unordered (ta) (tb))"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!A1) (!B1) (!A2) (!B2)");
}

TEST(SearchOrder, AgendaIsAQueue_e8) {
  auto p = plans(with_problem(kTwoTasks, "", "(:unordered (ta) (!x) (!y))"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!A1) (!X) (!Y) (!A2)");
}

TEST(SearchOrder, UnorderedMethodBodyGivesOneVariantPerFirstTask_e4) {
  auto p = plans(with_problem(kTwoTasks, "", "((three))"), W::All);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], "(!X) (!Y) (!Z)");
  EXPECT_EQ(p[1], "(!X) (!Z) (!Y)");
  EXPECT_EQ(p[2], "(!Y) (!X) (!Z)");
  EXPECT_EQ(p[5], "(!Z) (!Y) (!X)");
}

TEST(SearchOrder, TopLevelUnorderedAllInterleavings) {
  auto p = plans(with_problem(kTwoTasks, "", "(:unordered (!x) (!y) (!z))"), W::All);
  EXPECT_EQ(p.size(), 6u);
}

TEST(SearchOrder, ExplicitImmediateWins_e7) {
  const char* d = R"(
(defdomain d (
  (:operator (!c2) () () ())
  (:operator (!c4) () () ())
  (:method (m) () (:unordered (!c4) (:immediate !c2)))))
)";
  auto p = plans(with_problem(d, "", "((m))"), W::All);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!C2) (!C4)");
}

TEST(SearchOrder, TopLevelImmediateIsTheOnlyCandidate_e4) {
  const char* d = R"(
(defdomain d (
  (:operator (!x) () () ())
  (:operator (!y) () () ())))
)";
  auto p = plans(with_problem(d, "", "(:unordered (!x) (:immediate !y))"), W::All);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!Y) (!X)");
}

TEST(SearchOrder, MethodsInDefinitionOrderAndBranchesAreIfThenElse_ite) {
  const char* d = R"(
(defdomain d (
  (:operator (!one) () () ())
  (:operator (!two) () () ())
  (:operator (!three) () () ())
  (:method (t) b1 ((p)) ((!one)) b2 () ((!two)))
  (:method (t) () ((!three)))))
)";
  EXPECT_EQ(plans(with_problem(d, "", "((t))"), W::All),
            (std::vector<std::string>{"(!TWO)", "(!THREE)"}));
  EXPECT_EQ(plans(with_problem(d, "(p)", "((t))"), W::All),
            (std::vector<std::string>{"(!ONE)", "(!THREE)"}));
}

TEST(SearchOrder, CommittedBranchNeverFallsBack_iteFail) {
  const char* d = R"(
(defdomain d (
  (:operator (!need) ((q)) () ())
  (:operator (!two) () () ())
  (:method (t) ((p)) ((!need)) () ((!two)))))
)";
  EXPECT_TRUE(plans(with_problem(d, "(p)", "((t))")).empty());
}

TEST(SearchOrder, OperatorBindingIsNeverRetried_opbind) {
  const char* d = R"(
(defdomain d (
  (:operator (!pick ?v) ((p ?v)) () ())
  (:operator (!need ?v) ((ok ?v)) () ())
  (:method (t) () ((!pick ?v) (!need ?v)))
  (:method (u) ((p ?v)) ((!pick ?v) (!need ?v)))))
)";
  // DFS-first for the operator is the newest atom, B, and it is not retried.
  EXPECT_TRUE(plans(with_problem(d, "(p a) (p b) (ok a)", "((t))")).empty());
  auto p = plans(with_problem(d, "(p a) (p b) (ok a)", "((u))"));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!PICK A) (!NEED A)");
}

TEST(SearchOrder, InternalOperatorsStayAndInopIsDropped_e4) {
  const char* d = R"(
(defdomain d (
  (:operator (!!internal) () () () 0)
  (:operator (!x) () () ())
  (:method (t) () ((!!internal) (!x)))
  (:method (e) () ())))
)";
  PlanResult r;
  auto p = plans(with_problem(d, "", "((t) (e))"), W::First, &r);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], "(!!INTERNAL) (!X)");
  EXPECT_EQ(r.plans[0].steps[0].cost, Value::fixnum(0));
  EXPECT_EQ(r.plans[0].steps[1].cost, Value::single(1.0f));
  EXPECT_EQ(r.plans[0].total_cost, Value::single(1.0f));
}

TEST(SearchOrder, DuplicateReductionsMerged_e8dup) {
  const char* d = R"(
(defdomain d (
  (:operator (!m ?x) () () ())
  (:method (t) ((p ?x ?y)) ((!m ?x)))))
)";
  auto p = plans(with_problem(d, "(p 2 a) (p 2 b)", "((t))"), W::All);
  EXPECT_EQ(p, (std::vector<std::string>{"(!M 2)"}));
}

TEST(SearchOrder, UnifierIsOuterLoopOfVariants_e12) {
  const char* d = R"(
(defdomain d (
  (:operator (!x ?v) () () ())
  (:operator (!y ?v) () () ())
  (:method (t) ((p ?v)) (:unordered (!x ?v) (!y ?v)))))
)";
  auto p = plans(with_problem(d, "(p a) (p b)", "((t))"), W::All);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], "(!X A) (!Y A)");
  EXPECT_EQ(p[1], "(!Y A) (!X A)");
  EXPECT_EQ(p[2], "(!X B) (!Y B)");
}

TEST(SearchOrder, UndefinedCompoundTaskIsAnError_undef) {
  const char* d = R"(
(defdomain d (
  (:operator (!x) () () ())
  (:method (t) () ((nothing)))
  (:method (t) () ((!x)))))
)";
  EXPECT_THROW(plans(with_problem(d, "", "((t))")), sc::Error);
}

TEST(SearchOrder, MissingOperatorIsAnError_undefOp) {
  const char* d = "(defdomain d ((:method (t) () ((!nothing)))))";
  EXPECT_THROW(plans(with_problem(d, "", "((t))")), sc::Error);
}

TEST(SearchOrder, ArityMismatchIsAnError) {
  const char* d = "(defdomain d ((:operator (!x ?a) () () ())))";
  EXPECT_THROW(plans(with_problem(d, "", "((!x a b))")), sc::Error);
}

TEST(SearchOrder, EmptyTaskListGivesOneEmptyPlan) {
  const char* d = "(defdomain d ((:operator (!x) () () ())))";
  auto p = plans(with_problem(d, "", "(:ordered)"));
  EXPECT_EQ(p, (std::vector<std::string>{""}));
}

}  // namespace
}  // namespace sc::shop::testing
