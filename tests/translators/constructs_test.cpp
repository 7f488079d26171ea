// One test per translated construct, on small hand-made SHOP2 domains: the expected CHIMP
// text, and where it matters, that CHIMP plans exactly what SHOP2 plans.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/translators/translation_harness.hpp"

using namespace sc;
using sc::testing::count;
using sc::testing::expect_shop2s_first_plan;
using sc::testing::steps_of;

namespace {

// A RACE-style robot: the position is a reified record renamed with a step counter.
const char* kRecords = R"(
(defdomain records (
  (:- (new_constant ?name ?prefix ?cnt) ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:operator (!move ?to)
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?from) (Instance Area ?to)
     (CNT ?c) (new_constant ?nr RobotAt ?c) (inc_cnt ?cn ?c))
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?from) (CNT ?c))
    ((Instance RobotAt ?nr) (HasRobot ?nr robot1) (HasArea ?nr ?to) (CNT ?cn)))
  (:method (go ?to)
    here ((Instance RobotAt ?r) (HasArea ?r ?to)) ()
    away () ((!move ?to)))))
(defproblem twice records
  ((cnt 0) (instance robotat ra0) (hasrobot ra0 robot1) (hasarea ra0 kitchen)
   (instance area kitchen) (instance area hall))
  (:ordered (go hall) (go hall) (go kitchen)))
)";

TEST(TranslateConstructs, ReifiedRecordBecomesOneFluentAndCountersVanish) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "records", kRecords);
  const auto& ddl = t.result.domain_text;
  EXPECT_NE(ddl.find("(Pre p1 ROBOTAT(?c1 ?FROM))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(Add e1 ROBOTAT(?c1 ?TO))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(Del p1)"), std::string::npos);
  EXPECT_EQ(ddl.find("CNT"), std::string::npos) << "counters are dropped";
  EXPECT_EQ(ddl.find("HASROBOT"), std::string::npos) << "record atoms are merged";
  // The static class (Instance Area ?to) became a Values restriction.
  EXPECT_NE(ddl.find("(Values ?TO HALL KITCHEN)"), std::string::npos) << ddl;
  EXPECT_NE(t.result.problem_text.find("ROBOTAT(ROBOT1 KITCHEN)"), std::string::npos) << t.result.problem_text;
  EXPECT_NE(t.result.summary.find("step counters"), std::string::npos);
  EXPECT_NE(t.result.summary.find("fresh individual names"), std::string::npos);
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
}

TEST(TranslateConstructs, IfThenElseBranchCarriesTheNegationOfEarlierBranches) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "records", kRecords);
  // Branch "away" may only be taken when the robot is not at ?to: an exclusion checked by a
  // helper operator before the subtasks.
  EXPECT_NE(t.result.domain_text.find("(Head !!NOT1(?TO))"), std::string::npos) << t.result.domain_text;
  EXPECT_NE(t.result.domain_text.find("(Fluent ROBOTAT) (Param 2 HALL))"), std::string::npos);
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value());
  // SHOP2: the second (go hall) takes the empty branch; CHIMP must do the same.
  ASSERT_EQ(plan->actions.size(), 2u);
  EXPECT_EQ(plan->actions[0].name, "!MOVE");
  EXPECT_EQ(plan->actions[0].args, std::vector<std::string>{"HALL"});
  EXPECT_EQ(plan->actions[1].args, std::vector<std::string>{"KITCHEN"});
  EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
  EXPECT_EQ(sc::testing::shop_plan_length(t), 2u);
}

const char* kAxioms = R"(
(defdomain axioms (
  (:- (same ?x ?x) ())
  (:- (different ?x ?y) ((not (same ?x ?y))))
  (:- (near ?a ?b) ((road ?a ?b)))
  (:- (near ?a ?b) ((road ?b ?a)))
  (:- (loops ?a) ((loops ?a)))
  (:operator (!go ?a ?b) ((at ?a) (near ?a ?b) (different ?a ?b)) ((at ?a)) ((at ?b)))
  (:operator (!spin ?a) ((at ?a) (loops ?a)) () ())
  (:method (visit ?b) ((at ?a)) ((!go ?a ?b)))))
(defproblem p axioms ((at x) (road x y) (road z x) (road x x)) ((visit z)))
)";

TEST(TranslateConstructs, AxiomsAreUnfoldedEqualityBecomesVarDifferent) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "axioms", kAxioms);
  const auto& ddl = t.result.domain_text;
  EXPECT_EQ(count(ddl, "(Head !GO(?A ?B))"), 2u) << "one operator per axiom definition";
  EXPECT_EQ(count(ddl, "(VarDifferent ?A ?B)"), 2u) << ddl;
  // Road facts are static: two-variable facts stay as static fluents with Values columns.
  EXPECT_NE(ddl.find("(Pre p2 ROAD(?A ?B))"), std::string::npos);
  EXPECT_NE(ddl.find("(Pre p2 ROAD(?B ?A))"), std::string::npos);
  // The recursive axiom is reported, with its location.
  bool recursive = false;
  for (const auto& w : t.result.warnings) recursive |= w.find("recursive axiom LOOPS") != std::string::npos;
  EXPECT_TRUE(recursive);
  EXPECT_FALSE(t.result.report.exact());
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value());
  ASSERT_EQ(plan->actions.size(), 1u);
  EXPECT_EQ(plan->actions[0].args, (std::vector<std::string>{"X", "Z"}));
  EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
}

// Negations: of a static fact (NotValues), of a bound record's attribute (VarDifferent),
// of a fluent (an exclusion). The problem has no SHOP2 plan: the hand is full after the
// first pick.
const char* kNegations = R"(
(defdomain negations (
  (:operator (!pick ?o)
    ((on ?o ?place) (not (heavy ?o)) (not (holding ?any)))
    ((on ?o ?place))
    ((holding ?o)))
  (:operator (!drop ?o ?place)
    ((holding ?o) (Instance At ?r) (HasArea ?r ?here) (not (HasArea ?r ?place)))
    ((holding ?o))
    ((on ?o ?place)))
  (:operator (!walk ?to)
    ((Instance At ?r) (HasArea ?r ?from) (HasPhysicalEntity ?r robot))
    ((Instance At ?r) (HasArea ?r ?from) (HasPhysicalEntity ?r robot))
    ((Instance At ?r) (HasArea ?r ?to) (HasPhysicalEntity ?r robot)))
  (:method (fetch-two ?a ?b) () ((!pick ?a) (!pick ?b)))
  (:method (move ?o ?to) () ((!pick ?o) (!drop ?o ?to)))))
(defproblem no-plan negations
  ((on cup table) (on mug table) (on anvil table) (heavy anvil)) ((fetch-two cup mug)))
(defproblem heavy negations
  ((on cup table) (on anvil table) (heavy anvil)) ((move anvil floor)))
(defproblem light negations
  ((on cup table) (heavy anvil) (instance at at1) (hasarea at1 table) (hasphysicalentity at1 robot))
  ((move cup floor)))
)";

