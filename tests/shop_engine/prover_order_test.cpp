// Answer orders and logical constructs of docs/shop3-semantics.md §4-§6. A method `(t)` with the
// tested precondition reduces to (!out ?x); with :which all the plans list ALL(pre) in
// order, an operator precondition shows the DFS-first (just1) answer.
#include <gtest/gtest.h>

#include "support/diagnostic.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

using W = PlanOptions::Which;

std::string domain(const std::string& method_pre, const std::string& extra = "") {
  return "(defdomain d ((:operator (!out ?x) () () ())"
         " (:operator (!op ?x) " + method_pre + " () ())"
         " (:method (t) " + method_pre + " ((!out ?x))) (:method (o) () ((!op ?x)))" + extra + "))";
}
std::vector<std::string> all_answers(const std::string& pre, const std::string& state, const std::string& extra = "") {
  return plans(domain(pre, extra) + "(defproblem p d (" + state + ") ((t)))", W::All);
}
std::string first_op(const std::string& pre, const std::string& state, const std::string& extra = "") {
  auto p = plans(domain(pre, extra) + "(defproblem p d (" + state + ") ((o)))");
  return p.empty() ? "NIL" : p[0];
}
const char* kPQ = "(p a) (p b) (p c) (q y) (q z)";

TEST(ProverOrder, MethodAllIsDefproblemOrder_mpre) {
  EXPECT_EQ(all_answers("((p ?x))", kPQ), (std::vector<std::string>{"(!OUT A)", "(!OUT B)", "(!OUT C)"}));
}

TEST(ProverOrder, OperatorTakesNewestAtom_opre) { EXPECT_EQ(first_op("((p ?x))", kPQ), "(!OP C)"); }

TEST(ProverOrder, AndFlipsMethodOrder_mand) {
  EXPECT_EQ(all_answers("(and (p ?x))", kPQ), (std::vector<std::string>{"(!OUT C)", "(!OUT B)", "(!OUT A)"}));
}

TEST(ProverOrder, AndInOperatorTakesFirstOfAll_opand) {
  auto d = "(defdomain d ((:operator (!op ?x ?y) (and (p ?x) (q ?y)) () ()) (:method (o) () ((!op ?x ?y)))))"
           "(defproblem p d (" + std::string(kPQ) + ") ((o)))";
  EXPECT_EQ(plans(d)[0], "(!OP A Y)");
  auto c = "(defdomain d ((:operator (!op ?x ?y) ((p ?x) (q ?y)) () ()) (:method (o) () ((!op ?x ?y)))))"
           "(defproblem p d (" + std::string(kPQ) + ") ((o)))";
  EXPECT_EQ(plans(c)[0], "(!OP C Z)");
}

TEST(ProverOrder, ConjunctionAllIsLexicographicFirstOuter_mconj) {
  auto d = "(defdomain d ((:operator (!out ?x ?y) () () ()) (:method (t) ((p ?x) (q ?y)) ((!out ?x ?y)))))"
           "(defproblem p d ((p a) (p b) (q y) (q z)) ((t)))";
  EXPECT_EQ(plans(d, W::All),
            (std::vector<std::string>{"(!OUT A Y)", "(!OUT A Z)", "(!OUT B Y)", "(!OUT B Z)"}));
}

TEST(ProverOrder, OrAllPutsLaterDisjunctsFirstReversed_mor) {
  EXPECT_EQ(all_answers("(or (p ?x) (q ?x))", kPQ),
            (std::vector<std::string>{"(!OUT Z)", "(!OUT Y)", "(!OUT C)", "(!OUT B)", "(!OUT A)"}));
}

TEST(ProverOrder, OrInOperatorTakesFirstDisjunctFirstOfAll_opor) {
  EXPECT_EQ(first_op("(or (p ?x) (q ?x))", kPQ), "(!OP A)");
}

TEST(ProverOrder, AxiomsAfterAtomsLaterAxiomsFirst_enumA) {
  std::string ax = " (:- (r ?x) ((s ?x))) (:- (r ?x) ((u ?x)))";
  EXPECT_EQ(all_answers("((r ?x))", "(r zz) (s x) (s y) (u a) (u b)", ax),
            (std::vector<std::string>{"(!OUT ZZ)", "(!OUT A)", "(!OUT B)", "(!OUT X)", "(!OUT Y)"}));
  EXPECT_EQ(first_op("((r ?x))", "(r zz) (s x) (s y) (u a) (u b)", ax), "(!OP ZZ)");
  EXPECT_EQ(first_op("((r ?x))", "(s x) (s y) (u a) (u b)", ax), "(!OP Y)");
}

