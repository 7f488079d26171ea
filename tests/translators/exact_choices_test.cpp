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

// A forall effect deletes every record of people at an area. People are records no
// operator creates: only the initial ones can match, at most two per area here, though five
// people could (their number bounded the matches before, which is above the cap of 3).
const char* kClearArea = R"(
(defdomain area (
  (:- (blocked ?a) ((Instance At ?at) (hasArea ?at ?a) (hasEntity ?at ?who)))
  (:operator (!clear ?a)
    ((blocked ?a))
    ((forall (?at ?who) ((Instance At ?at) (hasArea ?at ?a) (hasEntity ?at ?who))
             ((Instance At ?at) (hasArea ?at ?a) (hasEntity ?at ?who))))
    ())
  (:operator (!sit ?a) ((not (blocked ?a))) () ((seated ?a)))
  (:method (seat ?a) free ((not (blocked ?a))) ((!sit ?a)) busy () ((!clear ?a) (!sit ?a)))))
(defproblem two-there area
  ((Instance At t1) (hasArea t1 a1) (hasEntity t1 p1) (Instance At t2) (hasArea t2 a1) (hasEntity t2 p2)
   (Instance At t3) (hasArea t3 a2) (hasEntity t3 p3) (Instance At t4) (hasArea t4 a3) (hasEntity t4 p4)
   (Instance At t5) (hasArea t5 a4) (hasEntity t5 p5))
  (:ordered (seat a1) (seat a2) (seat a5)))
)";

TEST(TranslateExactChoices, AForallOverRecordsNoOperatorCreatesMatchesOnlyInitialOnes) {
  expect_exact_on(kClearArea, {"TWO-THERE"}, "bindings of its condition");
}

// "Two different objects on the table", negated, where placing an object adds an At
// record without deleting one (it deletes the Held record): At is no state variable keyed
// by the object, so counting At fluents ("at most one") is stricter than SHOP's. Per
// candidate object c, "c is not on the table, or no other object is" is exact: the
// candidates of a record atom's object are what the slot predicate's facts hold there.
// The candidates' helper tasks run at once and exclude the same fluents, each with its own
// copy of their resources (with one copy, three objects had no CHIMP plan).
const char* kTidy = R"(
(defdomain tidy (
  (:- (same ?x ?x) ())
  (:- (different ?x ?y) ((not (same ?x ?y))))
  (:- (new_constant ?name ?prefix ?cnt) ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:- (on_table ?o ?t) ((area_of ?t ?a) (Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?a)))
  (:operator (!pick ?o)
    ((Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?from) (CNT ?c) (new_constant ?h Held ?c) (inc_cnt ?cn ?c))
    ((Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?from) (CNT ?c))
    ((Instance Held ?h) (HeldObject ?h ?o) (CNT ?cn)))
  (:operator (!place ?o ?to)
    ((Instance Held ?h) (HeldObject ?h ?o) (CNT ?c) (new_constant ?n At ?c) (inc_cnt ?cn ?c))
    ((Instance Held ?h) (HeldObject ?h ?o) (CNT ?c))
    ((Instance At ?n) (HasObject ?n ?o) (HasArea ?n ?to) (CNT ?cn)))
  (:method (clear ?t ?dest)
    two ((area_of ?dest ?d) (on_table ?a ?t) (on_table ?b ?t) (different ?a ?b))
        ((!pick ?a) (!pick ?b) (!place ?a ?d) (!place ?b ?d) (clear ?t ?dest))
    one ((area_of ?dest ?d) (on_table ?a ?t)) ((!pick ?a) (!place ?a ?d) (clear ?t ?dest))
    none () ())))
)";


// Which two objects go first is CHIMP's choice: the plan is a decomposition, not
// necessarily SHOP2's first one. (Initial records are named r1, r2, ...: the step counter
// names new ones AT2, HELD3, ..., which must not collide with them.)
TEST(TranslateExactChoices, AtMostOneObjectOfARecordNotKeyedByItIsNegatedPerCandidate) {
  for (size_t objects : {1u, 2u, 3u, 4u}) {
    SCOPED_TRACE(fmt::format("{} objects", objects));
    sc::testing::Translated t;
    sc::testing::translate_text(t, "tidy", kTidy + sc::testing::tidy_problem(objects, "r"));
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    EXPECT_FALSE(warned(t, "at most one")) << t.result.summary;
    auto shop = sc::testing::shop_first_plan(t);
    auto chimp = sc::testing::chimp_plan(t);
    ASSERT_TRUE(shop.has_value());
    ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
    EXPECT_EQ(chimp->actions.size(), shop->size());
    EXPECT_EQ(sc::testing::shop_decomposition(t, *chimp), "");
  }
}

}  // namespace