TEST(TranslateConstructs, NegationsOfStaticFactsRecordsAndFluents) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "negations", kNegations, "NO-PLAN");
  const auto& ddl = t.result.domain_text;
  EXPECT_NE(ddl.find("(NotValues ?O ANVIL)"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(FluentResourceUsage (Usage not1 1) (Fluent HOLDING))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(ResourceUsage (Usage not1 1000000))"), std::string::npos);
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_FALSE(sc::testing::shop_plan_length(t).has_value());
  EXPECT_FALSE(sc::testing::chimp_plan(t).has_value()) << "CHIMP must not pick with a full hand";

  sc::testing::Translated heavy;
  sc::testing::translate_text(heavy, "negations", kNegations, "HEAVY");
  EXPECT_FALSE(sc::testing::chimp_plan(heavy).has_value());

  sc::testing::Translated light;
  sc::testing::translate_text(light, "negations", kNegations, "LIGHT");
  EXPECT_NE(light.result.domain_text.find("VarDifferent"), std::string::npos) << light.result.domain_text;
  auto plan = sc::testing::chimp_plan(light);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->actions.size(), 2u);
  EXPECT_EQ(sc::testing::shop_replay(light, *plan), "");
}

const char* kForall = R"(
(defdomain forall (
  (:operator (!paint-all ?colour)
    ((brush ?colour))
    ()
    ((forall (?w) ((wall ?w)) ((painted ?w ?colour)))))
  (:operator (!inspect ?w) ((painted ?w ?c) (eval (member '?c '(red blue)))) () ((inspected ?w)))
  (:method (job) () ((!paint-all red) (!inspect w2)))))
(defproblem p forall ((brush red) (wall w1) (wall w2)) ((job)))
)";

TEST(TranslateConstructs, ForallOverStaticFactsIsExpandedAndMemberBecomesValues) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "forall", kForall);
  const auto& ddl = t.result.domain_text;
  EXPECT_EQ(count(ddl, "(Add e"), 3u) << ddl;  // PAINTED(W1 ..), PAINTED(W2 ..), INSPECTED
  EXPECT_NE(ddl.find("(Values ?C BLUE RED)"), std::string::npos) << ddl;
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->actions.size(), 2u);
  EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
}

TEST(TranslateConstructs, ParallelModeKeepsOnlyPlanningOrder) {
  sc::testing::Translated t;
  translators::TranslationOptions options;
  options.parallel = true;
  sc::testing::translate_text(t, "forall", kForall, "", options);
  EXPECT_NE(t.result.domain_text.find("(Ordering s1 s2)"), std::string::npos);
  EXPECT_EQ(t.result.domain_text.find("Before(s1,s2)"), std::string::npos);
  EXPECT_NE(t.result.summary.find("--parallel"), std::string::npos);
}

// A test that reads a global variable depends on more than its SHOP variables: the planning
// may change the global, so the translation cannot compute it.
TEST(TranslateConstructs, LispTestsAreReportedWithTheirLocation) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "lisp", R"(
(defparameter *least* 2)
(defdomain lisp (
  (:operator (!a ?x) ((p ?x) (eval (> ?x *least*))) () ())))
(defproblem p lisp ((p 3)) ((!a 3)))
)");
  ASSERT_FALSE(t.result.warnings.empty());
  EXPECT_NE(t.result.warnings[0].find("lisp.lisp:4:"), std::string::npos) << t.result.warnings[0];
  EXPECT_FALSE(t.result.report.exact());
  EXPECT_NE(t.result.summary.find("NOT EXACT"), std::string::npos);
}

}  // namespace

// Nested negations over a state variable (one posture record per arm, always present):
// "every arm is safe", with "safe" an axiom of two branches (the second carries the
// negation of the first), is "each arm's posture is Tucked, or else Carry".
const char* kPostures = R"(
(defdomain postures (
  (:- (new_name ?n ?a ?b) ((assign ?n (intern (format nil "~A~A" '?a '?b)))))
  (:- (posture ?arm ?class) ((HasPosture ?arm ?p) (Instance ?class ?p)))
  (:- (safe ?arm) ((posture ?arm Tucked)) ((posture ?arm Carry)))
  (:operator (!set ?arm ?class)
    ((Arm ?arm) (eval (member '?class '(Tucked Carry Side)))
     (HasPosture ?arm ?old) (Instance ?oc ?old) (new_name ?new ?class ?arm))
    ((HasPosture ?arm ?old) (Instance ?oc ?old))
    ((HasPosture ?arm ?new) (Instance ?class ?new)))
  (:operator (!drive) ((forall (?arm) ((Arm ?arm)) ((safe ?arm)))) () ((Driven)))
  (:method (prepare)
    already ((not ((Arm ?a) (not (safe ?a))))) ()
    fix () ((!set left Tucked) (!set right Tucked)))))
(defproblem carry postures
  ((Arm left) (Arm right) (HasPosture left pl) (Instance Tucked pl) (HasPosture right pr) (Instance Carry pr))
  (:ordered (prepare) (!drive)))
(defproblem side postures
  ((Arm left) (Arm right) (HasPosture left pl) (Instance Tucked pl) (HasPosture right pr) (Instance Side pr))
  (:ordered (prepare) (!drive)))
(defproblem stuck postures
  ((Arm left) (Arm right) (HasPosture left pl) (Instance Tucked pl) (HasPosture right pr) (Instance Side pr))
  (:ordered (!drive)))
)";

TEST(TranslateConstructs, NestedNegationsOverStateVariablesAreExact) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> expected = {
      {"CARRY", {"!DRIVE"}}, {"SIDE", {"!SET", "!SET", "!DRIVE"}}, {"STUCK", {}}};
  for (const auto& [problem, steps] : expected) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "postures", kPostures, problem);
    EXPECT_EQ(count(t.result.summary, "NOT EXACT"), 0u) << t.result.summary;
    for (const std::string& w : t.result.warnings) EXPECT_EQ(w.find("nested negation"), std::string::npos) << w;
    auto plan = sc::testing::chimp_plan(t);
    if (steps.empty()) {
      EXPECT_FALSE(sc::testing::shop_plan_length(t).has_value());
      EXPECT_FALSE(plan.has_value()) << "SHOP2 has no plan: CHIMP must not find one";
      continue;
    }
    ASSERT_TRUE(plan.has_value());
    std::vector<std::string> names;
    for (const auto& a : plan->actions) names.push_back(a.name);
    EXPECT_EQ(names, steps);
    EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
    EXPECT_EQ(sc::testing::shop_plan_length(t), steps.size());
  }
}

// SHOP2 protections: a look protects the robot's place until the grab that uses it, so a
// move in between is not applicable; a grab with nothing to revoke is. Plain atoms and a
// RACE record (the protected property belongs to the robot's position record).
const char* kProtections = R"(
(defdomain guarded (
  (:operator (!look ?l) ((at ?l)) () ((:protection (at ?l))))
  (:operator (!grab ?o ?l) ((at ?l) (on ?o ?l)) ((on ?o ?l) (:protection (at ?l))) ((held ?o)))
  (:operator (!move ?a ?b) ((at ?a)) ((at ?a)) ((at ?b)))))
(defproblem look-move-grab guarded ((at l1) (on o l1)) (:ordered (!look l1) (!move l1 l2) (!move l2 l1) (!grab o l1)))
(defproblem look-grab-move guarded ((at l1) (on o l1)) (:ordered (!look l1) (!grab o l1) (!move l1 l2)))
(defproblem grab-unlooked guarded ((at l1) (on o l1)) (:ordered (!grab o l1) (!move l1 l2)))
(defproblem look-twice guarded ((at l1) (on o l1)) (:ordered (!look l1) (!look l1) (!grab o l1) (!move l1 l2)))
)";