TEST(ProverOrder, AxiomBodyCommitsAtCut_cutB) {
  std::string ax = " (:- (c ?x) ((p ?x)) ((q ?x)))";
  EXPECT_TRUE(all_answers("((c ?x) (ok ?x))", "(p a) (q b) (ok b)", ax).empty());
  // Later bodies are tried when the earlier body has no solution at all.
  EXPECT_EQ(all_answers("((c ?x) (ok ?x))", "(q b) (ok b)", ax), (std::vector<std::string>{"(!OUT B)"}));
}

TEST(ProverOrder, FirstInAxiomBodyIsDfsFirst_enumF) {
  std::string ax = " (:- (c ?x) (:first (p ?x)))";
  EXPECT_EQ(all_answers("((c ?x))", "(p a) (p b)", ax), (std::vector<std::string>{"(!OUT B)"}));
}

TEST(ProverOrder, RecursiveAxiom) {
  std::string ax = " (:- (reach ?x ?y) ((edge ?x ?y))) (:- (reach ?x ?y) ((edge ?x ?z) (reach ?z ?y)))";
  auto p = all_answers("((reach a ?x))", "(edge a b) (edge b c) (edge c d)", ax);
  EXPECT_EQ(p.size(), 3u);
}

TEST(ProverOrder, AddedAtomsComeFirstForDfsLastForAll_tAdd) {
  auto d = R"((defdomain d (
    (:operator (!add) () () ((p d) (p e)))
    (:operator (!pick ?x) ((p ?x)) () ())
    (:operator (!out ?x) () () ())
    (:method (t) () ((!add) (!pick ?x)))
    (:method (m) () ((!add) (enum)))
    (:method (enum) ((p ?x)) ((!out ?x))))))";
  EXPECT_EQ(plans(std::string(d) + "(defproblem p d ((p a) (p b) (p c)) ((t)))")[0], "(!ADD) (!PICK D)");
  auto all = plans(std::string(d) + "(defproblem p d ((p a) (p b) (p c)) ((m)))", W::All);
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[3], "(!ADD) (!OUT E)");
  EXPECT_EQ(all[4], "(!ADD) (!OUT D)");
}

TEST(ProverOrder, BacktrackingReinsertsDeletedAtomsAtFront_tBta) {
  auto d = R"((defdomain d (
    (:operator (!del ?x) ((p ?x)) ((p ?x)) ())
    (:operator (!fail) ((never)) () ())
    (:operator (!pick ?x) ((p ?x)) () ())
    (:method (t) () ((try) (!pick ?x)))
    (:method (try) () ((!del a) (!fail)))
    (:method (try) () ()))))";
  EXPECT_EQ(plans(std::string(d) + "(defproblem p d ((p a) (p b) (p c)) ((t)))")[0], "(!PICK A)");
}

TEST(ProverOrder, NotIsNegationAsFailure) {
  EXPECT_EQ(all_answers("((p ?x) (not (q ?x)))", "(p a) (p b) (q b)"), (std::vector<std::string>{"(!OUT A)"}));
}

TEST(ProverOrder, ImplyForallExists) {
  EXPECT_EQ(all_answers("((p ?x) (imply (big ?x) (ok ?x)))", "(p a) (p b) (big b)"),
            (std::vector<std::string>{"(!OUT A)"}));
  EXPECT_EQ(all_answers("((p ?x) (forall (?y) ((q ?x ?y)) ((ok ?y))))", "(p a) (p b) (q a u) (q b v) (ok u)"),
            (std::vector<std::string>{"(!OUT A)"}));
  EXPECT_EQ(all_answers("((p ?x) (exists (?y) ((q ?x ?y)) ((ok ?y))))", "(p a) (p b) (q a u) (q b v) (ok v)"),
            (std::vector<std::string>{"(!OUT B)"}));
}

