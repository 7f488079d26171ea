// Constructs of the restaurant domain that the translation now keeps exactly, each on a
// small hand-made domain: the expected translation finding, and CHIMP's plan is SHOP2's.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>

#include "tests/translators/translation_harness.hpp"

using namespace sc;
using sc::testing::expect_shop2s_first_plan;

namespace {

bool warned(const sc::testing::Translated& t, const std::string& what) {
  for (const std::string& w : t.result.warnings)
    if (w.find(what) != std::string::npos) return true;
  return false;
}

// Each problem of `text` translates exactly, without the warning `was`, and CHIMP plans
// SHOP2's first plan; `check` looks at the domain text too.
void expect_exact_on(const char* text, std::initializer_list<const char*> problems, const std::string& was,
                     const std::function<void(const std::string&)>& check = {}) {
  for (const char* problem : problems) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "text", text, problem);
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    EXPECT_FALSE(warned(t, was)) << t.result.summary;
    if (check) check(t.result.domain_text);
    expect_shop2s_first_plan(t);
  }
}

// Arm postures are records whose class is a variable of the operator that makes them
// (Instance ?goal ?new), so (Instance Arm ?arm) fits that kind's slots too. The kind's
// records hold only the classes the initial records have and the methods pass to ?goal
// (Tucked, Carry): never Arm, so ?arm is only the static arm. Before, the option "an arm
// posture of class Arm" stayed and made the forall's negation an approximation.
const char* kPostures = R"(
(defdomain postures (
  (:- (new_constant ?name ?prefix ?cnt ?post) ((assign ?name (intern (format nil "~A~A~A" '?prefix '?cnt '?post)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:- (arm_posture ?arm ?class) ((hasArmPosture ?arm ?p) (Instance ?class ?p)))
  (:operator (!set_posture ?arm ?goal)
    ((Instance Arm ?arm) (hasArmPosture ?arm ?old) (Instance ?oldClass ?old)
     (CNT ?c) (new_constant ?new ?goal ?c ?arm) (inc_cnt ?n ?c))
    ((hasArmPosture ?arm ?old) (Instance ?oldClass ?old) (CNT ?c))
    ((hasArmPosture ?arm ?new) (Instance ?goal ?new) (CNT ?n)))
  (:operator (!drive) ((forall (?arm) ((Instance Arm ?arm)) ((arm_posture ?arm Carry)))) () ((Driven)))
  (:method (carry ?arm) done ((arm_posture ?arm Carry)) () move () ((!set_posture ?arm Carry)))
  (:method (drive)
    ready ((forall (?arm) ((Instance Arm ?arm)) ((arm_posture ?arm Carry)))) ((!drive))
    prepare () ((carry left) (carry right) (!drive)))))
(defproblem one-tucked postures
  ((CNT 0) (Instance Arm left) (Instance Arm right)
   (hasArmPosture left pl) (Instance Tucked pl) (hasArmPosture right pr) (Instance Carry pr))
  ((drive)))
(defproblem both-carry postures
  ((CNT 0) (Instance Arm left) (Instance Arm right)
   (hasArmPosture left pl) (Instance Carry pl) (hasArmPosture right pr) (Instance Carry pr))
  ((drive)))
)";

TEST(TranslateExactChoices, AClassNoRecordOfTheKindHoldsIsNoRecordOfIt) {
  expect_exact_on(kPostures, {"ONE-TUCKED", "BOTH-CARRY"}, "mixes a bound record", [](const std::string& ddl) {
    // No alternative reads a posture record of class ARM ("(Values ?c1 ARM)" before).
    EXPECT_EQ(ddl.find(" ARM)"), std::string::npos) << ddl;
  });
}

// :first over an object's place and a free hand: the hand follows SHOP's order, and the
// place only has to exist. When nothing reads it afterwards, any place gives SHOP's plan;
// passed to a subtask (`then`), CHIMP's choice of it may differ from SHOP's first, which is
// reported.
std::string fetch_domain(const std::string& then, const std::string& tasks) {
  return fmt::format(R"(
(defdomain fetch (
  (:- (free ?h) ((hand ?h) (not (holding ?h ?x))))
  (:operator (!pick ?o ?h) ((at ?o ?l) (hand ?h)) ((at ?o ?l)) ((holding ?h ?o)))
  (:operator (!drop ?o ?h ?l) ((holding ?h ?o)) ((holding ?h ?o)) ((at ?o ?l)))
  (:operator (!note ?l) () () ((noted ?l)))
  (:method (fetch ?o) (:first (at ?o ?from) (free ?h)) ((!pick ?o ?h) {}))))
(defproblem p fetch ((hand h1) (hand h2) (at o1 a) (at o2 b) (holding h1 o3)) {})
)",
                     then, tasks);
}

TEST(TranslateExactChoices, AFirstBindingNothingReadsIsNoChoice) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "fetch", fetch_domain("", "(:ordered (fetch o1) (!drop o1 h2 c) (fetch o2))"));
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  expect_shop2s_first_plan(t);

  sc::testing::Translated noted;
  sc::testing::translate_text(noted, "fetch", fetch_domain("(!note ?from)", "((fetch o1))"));
  EXPECT_FALSE(noted.result.report.exact()) << noted.result.summary;
  EXPECT_TRUE(warned(noted, ":first: the choice of ?H follows SHOP's order; ?FROM may bind otherwise"))
      << noted.result.summary;
}

// The else-branch carries "the guest has no seat, or no mug stands on a counter's area".
// The two parts share no free variable and are negated apart. Before, the guest's seat (a
// state variable keyed by the guest) was bound first for the whole join, and the mug part
// then kept as "no mug, or nothing on the counters", which a pepper mill on a counter
// violates: with every mug on a table, the "ask" branch had no CHIMP plan. Negated alone,
// the mug part is negated per mug, exactly.
const char* kCoffee = R"(
(defdomain coffee (
  (:- (new_constant ?name ?prefix ?cnt) ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:- (seat ?g ?s) ((Instance At ?at) (hasEntity ?at ?g) (hasArea ?at ?s)))
  (:- (available ?m) ((on ?m ?a) (counter ?c) (counter-area ?c ?a)))
  (:operator (!move_guest ?g ?to)
    ((Instance At ?at) (hasEntity ?at ?g) (hasArea ?at ?from) (CNT ?c) (new_constant ?new At ?c) (inc_cnt ?n ?c))
    ((Instance At ?at) (hasEntity ?at ?g) (hasArea ?at ?from) (CNT ?c))
    ((Instance At ?new) (hasEntity ?new ?g) (hasArea ?new ?to) (CNT ?n)))
  (:operator (!serve ?m ?a ?s) ((mug ?m) (on ?m ?a)) ((on ?m ?a)) ((served ?m ?s)))
  (:operator (!ask ?s) () () ((asked ?s)))
  (:operator (!make ?m ?a) () () ((mug ?m) (on ?m ?a)))
  (:method (coffee ?g)
    known ((seat ?g ?s) (mug ?m) (available ?m) (on ?m ?a)) ((!serve ?m ?a ?s))
    unknown ((seat ?g ?s)) ((!ask ?s)))))
(defproblem elsewhere coffee
  ((CNT 0) (Instance At at0) (hasEntity at0 g1) (hasArea at0 s1)
   (counter c1) (counter c2) (counter-area c1 a1) (counter-area c2 a2) (counter-area c2 a3)
   (mug m1) (mug m2) (mug m3) (on m1 t1) (on m2 t1) (on m3 t2) (on pepper a2))
  ((coffee g1)))
(defproblem on-counter coffee
  ((CNT 0) (Instance At at0) (hasEntity at0 g1) (hasArea at0 s1)
   (counter c1) (counter c2) (counter-area c1 a1) (counter-area c2 a2) (counter-area c2 a3)
   (mug m1) (mug m2) (mug m3) (on m1 t1) (on m2 a3) (on m3 t2) (on pepper a2))
  ((coffee g1)))
)";

TEST(TranslateExactChoices, IndependentPartsOfANegationAreNegatedApart) {
  expect_exact_on(kCoffee, {"ELSEWHERE", "ON-COUNTER"}, "one of them is absent");
}

}  // namespace