const char* kRecordProtection = R"(
(defdomain guarded-records (
  (:- (new_constant ?name ?prefix ?cnt) ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:operator (!look)
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?here)) () ((:protection (HasArea ?r ?here))))
  (:operator (!grab ?o)
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?here) (on ?o ?here))
    ((on ?o ?here) (:protection (HasArea ?r ?here))) ((held ?o)))
  (:operator (!move ?to)
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?from) (Instance Area ?to)
     (CNT ?c) (new_constant ?nr RobotAt ?c) (inc_cnt ?cn ?c))
    ((Instance RobotAt ?r) (HasRobot ?r robot1) (HasArea ?r ?from) (CNT ?c))
    ((Instance RobotAt ?nr) (HasRobot ?nr robot1) (HasArea ?nr ?to) (CNT ?cn)))))
(defproblem look-move-grab guarded-records
  ((cnt 0) (instance robotat ra0) (hasrobot ra0 robot1) (hasarea ra0 kitchen) (on cup kitchen)
   (instance area kitchen) (instance area hall))
  (:ordered (!look) (!move hall) (!move kitchen) (!grab cup)))
(defproblem look-grab-move guarded-records
  ((cnt 0) (instance robotat ra0) (hasrobot ra0 robot1) (hasarea ra0 kitchen) (on cup kitchen)
   (instance area kitchen) (instance area hall))
  (:ordered (!look) (!grab cup) (!move hall)))
)";

TEST(TranslateConstructs, ProtectionsKeepSHOP2sMeaning) {
  struct Case {
    const char* text;
    const char* name;
    const char* problem;
  };
  for (const Case& c : {Case{kProtections, "guarded", "LOOK-MOVE-GRAB"}, Case{kProtections, "guarded", "LOOK-GRAB-MOVE"},
                        Case{kProtections, "guarded", "GRAB-UNLOOKED"}, Case{kProtections, "guarded", "LOOK-TWICE"},
                        Case{kRecordProtection, "guarded-records", "LOOK-MOVE-GRAB"},
                        Case{kRecordProtection, "guarded-records", "LOOK-GRAB-MOVE"}}) {
    for (bool parallel : {false, true}) {
      SCOPED_TRACE(fmt::format("{} {}{}", c.name, c.problem, parallel ? " --parallel" : ""));
      sc::translators::TranslationOptions options;
      options.parallel = parallel;
      sc::testing::Translated t;
      sc::testing::translate_text(t, fmt::format("{}-{}-{}", c.name, c.problem, parallel), c.text, c.problem, options);
      EXPECT_NE(t.result.domain_text.find("PROTECTED_"), std::string::npos) << t.result.domain_text;
      auto shop = sc::testing::shop_plan_length(t);
      auto chimp = sc::testing::chimp_plan(t, 20, true);
      ASSERT_EQ(shop.has_value(), chimp.has_value()) << t.result.domain_text;
      if (chimp) {
        EXPECT_EQ(sc::testing::shop_replay_orders(t, *chimp, 20, 1), "");
      }
    }
  }
}

// A forall effect over every arm's posture record (a static generator joined with a state
// variable): each arm's record is replaced, not just one of them, and the alternative "an
// arm has no posture" is left out because every arm has one at every moment.
const char* kForallRecords = R"(
(defdomain carry (
  (:- (new_name ?n ?a ?b) ((assign ?n (intern (format nil "~A~A" '?a '?b)))))
  (:- (posture ?arm ?class) ((HasPosture ?arm ?p) (Instance ?class ?p)))
  (:operator (!set ?arm ?class)
    ((Arm ?arm) (eval (member '?class '(Tucked Carry Side)))
     (HasPosture ?arm ?old) (Instance ?oc ?old) (new_name ?new ?class ?arm))
    ((HasPosture ?arm ?old) (Instance ?oc ?old))
    ((HasPosture ?arm ?new) (Instance ?class ?new)))
  (:operator (!all-to-carry)
    ()
    ((forall (?arm ?old ?oc) ((Arm ?arm) (HasPosture ?arm ?old) (Instance ?oc ?old))
             ((HasPosture ?arm ?old) (Instance ?oc ?old))))
    ((forall (?arm ?new) ((Arm ?arm) (new_name ?new Carry ?arm))
             ((HasPosture ?arm ?new) (Instance Carry ?new)))))
  (:operator (!drive) ((posture left Carry) (posture right Carry)) () ((Driven)))))
(defproblem mixed carry
  ((Arm left) (Arm right) (HasPosture left pl) (Instance Tucked pl) (HasPosture right pr) (Instance Side pr))
  (:ordered (!all-to-carry) (!drive)))
)";

TEST(TranslateConstructs, ForallOverEveryRecordOfAStaticSetChangesEachOne) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "carry", kForallRecords);
  const auto& ddl = t.result.domain_text;
  size_t at = ddl.find("(Head !ALL-TO-CARRY())");
  ASSERT_NE(at, std::string::npos) << ddl;
  EXPECT_EQ(count(ddl, "(Head !ALL-TO-CARRY())"), 1u) << ddl;  // no "an arm has no posture" variant
  std::string op = ddl.substr(at, ddl.find("\n)", at) - at);
  EXPECT_EQ(count(op, "(Del p"), 2u) << op;
  EXPECT_EQ(count(op, "(Add e"), 2u) << op;
  for (const std::string& w : t.result.warnings) EXPECT_EQ(w.find("forall"), std::string::npos) << w;
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value()) << ddl;
  ASSERT_EQ(plan->actions.size(), 2u);
  EXPECT_EQ(sc::testing::shop_replay(t, *plan), "");
}



// A forall split per solution of its static facts, where one static fact also reads an
// operator variable: only the arms whose speed is the goal's change. (Fast ?arm ?fast) used
// to count as a generator with ?fast solved over all facts, and ?fast was renamed apart:
// both arms changed, and CHIMP drove Carry where SHOP2 drives Tucked.
const char* kFastArms = R"(
(defdomain fast (
  (:- (new_name ?n ?a ?b) ((assign ?n (intern (format nil "~A~A" '?a '?b)))))
  (:operator (!all-to ?goal)
    ((Goal ?goal) (Speed ?goal ?fast))
    ((forall (?arm ?old ?oc) ((Arm ?arm) (HasPosture ?arm ?old) (Instance ?oc ?old) (Fast ?arm ?fast))
             ((HasPosture ?arm ?old) (Instance ?oc ?old))))
    ((forall (?arm ?new) ((Arm ?arm) (Fast ?arm ?fast) (new_name ?new ?goal ?arm))
             ((HasPosture ?arm ?new) (Instance ?goal ?new)))))
  (:operator (!drive ?c) ((HasPosture left ?p) (Instance ?c ?p)) () ((Driven)))
  (:method (go) () (:ordered (!all-to Carry) (!drive Tucked)))
  (:method (go) () (:ordered (!all-to Carry) (!drive Carry)))))
(defproblem p fast ((Goal Carry) (Speed Carry yes) (Arm left) (Arm right) (Fast left no) (Fast right yes)
  (HasPosture left pl) (Instance Tucked pl) (HasPosture right pr) (Instance Side pr)) ((go)))
)";

TEST(TranslateConstructs, ForallGeneratorsReadOnlyTheForallsOwnVariables) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "fast", kFastArms);
  expect_shop2s_first_plan(t);
}