TEST(ProverOrder, SetofAndBagof) {
  EXPECT_EQ(all_answers("((setof ?y (p ?y) ?x))", "(p a) (p b)"), (std::vector<std::string>{"(!OUT (A B))"}));
  EXPECT_TRUE(all_answers("((setof ?y (p ?y) ?x))", "(q a)").empty());
}

TEST(ProverOrder, AssignEvalCall) {
  EXPECT_EQ(all_answers("((n ?a) (assign ?x (+ ?a 1)))", "(n 1) (n 2)"),
            (std::vector<std::string>{"(!OUT 2)", "(!OUT 3)"}));
  EXPECT_EQ(all_answers("((n ?x) (eval (> ?x 1)))", "(n 1) (n 2)"), (std::vector<std::string>{"(!OUT 2)"}));
  EXPECT_EQ(all_answers("((n ?x) (call < ?x 2))", "(n 1) (n 2)"), (std::vector<std::string>{"(!OUT 1)"}));
  // assign on a bound variable compares with equalp: 2 matches 2.0
  EXPECT_EQ(all_answers("((n ?x) (assign ?x 2.0))", "(n 1) (n 2)"), (std::vector<std::string>{"(!OUT 2)"}));
}

TEST(ProverOrder, FirstAndSortBy) {
  EXPECT_EQ(all_answers("(:first (p ?x))", "(p a) (p b) (p e)"), (std::vector<std::string>{"(!OUT E)"}));
  EXPECT_EQ(all_answers("(:sort-by ?k ((w ?x ?k)))", "(w a 3) (w b 1) (w c 3) (w d 2)"),
            (std::vector<std::string>{"(!OUT B)", "(!OUT D)", "(!OUT A)", "(!OUT C)"}));
  EXPECT_EQ(all_answers("(:sort-by ?k #'> ((w ?x ?k)))", "(w a 3) (w b 1) (w c 3) (w d 2)"),
            (std::vector<std::string>{"(!OUT A)", "(!OUT C)", "(!OUT D)", "(!OUT B)"}));
}

TEST(ProverOrder, EqualpDedupOnInsert_e11) {
  EXPECT_EQ(all_answers("((w ?x))", "(w 1) (w 1.0) (w 2)"), (std::vector<std::string>{"(!OUT 1)", "(!OUT 2)"}));
}

TEST(ProverOrder, NumbersUnifyByEql_numeq) {
  EXPECT_TRUE(all_answers("((w 1.0))", "(w 1)").empty());
}

TEST(Operators, ProtectionViolationBacktracks_prot) {
  auto d = R"((defdomain d (
    (:operator (!protect) () () ((:protection (p a))))
    (:operator (!break) () ((p a)) ())
    (:operator (!keep) () () ())
    (:method (t) () ((!protect) (u)))
    (:method (u) () ((!break)))
    (:method (u) () ((!keep))))))";
  EXPECT_EQ(plans(std::string(d) + "(defproblem p d ((p a)) ((t)))")[0], "(!PROTECT) (!KEEP)");
}

TEST(Operators, ForallEffects_tfa) {
  auto d = R"((defdomain d (
    (:operator (!reset) () ((forall (?x) ((p ?x)) ((p ?x)))) ((p new)))
    (:operator (!out ?x) () () ())
    (:method (t) () ((!reset) (enum)))
    (:method (enum) ((p ?x)) ((!out ?x))))))";
  EXPECT_EQ(plans(std::string(d) + "(defproblem p d ((p a) (p b)) ((t)))", W::All),
            (std::vector<std::string>{"(!RESET) (!OUT NEW)"}));
}

TEST(Operators, NonGroundAddIsAnError) {
  auto d = "(defdomain d ((:operator (!bad) () () ((p ?x)))))(defproblem p d () ((!bad)))";
  EXPECT_THROW(plans(d), sc::Error);
}

TEST(Operators, CostsSumWithContagion) {
  auto d = R"((defdomain d (
    (:operator (!a) () () () 3)
    (:operator (!b) () () ())
    (:method (t) () ((!a) (!b))))))";
  PlanResult r;
  plans(std::string(d) + "(defproblem p d () ((t)))", W::First, &r);
  ASSERT_EQ(r.plans.size(), 1u);
  EXPECT_EQ(r.plans[0].steps[0].cost, Value::fixnum(3));
  EXPECT_EQ(r.plans[0].total_cost, Value::single(4.0f));
}

}  // namespace
}  // namespace sc::shop::testing