// "Nothing that may be cleared stands on the area", as RACE's clear_table writes it: the
// thing on an On record joined with its static class, where an operator can make a new
// mug, (Instance Mug ?m). (Instance ?t ?o) may change, but (Instance Plate ?o) never does,
// so per candidate thing the negation keeps only the On record: exact, and the plan clears
// the mug and the plate and leaves the towel. Before, (Instance ?t ?o) counted as a fluent
// joined with On by ?o, kept as "one of them is absent" (reported), and CHIMP had no plan.
const char* kShelf = R"(
(defdomain shelf (
  (:- (new_on ?n ?o ?a) ((assign ?n (intern (format nil "ON-~A-~A" '?o '?a)))))
  (:operator (!make-mug ?m) ((not (Instance Mug ?m))) () ((Instance Mug ?m)))
  (:operator (!take ?o ?a)
    ((hasArea ?on ?a) (Instance On ?on) (hasPhysicalEntity ?on ?o))
    ((hasArea ?on ?a) (Instance On ?on) (hasPhysicalEntity ?on ?o))
    ((held ?o)))
  (:operator (!put ?o ?a)
    ((held ?o) (new_on ?n ?o ?a))
    ((held ?o))
    ((hasArea ?n ?a) (Instance On ?n) (hasPhysicalEntity ?n ?o)))
  (:operator (!done ?a) () () ((finished ?a)))
  (:method (clear ?a)
    some ((hasArea ?on ?a) (Instance On ?on) (hasPhysicalEntity ?on ?o) (Instance ?t ?o) (not (exempt ?t)))
         ((!take ?o ?a) (clear ?a))
    none () ((!done ?a)))))
(defproblem p shelf ((Instance Mug m1) (Instance Plate p1) (Instance Towel w1) (exempt Towel)
  (hasArea on1 a) (Instance On on1) (hasPhysicalEntity on1 m1)
  (hasArea on2 a) (Instance On on2) (hasPhysicalEntity on2 p1)
  (hasArea on3 a) (Instance On on3) (hasPhysicalEntity on3 w1)) ((clear a)))
)";

TEST(TranslateConstructs, NegatedJoinWithAStaticClassOnceBoundIsExact) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "shelf", kShelf);
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  expect_shop2s_first_plan(t);
}

// A forall effect that deletes every dirty thing, where several are dirty at once. SHOP
// deletes them all, so (!use b) after (!clean) is impossible; the translation used to
// delete one matching fluent and call itself exact, and CHIMP planned (!clean) (!use b).
// Now one alternative per number of matches (up to the number of values dirty can take),
// each requiring that no further match remains.
std::string dirty_domain(int things) {
  std::string facts;
  for (int i = 0; i < things; ++i) facts += fmt::format(" (dirty t{})", i);
  return fmt::format(R"(
(defdomain wash (
  (:operator (!clean) () ((forall (?x) ((dirty ?x)) ((dirty ?x)))) ((done)))
  (:operator (!use ?x) ((dirty ?x)) () ((used ?x)))
  (:method (job) () (:ordered (!clean) (!use t1)))
  (:method (job) () (:ordered (!clean)))))
(defproblem p wash ({}) ((job)))
)",
                     facts);
}

TEST(TranslateConstructs, ForallEffectChangesEveryMatchingFluent) {
  for (int things : {1, 2, 3}) {
    SCOPED_TRACE(things);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "wash", dirty_domain(things));
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    expect_shop2s_first_plan(t);
  }
}

TEST(TranslateConstructs, ForallEffectWithMoreMatchesThanTheCapIsReportedStricter) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "wash", dirty_domain(4));
  EXPECT_FALSE(t.result.report.exact());
  bool reported = false;
  for (const std::string& w : t.result.warnings) reported |= w.find("at most 3 bindings") != std::string::npos;
  EXPECT_TRUE(reported) << t.result.summary;
  EXPECT_FALSE(sc::testing::chimp_plan(t).has_value());  // four dirty things: no alternative applies
}

// A forall over an arm's posture record whose condition tests the record, (not (Instance
// Carry ?p)): "no posture of the arm fails the test" is "the arm's one posture passes it",
// exact because the posture is a state variable that always holds one value. The test of
// the record's class used to be lost, so that CHIMP planned (!drive Tucked) after the arm
// was set to Carry.
const char* kArmPosture = R"(
(defdomain arm (
  (:- (new_name ?n ?a ?b) ((assign ?n (intern (format nil "~A~A" '?a '?b)))))
  (:operator (!to-carry ?arm)
    ((Arm ?arm) (new_name ?new Carry ?arm))
    ((forall (?p ?c) ((HasPosture ?arm ?p) (Instance ?c ?p) (not (Instance Carry ?p)))
             ((HasPosture ?arm ?p) (Instance ?c ?p))))
    ((forall (?p ?c) ((HasPosture ?arm ?p) (Instance ?c ?p) (not (Instance Carry ?p)))
             ((HasPosture ?arm ?new) (Instance Carry ?new)))))
  (:operator (!set ?arm ?class)
    ((Arm ?arm) (eval (member '?class '(Tucked Carry Side)))
     (HasPosture ?arm ?old) (Instance ?oc ?old) (new_name ?new ?class ?arm))
    ((HasPosture ?arm ?old) (Instance ?oc ?old))
    ((HasPosture ?arm ?new) (Instance ?class ?new)))
  (:operator (!drive ?c) ((HasPosture left ?p) (Instance ?c ?p)) () ((Driven)))
  (:method (go) () (:ordered (!to-carry left) (!drive Tucked)))
  (:method (go) () (:ordered (!to-carry left) (!drive Carry)))
  (:method (go-carried) () (:ordered (!set left Carry) (!to-carry left) (!drive Carry)))))
(defproblem tucked arm ((Arm left) (HasPosture left pl) (Instance Tucked pl)) ((go)))
(defproblem carried arm ((Arm left) (HasPosture left pl) (Instance Tucked pl)) ((go-carried)))
)";

TEST(TranslateConstructs, ForallOverAStateVariableRecordKeepsItsTest) {
  for (const char* problem : {"TUCKED", "CARRIED"}) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "arm", kArmPosture, problem);
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    expect_shop2s_first_plan(t);
  }
}

// :first takes SHOP's first solution: an atom under :first meets static facts last-listed
// first, an atom inside an axiom first-listed first; a held hand is skipped either way.
const char* kFirstHand = R"(
(defdomain hands (
  (:- (free ?a) ((Instance Arm ?a) (not (holding ?a ?o))))
  (:operator (!grab ?a) () () ((holding ?a thing)))
  (:method (direct) (:first (Instance Arm ?a) (not (holding ?a ?o))) ((!grab ?a)))
  (:method (via-axiom) (:first (free ?a)) ((!grab ?a)))))
(defproblem none-held hands ((Instance Arm l) (Instance Arm m) (Instance Arm r)) (:ordered (direct) (via-axiom)))
(defproblem last-held hands ((Instance Arm l) (Instance Arm m) (Instance Arm r) (holding r x)) (:ordered (direct) (via-axiom)))
(defproblem first-held hands ((Instance Arm l) (Instance Arm m) (Instance Arm r) (holding l x)) (:ordered (via-axiom) (direct)))
(defproblem all-held hands ((Instance Arm l) (Instance Arm m) (Instance Arm r) (holding l x) (holding m x) (holding r x)) (:ordered (direct)))
)";


TEST(TranslateConstructs, FirstFollowsSHOPsOrderOfStaticChoices) {
  for (const char* problem : {"NONE-HELD", "LAST-HELD", "FIRST-HELD", "ALL-HELD"}) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "hands", kFirstHand, problem);
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    auto shop = sc::testing::shop_first_plan(t);
    auto chimp = sc::testing::chimp_plan(t);
    ASSERT_EQ(shop.has_value(), chimp.has_value()) << t.result.domain_text;
    if (!shop) continue;
    EXPECT_EQ(steps_of(*chimp), *shop) << t.result.domain_text;
  }
}

// "No mug stands on any counter area" over ten static areas: the fluent that no area
// changes (some mug exists) is one way out on its own, so the ways out add up (1 + 1)
// instead of multiplying (2^10, which was kept as false and blocked the else branch).
const char* kNoMugAnywhere = R"(
(defdomain cafe (
  (:- (available ?m) ((on ?m ?a) (counter-area ?a)))
  (:operator (!serve ?m ?a) ((mug ?m) (on ?m ?a)) ((on ?m ?a)) ((served ?m)))
  (:operator (!ask) () () ((asked)))
  (:operator (!make ?m ?a) () () ((mug ?m) (on ?m ?a)))
  (:method (coffee) known ((mug ?m) (available ?m) (on ?m ?a)) ((!serve ?m ?a)) unknown () ((!ask)))))
(defproblem none cafe
  ((counter-area a1) (counter-area a2) (counter-area a3) (counter-area a4) (counter-area a5)
   (counter-area a6) (counter-area a7) (counter-area a8) (counter-area a9) (counter-area a10))
  ((coffee)))
(defproblem one cafe
  ((counter-area a1) (counter-area a2) (counter-area a3) (counter-area a4) (counter-area a5)
   (counter-area a6) (counter-area a7) (counter-area a8) (counter-area a9) (counter-area a10) (mug m1) (on m1 a7))
  ((coffee)))
)";

TEST(TranslateConstructs, NegatedJoinWithAFluentNoSolutionChangesStaysSmall) {
  for (const char* problem : {"NONE", "ONE"}) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "cafe", kNoMugAnywhere, problem);
    for (const std::string& w : t.result.warnings) EXPECT_EQ(w.find("too many static solutions"), std::string::npos) << w;
    auto shop = sc::testing::shop_first_plan(t);
    auto chimp = sc::testing::chimp_plan(t);
    ASSERT_TRUE(shop.has_value());
    ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
    ASSERT_EQ(chimp->actions.size(), shop->size());
    EXPECT_EQ("(" + chimp->actions[0].name, shop->front().substr(0, chimp->actions[0].name.size() + 1));
    EXPECT_EQ(sc::testing::shop_replay(t, *chimp), "");
  }
}

// "No linked pair" over static pairs. 20 x 15 = 300 pairs are more solutions than one
// exclusion each can state; negated per value of y (15 candidates, 20 pairs each) the
// negation is exact. 70 x's with 4 y's each (280 pairs), and linked facts that are no pair
// over all 70 x's and y's (70 candidates of either variable), leave no exact way: the way
// out is "no linked fluent at all", reported, and the otherwise-branch then has no plan
// (the unpaired fluents are linked). The join used to be cut at 256 rows without a word
// (the translation claimed exactness). Every plan CHIMP finds is SHOP2's.
std::string many_pairs_domain(const std::vector<std::pair<int, int>>& pairs, const std::string& last,
                              const std::string& unpaired = "") {
  std::string facts;
  for (auto [x, y] : pairs) facts += fmt::format(" (pair x{} y{})", x, y);
  return fmt::format(R"(
(defdomain pairs (
  (:operator (!use ?x ?y) ((linked ?x ?y)) ((linked ?x ?y)) ((used ?x ?y)))
  (:operator (!ask) () () ((asked)))
  (:operator (!link ?x ?y) () () ((linked ?x ?y)))
  (:method (work) linked ((pair ?x ?y) (linked ?x ?y)) ((!use ?x ?y)) otherwise () ((!ask)))))
(defproblem last pairs ({0} {1}) ((work)))
(defproblem none pairs ({0} {2}) ((work)))
)",
                     facts, last + " " + unpaired, unpaired);
}

void expect_pairs_plan_as_shop2(const std::string& text, bool exact) {
  for (const char* problem : {"LAST", "NONE"}) {
    SCOPED_TRACE(problem);
    sc::testing::Translated t;
    sc::testing::translate_text(t, "pairs", text, problem);
    EXPECT_EQ(t.result.report.exact(), exact) << t.result.summary;
    bool reported = false;
    for (const std::string& w : t.result.warnings) reported |= w.find("more than 256 static solutions") != std::string::npos;
    EXPECT_EQ(reported, !exact) << t.result.summary;
    auto shop = sc::testing::shop_first_plan(t);
    auto chimp = sc::testing::chimp_plan(t);
    ASSERT_TRUE(shop.has_value());
    // Stricter: with an unpaired linked fluent the otherwise-branch has no CHIMP plan.
    if (!exact && std::string(problem) == "NONE") {
      EXPECT_FALSE(chimp.has_value());
      continue;
    }
    ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
    EXPECT_EQ(steps_of(*chimp), *shop);
  }
}

TEST(TranslateConstructs, NegatedJoinWithTooManyStaticSolutionsIsNegatedPerCandidate) {
  std::vector<std::pair<int, int>> pairs;
  for (int x = 1; x <= 20; ++x)
    for (int y = 1; y <= 15; ++y) pairs.emplace_back(x, y);
  expect_pairs_plan_as_shop2(many_pairs_domain(pairs, "(linked x20 y15)"), true);
}

TEST(TranslateConstructs, NegatedJoinWithTooManySolutionsAndCandidatesIsReportedAndStillPlans) {
  std::vector<std::pair<int, int>> pairs;
  for (int x = 1; x <= 70; ++x)
    for (int d = 0; d < 4; ++d) pairs.emplace_back(x, (x + d) % 70 + 1);
  std::string unpaired;
  for (int x = 1; x <= 70; ++x) unpaired += fmt::format(" (linked x{} y{})", x, (x + 10) % 70 + 1);
  expect_pairs_plan_as_shop2(many_pairs_domain(pairs, "(linked x70 y4)", unpaired), false);
}

// "No unlifted mug on the area" as the else-branch's condition, where the mug's place is a
// record that an operator creates under a fresh name. The record's atoms were taken for
// static facts with no solution, so the negation was silently true: the else-branch ran
// unconditionally, CHIMP's plan lifted nothing, and the translation called itself exact.
// The translation is exact, SHOP2's first plan has `steps` steps, and CHIMP's plan has as
// many and is a decomposition of the problem's tasks.
void expect_exact_with_decomposition(const sc::testing::Translated& t, size_t steps) {
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  auto shop = sc::testing::shop_first_plan(t);
  ASSERT_TRUE(shop.has_value());
  ASSERT_EQ(shop->size(), steps);
  auto chimp = sc::testing::chimp_plan(t);
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  EXPECT_EQ(chimp->actions.size(), steps);
  EXPECT_EQ(sc::testing::shop_decomposition(t, *chimp), "");
}

// The done branch's negation, "no mug on the area that is not lifted", reads a created
// record (On) and a nested negation (Lifted). Its variable ?m has finitely many candidates:
// the problem's mugs, since no task list reaches !create.
const char* kLiftAll = R"(
(defdomain lifting (
  (:- (object_at ?o ?a) ((Instance On ?on) (hasPhysicalEntity ?on ?o) (hasArea ?on ?a)))
  (:operator (!lift ?m ?l) ((Instance Mug ?m) (not (Lifted ?m)) (Lifted ?l)) ((Instance Mug ?m)) ((IsLiftedAs ?m ?l)))
  (:operator (!create ?m ?to) ((not (Instance Mug ?m)) (assign ?on (intern "NEWON"))) ()
    ((Instance Mug ?m) (Lifted ?m) (Instance On ?on) (hasPhysicalEntity ?on ?m) (hasArea ?on ?to)))
  (:method (lift_all ?l ?a)
    one ((object_at ?m ?a) (Instance Mug ?m) (not (Lifted ?m))) ((!lift ?m ?l) (lift_all ?l ?a))
    done () ())))
)";
const char* kThreeMugs = R"(
(defproblem three lifting
  ((Instance Mug m1) (Instance Mug m2) (Instance Mug m3) (Instance On on1) (hasPhysicalEntity on1 m1) (hasArea on1 a)
   (Instance On on2) (hasPhysicalEntity on2 m2) (hasArea on2 a) (Instance On on3) (hasPhysicalEntity on3 m3)
   (hasArea on3 b) (Lifted lx))
  ((lift_all lx a)))
)";

// Exact: "for each candidate mug, it is not on the area, or not a mug, or lifted". Three
// candidates with three ways each are 27 alternatives multiplied out; the translation keeps
// them apart, one helper task per mug whose methods are its ways.
TEST(TranslateConstructs, NegationOverAVariableWithFewCandidatesIsCheckedPerCandidate) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "lifting", std::string(kLiftAll) + kThreeMugs);
  EXPECT_NE(t.result.domain_text.find("(Sub s3 !!EVERY"), std::string::npos) << t.result.domain_text;
  expect_exact_with_decomposition(t, 2);  // m3 is on another area

  // Without a placeholder SHOP2 commits to branch one and fails: no plan. So must CHIMP.
  std::string unliftable = kThreeMugs;
  unliftable.replace(unliftable.find(" (Lifted lx)"), 12, "");
  sc::testing::Translated none;
  sc::testing::translate_text(none, "lifting", kLiftAll + unliftable);
  EXPECT_FALSE(sc::testing::shop_first_plan(none).has_value());
  EXPECT_FALSE(sc::testing::chimp_plan(none).has_value()) << none.result.domain_text;
}

// When an operator that a task list reaches can make a mug standing on an area of an
// object a precondition picks, ?m has no finite candidates (neither as a mug nor as what
// stands somewhere): the negation stays the stricter exclusion, reported at its source,
// never silently true.
TEST(TranslateConstructs, NegationOverCreatedRecordsIsNeverSilentlyTrue) {
  std::string domain = kLiftAll;
  domain.replace(domain.find("  (:method (lift_all"), 0,
                 "  (:operator (!adopt ?x ?to) ((thing ?x) (assign ?on (intern \"ADOPTEDON\"))) ()\n"
                 "    ((Instance Mug ?x) (Instance On ?on) (hasPhysicalEntity ?on ?x) (hasArea ?on ?to)))\n"
                 "  (:method (adopt_one) ((thing ?x)) ((!adopt ?x a)))\n");
  std::string two = kThreeMugs;
  two.replace(two.find("(hasArea on3 b)"), 15, "(hasArea on3 a)");
  sc::testing::Translated t;
  sc::testing::translate_text(t, "lifting", domain + two);
  EXPECT_FALSE(t.result.report.exact()) << t.result.summary;
  bool reported = false;
  for (const std::string& w : t.result.warnings) reported |= w.find(":12:5:") != std::string::npos;
  EXPECT_TRUE(reported) << "the else-branch's negation is reported at its source\n" << t.result.summary;
  auto shop = sc::testing::shop_first_plan(t);
  ASSERT_TRUE(shop.has_value());
  ASSERT_EQ(shop->size(), 3u);
  auto chimp = sc::testing::chimp_plan(t);
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  EXPECT_EQ(chimp->actions.size(), 3u) << "all three mugs are lifted before the recursion ends";
  EXPECT_EQ(sc::testing::shop_replay(t, *chimp), "");
}

// A fresh name passed to subtasks names a new object: SHOP2 makes BOX0, BOX1; CHIMP takes
// new constants from the pool, each once, and validate matches them to SHOP2's names.
const char* kBoxes = R"(
(defdomain boxes (
  (:- (new_name ?n ?c) ((assign ?n (intern (format nil "BOX~A" '?c)))))
  (:- (inc ?n ?o) ((assign ?n (1+ '?o))))
  (:operator (!make ?b) ((CNT ?c) (inc ?n ?c)) ((CNT ?c)) ((box ?b) (CNT ?n)))
  (:operator (!fill ?b ?x) ((box ?b) (item ?x)) ((item ?x) (box ?b)) ((in ?x ?b)))
  (:method (pack ?x) ((CNT ?c) (new_name ?b ?c)) ((!make ?b) (!fill ?b ?x)))))
(defproblem two boxes ((CNT 0) (item a) (item b)) ((pack a) (pack b)))
)";

TEST(TranslateConstructs, FreshNamesPassedToSubtasksTakeANewObjectEach) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "boxes", kBoxes);
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_NE(t.result.domain_text.find("(Values ?B NEW_OBJECT_1 NEW_OBJECT_2)"), std::string::npos)
      << t.result.domain_text;
  EXPECT_NE(t.result.problem_text.find("UNUSED_OBJECT(NEW_OBJECT_2)"), std::string::npos) << t.result.problem_text;
  auto shop = sc::testing::shop_first_plan(t);
  ASSERT_TRUE(shop.has_value());
  EXPECT_EQ(shop->front(), "(!MAKE BOX0)");
  auto chimp = sc::testing::chimp_plan(t);
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  ASSERT_EQ(chimp->actions.size(), 4u) << "the helpers that take the objects are no SHOP2 steps";
  ASSERT_EQ(chimp->actions[0].args.size(), 1u);
  ASSERT_EQ(chimp->actions[2].args.size(), 1u);
  EXPECT_NE(chimp->actions[0].args[0], chimp->actions[2].args[0]) << "each new object is taken once";
  EXPECT_EQ(sc::testing::shop_decomposition(t, *chimp), "");

  // With one new object, the second package has none: CHIMP must not share the first box.
  sc::translators::TranslationOptions one;
  one.fresh_objects = 1;
  sc::testing::Translated scarce;
  sc::testing::translate_text(scarce, "boxes", kBoxes, "", one);
  EXPECT_FALSE(sc::testing::chimp_plan(scarce).has_value());
}

// PDDL actions (SHOP3 :action, as in HDDL domains): effects with `not`, a `when` at the top
// and a `forall` over a static type with a `when` inside (nested quantifiers merged). The
// translation must carry every effect, so that CHIMP plans what SHOP3 plans.
const char* kPddlActions = R"(
(defdomain (carts :type pddl-domain) (
  (:requirements :typing :conditional-effects :negative-preconditions)
  (:types place item)
  (:action drive
    :parameters (?from - place ?to - place)
    :precondition (and (cart-at ?from) (not (cart-at ?to)))
    :effect (and (not (cart-at ?from)) (cart-at ?to)
                 (forall (?x - item) (when (loaded ?x) (and (not (item-at ?x ?from)) (item-at ?x ?to))))
                 (when (clean) (not (clean)))))
  (:action load
    :parameters (?x - item ?p - place)
    :precondition (and (cart-at ?p) (item-at ?x ?p) (not (loaded ?x)))
    :effect (loaded ?x))
  (:action unload
    :parameters (?x - item)
    :precondition (loaded ?x)
    :effect (and (not (loaded ?x)) (when (not (unloaded-once)) (unloaded-once))))
  (:pddl-method (bring ?x ?to)
    (item-at ?x ?to)
    ())
  (:pddl-method (bring ?x ?to)
    (and (item-at ?x ?from) (cart-at ?from))
    (:ordered (!load ?x ?from) (!drive ?from ?to) (!unload ?x)))
  (:pddl-method (bring ?x ?to)
    (and (item-at ?x ?from) (cart-at ?c) (not (= ?c ?from)))
    (:ordered (!drive ?c ?from) (bring ?x ?to)))))
(defproblem two carts
  ((place a) (place b) (place c) (item box) (item crate) (item sack)
   (cart-at a) (item-at box b) (item-at crate b) (item-at sack a) (loaded sack) (clean))
  (:ordered (bring box c) (bring crate a) (bring box a)))
)";

TEST(TranslateConstructs, PddlActionEffectsAreTranslatedAsSHOPSplitsThem) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "carts", kPddlActions);
  const auto& ddl = t.result.domain_text;
  EXPECT_EQ(t.result.summary.find("PDDL action"), std::string::npos) << t.result.summary;
  // The `when`s and the deletes of atoms the preconditions do not read are exact.
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_NE(ddl.find("!DRIVE"), std::string::npos) << ddl;
  auto shop = sc::testing::shop_first_plan(t);
  ASSERT_TRUE(shop.has_value());
  // The sack rides along on every drive (the forall), so SHOP's plan moves it too; the
  // last drive needs the cart where the forall put it.
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value()) << t.result.summary << ddl;
  std::vector<std::string> steps;
  for (const auto& a : plan->actions) {
    std::string s = "(" + a.name;
    for (const auto& arg : a.args) s += " " + arg;
    steps.push_back(s + ")");
  }
  EXPECT_EQ(steps, *shop) << ddl;
  EXPECT_EQ(sc::testing::shop_decomposition(t, *plan), "");
}

// SHOP2 deletes an atom whether it holds or not: the second !reset deletes a flag that is
// already gone. CHIMP can only close fluents an operator reads, so the operator has two
// alternatives ("the flag holds" / "it does not"); reading the flag instead would leave the
// second reset without a plan.
const char* kUnreadDelete = R"(
(defdomain flags (
  (:operator (!reset ?f) () ((flag ?f)) ((was-reset ?f)))
  (:operator (!raise ?f) ((was-reset ?f)) () ((flag ?f)))
  (:method (cycle ?f) () (:ordered (!reset ?f) (!reset ?f) (!raise ?f)))))
(defproblem twice flags ((flag red)) ((cycle red)))
)";

TEST(TranslateConstructs, ADeleteThePreconditionDoesNotReadSplitsTheOperator) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "flags", kUnreadDelete);
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_EQ(count(t.result.domain_text, "(Head !RESET("), 2u) << t.result.domain_text;
  auto plan = sc::testing::chimp_plan(t);
  ASSERT_TRUE(plan.has_value()) << t.result.domain_text;
  ASSERT_EQ(plan->actions.size(), 3u);
  EXPECT_EQ(sc::testing::shop_decomposition(t, *plan), "");
}

// "Two different objects on the table, else one, else none": the second branch carries
// not (on(a) and on(b) and a != b), which is "at most one object on the table". Objects are
// bound by the preconditions, so they have no finite candidates; the At record is a state
// variable keyed by the object, so counting At fluents counts objects: exact.
const char* kClearTable = R"(
(defdomain tidy (
  (:- (same ?x ?x) ())
  (:- (different ?x ?y) ((not (same ?x ?y))))
  (:- (new_constant ?name ?prefix ?cnt) ((assign ?name (intern (format nil "~A~A" '?prefix '?cnt)))))
  (:- (inc_cnt ?n ?o) ((assign ?n (1+ '?o))))
  (:- (on_table ?o ?t) ((area_of ?t ?a) (Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?a)))
  (:operator (!carry ?o ?to)
    ((Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?from)
     (CNT ?c) (new_constant ?n At ?c) (inc_cnt ?cn ?c))
    ((Instance At ?r) (HasObject ?r ?o) (HasArea ?r ?from) (CNT ?c))
    ((Instance At ?n) (HasObject ?n ?o) (HasArea ?n ?to) (CNT ?cn)))
  (:operator (!carry_pair ?o1 ?o2 ?to)
    ((Instance At ?r1) (HasObject ?r1 ?o1) (HasArea ?r1 ?from1)
     (Instance At ?r2) (HasObject ?r2 ?o2) (HasArea ?r2 ?from2)
     (CNT ?c) (new_constant ?n1 AtA ?c) (new_constant ?n2 AtB ?c) (inc_cnt ?cn ?c))
    ((Instance At ?r1) (HasObject ?r1 ?o1) (HasArea ?r1 ?from1)
     (Instance At ?r2) (HasObject ?r2 ?o2) (HasArea ?r2 ?from2) (CNT ?c))
    ((Instance At ?n1) (HasObject ?n1 ?o1) (HasArea ?n1 ?to)
     (Instance At ?n2) (HasObject ?n2 ?o2) (HasArea ?n2 ?to) (CNT ?cn)))
  (:method (clear ?t ?dest)
    two ((area_of ?dest ?d) (on_table ?a ?t) (on_table ?b ?t) (different ?a ?b))
        ((!carry_pair ?a ?b ?d) (clear ?t ?dest))
    one ((area_of ?dest ?d) (on_table ?a ?t))
        ((!carry ?a ?d) (clear ?t ?dest))
    none () ())))
)";

std::string clear_table_problem(size_t objects) { return sc::testing::tidy_problem(objects, "at"); }

TEST(TranslateConstructs, NegatedTwoDifferentObjectsIsAtMostOne) {
  // (With no object at all the record kind has no key values, so counting is reported as
  // stricter; the empty plan is found all the same.)
  sc::testing::Translated empty;
  sc::testing::translate_text(empty, "tidy", kClearTable + clear_table_problem(0));
  auto nothing = sc::testing::chimp_plan(empty);
  ASSERT_TRUE(nothing.has_value());
  EXPECT_TRUE(nothing->actions.empty());
  for (size_t objects : {1u, 2u, 3u, 4u, 5u}) {
    SCOPED_TRACE(fmt::format("{} objects", objects));
    sc::testing::Translated t;
    sc::testing::translate_text(t, "tidy", kClearTable + clear_table_problem(objects));
    // One resource per table counts its objects; the check of branch "one" tolerates one.
    EXPECT_NE(t.result.domain_text.find("# at most 1 of: AT 2=TA1 | AT 2=TA2"), std::string::npos)
        << t.result.domain_text;
    EXPECT_NE(t.result.domain_text.find("999999"), std::string::npos);
    // SHOP2: pairs while two remain, then one: (objects + 1) / 2 steps, a single !carry last
    // when the count is odd. CHIMP's plan must be that decomposition, not "one" with two left.
    expect_exact_with_decomposition(t, (objects + 1) / 2);
  }
}

// A hand-and-thing domain whose caller binds both through the axiom `usable`, in a problem
// with more than sqrt(512) constants; `usable_axiom` is its definition.
std::string grip_text(const std::string& usable_axiom) {
  std::string text = R"(
(defdomain grip (
  (:operator (!grasp ?h ?o) ((hand ?h) (thing ?o)) () ((held ?h ?o)))
  (:method (take ?h ?o)
    have ((held ?h ?o)) ()
    get () ((!grasp ?h ?o)))
  )" + usable_axiom + R"(
  (:method (take_one) ((usable ?h ?o)) ((take ?h ?o)))))
(defproblem p grip ((hand h1) (hand h2) (thing t1) (thing t2))";
  for (int i = 1; i <= 30; ++i) text += fmt::format(" (colour c{})", i);
  return text + ") ((take_one)))\n";
}

// An exclusion compares its bound arguments by enumerating their values. Here neither
// ?h nor ?o has values known to be finite (an axiom of two branches binds both: which
// facts it requires depends on the branch), and the problem has many constants: ?h is
// treated as free, "no hand holds ?o", which is stricter than SHOP's and reported. (It had
// been left out: more permissive.) The CHIMP plan leaves the hand and thing open until
// grounding (chimp/meta/grounding.hpp) chooses them, so that the SHOP2 verifier sees a
// ground action.
TEST(TranslateConstructs, ExclusionWithTooManyArgumentValuesFreesTheWidestArgument) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "grip", grip_text("(:- (usable ?h ?o) ((hand ?h) (thing ?o)) ((spare ?h) (thing ?o)))"));
  bool reported = false;
  for (const std::string& w : t.result.warnings) reported |= w.find("exclusion of HELD: ?H has too many values") != std::string::npos;
  EXPECT_TRUE(reported) << t.result.summary;
  EXPECT_NE(t.result.domain_text.find("(Fluent HELD) (Param 2 T1))"), std::string::npos) << t.result.domain_text;
  auto chimp = sc::testing::chimp_plan(t);
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  ASSERT_EQ(chimp->actions.size(), 1u);
  EXPECT_EQ(sc::testing::shop_decomposition(t, *chimp), "");
}

// With `usable` of one branch, the facts its body requires bind the caller's ?h and ?o
// (hands and things), so the exclusion enumerates them and is exact.
TEST(TranslateConstructs, TaskArgumentsBoundThroughAnAxiomOfOneBranchAreFinite) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "grip", grip_text("(:- (usable ?h ?o) ((hand ?h) (thing ?o)))"));
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  EXPECT_NE(t.result.domain_text.find("(Fluent HELD) (Param 1 H2) (Param 2 T1))"), std::string::npos)
      << t.result.domain_text;
  auto chimp = sc::testing::chimp_plan(t);
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  ASSERT_EQ(chimp->actions.size(), 1u);
  EXPECT_EQ(sc::testing::shop_decomposition(t, *chimp), "");
}

// A variable a method binds in a fact its precondition requires, (truck ?t), passes the
// trucks to its subtask: the exclusion "?o is not in ?t" of branch `load` enumerates the
// trucks only (before, every constant of the problem: objects and locations too).
TEST(TranslateConstructs, PreconditionBoundTaskArgumentsTakeTheValuesOfTheirFacts) {
  const char* text = R"(
(defdomain ship (
  (:operator (!load ?o ?t) ((at ?o ?l) (truck-at ?t ?l)) ((at ?o ?l)) ((in ?o ?t)))
  (:method (ship ?o) ((truck ?t)) ((deliver ?o ?t)))
  (:method (deliver ?o ?t)
    done ((in ?o ?t)) ()
    load () ((!load ?o ?t)))))
(defproblem p ship ((truck t1) (truck t2) (at o1 l1) (at o2 l2) (truck-at t1 l1) (truck-at t2 l2))
  ((ship o1) (ship o2)))
)";
  sc::testing::Translated t;
  sc::testing::translate_text(t, "ship", text);
  const std::string& ddl = t.result.domain_text;
  EXPECT_NE(ddl.find("(Fluent IN) (Param 1 O1) (Param 2 T1))"), std::string::npos) << ddl;
  EXPECT_NE(ddl.find("(Fluent IN) (Param 1 O2) (Param 2 T2))"), std::string::npos) << ddl;
  EXPECT_EQ(ddl.find("(Fluent IN) (Param 1 O1) (Param 2 L1))"), std::string::npos) << "a location is no truck";
  EXPECT_EQ(ddl.find("(Fluent IN) (Param 1 T1)"), std::string::npos) << "a truck is no object";
  expect_exact_with_decomposition(t, 2);
}

// Lisp tests that apply only side-effect-free built-ins to their variables are computed at
// translation time, for every constant the variable can take. The sugar pot more than two
// minutes away fails (call <= ?seconds 120): SHOP2 skips it, and so must CHIMP, which
// otherwise could fetch the far pot first (both are listed; the far one first).
const char* kNearPot = R"(
(defdomain pots (
  (:operator (!fetch ?pot) ((at ?pot)) ((at ?pot)) ((held ?pot)))
  (:method (get-sugar)
    ((sugar ?pot) (travel ?pot ?seconds) (call <= ?seconds 120))
    ((!fetch ?pot)))))
(defproblem p pots ((sugar far) (sugar near) (at far) (at near) (travel far 150) (travel near 45))
  ((get-sugar)))
)";

// The translation is exact, writes `restriction`, and CHIMP plans SHOP2's first plan.
void expect_exact_with(const char* name, const char* text, const std::string& restriction) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, name, text);
  EXPECT_NE(t.result.domain_text.find(restriction), std::string::npos) << t.result.domain_text;
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  expect_shop2s_first_plan(t);
}

TEST(TranslateConstructs, PureLispTestOverFactsBecomesValues) {
  expect_exact_with("pots", kNearPot, "(Values ?SECONDS 45)");
}

// A test over an operator's parameter takes the constants the task lists pass there: the
// first method passes a number, which (symbolp '?word) rejects, so SHOP2 backtracks into the
// second method; CHIMP must not say 5.
const char* kSymbolWords = R"(
(defdomain words (
  (:operator (!say ?word) ((eval (symbolp '?word))) () ((said ?word)))
  (:method (talk) () ((!say 5)))
  (:method (talk) () ((!say hello)))))
(defproblem p words () ((talk)))
)";

TEST(TranslateConstructs, PureLispTestOverATaskParameterUsesThePassedConstants) {
  expect_exact_with("words", kSymbolWords, "(Values ?WORD HELLO)");
}

// A test without unknown variables is decided at translation time (the first branch can
// never apply); one whose evaluation signals an error for a possible value (SHOP2 stops
// there) and one over two unknown variables stay untranslated, reported at their place.
TEST(TranslateConstructs, LispTestsDecidedOrKeptUntranslated) {
  sc::testing::Translated t;
  sc::testing::translate_text(t, "decided", R"(
(defdomain decided (
  (:operator (!go ?x) () () ((went ?x)))
  (:method (trip) never ((call > 1 2)) ((!go a)) always () ((!go b)))))
(defproblem p decided () ((trip)))
)");
  EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
  expect_shop2s_first_plan(t);

  sc::testing::Translated u;
  sc::testing::translate_text(u, "kept", R"(
(defdomain kept (
  (:operator (!a ?x ?y) ((p ?x) (q ?y) (call < ?x ?y)) () ())
  (:operator (!b) ((r ?x) (call < ?x 3)) () ())))
(defproblem p kept ((p 1) (q 2) (r 1) (r zero)) ((!a 1 2) (!b)))
)");
  EXPECT_FALSE(u.result.report.exact());
  ASSERT_EQ(u.result.warnings.size(), 2u) << u.result.summary;
  EXPECT_NE(u.result.warnings[0].find("kept.lisp:3:"), std::string::npos) << u.result.warnings[0];
  EXPECT_NE(u.result.warnings[1].find("kept.lisp:4:"), std::string::npos) << u.result.warnings[1];
}
