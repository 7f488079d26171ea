// `shopchimp validate` as a decomposition verifier on small hand-made domains whose valid
// plans are worked out by hand (comments give the reasoning): valid, truncated, empty,
// extended, reordered and wrong-argument plans; if-then-else branch order; :unordered and
// :immediate; protections, axioms and Lisp calls; the plan formats; partial orders.
#include <gtest/gtest.h>

#include "tests/verify/verify_cli.hpp"

namespace sc::test {
namespace {

// !pickup adds (have ?a); !drop needs and deletes it. SWAP's first branch drops ?x when
// holding it, the second drops ?y: branch 2 is used only when branch 1 is not applicable.
const char* kDomain = R"((defdomain hands (
  (:operator (!pickup ?a) () () ((have ?a)))
  (:operator (!drop ?a) ((have ?a)) ((have ?a)) ())
  (:operator (!guard ?a) ((have ?a)) () ((:protection (have ?a))))
  (:operator (!say ?n) () () ())
  (:operator (!take ?a) ((holding ?a) (a-rather-long-predicate-name-that-the-old-message-cut-off ?a and-a-long-constant-too)) () ())
  (:- (holding ?a) ((have ?a)))
  (:method (swap ?x ?y)
     first ((have ?x)) ((!drop ?x) (!pickup ?y))
     second ((have ?y)) ((!drop ?y) (!pickup ?x)))
  (:method (both ?x ?y) () (:unordered (!pickup ?x) (!pickup ?y)))
  (:method (in-order ?x ?y) () ((!pickup ?x) (!pickup ?y)))
  (:method (urgent ?x ?y) () (:unordered (!pickup ?x) (:immediate !pickup ?y)))
  (:method (any) ((item ?i)) ((!pickup ?i)))
  (:method (count) ((assign ?n (+ 1 2))) ((!say ?n)))
  (:method (watch ?a) () ((!guard ?a) (!drop ?a)))
  (:method (then-take ?a) () ((!pickup ?a) (!take ?a)))
  (:method (job) () ((:unordered (!pickup a) (!pickup b)) (!drop a)))
  (:method (two-boxes ?x ?y)
     ((assign ?b (intern (format nil "BOX-~A" '?x))) (assign ?c (intern (format nil "BOX-~A" '?y))))
     ((!pickup ?b) (!pickup ?c)))))
)";

struct Case {
  std::string state, tasks, plan;
};

ToolRun validate(const Case& c, const std::vector<std::string>& extra = {}) {
  const auto dir = test_dir();
  std::vector<std::string> args{write_file(dir, "d.lisp", kDomain),
                                write_file(dir, "p.lisp", "(defproblem p hands (" + c.state + ") (" + c.tasks + "))\n"),
                                write_file(dir, "plan.txt", c.plan)};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_shopchimp("validate", args);
}

bool has(const ToolRun& r, const std::string& text) { return r.out.find(text) != std::string::npos; }

// Exit code 1 and every one of `texts` in the output.
void expect_invalid(const ToolRun& r, std::initializer_list<std::string> texts) {
  EXPECT_EQ(r.code, 1) << r.out;
  for (const auto& text : texts) EXPECT_TRUE(has(r, text)) << text << "\n" << r.out;
}

TEST(Verify, AValidPlanIsADecomposition) {
  // (have banjo) is false, so SWAP takes branch 2: drop kiwi, pick up banjo.
  const ToolRun r = validate({"(have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n(!pickup banjo)\n"});
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "valid: a decomposition of the problem's tasks, 2 steps, cost 2.0")) << r.out;
}

TEST(Verify, TruncatedAndEmptyPlansAreInvalid) {
  const ToolRun cut = validate({"(have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n"});
  expect_invalid(cut, {"invalid: no decomposition of the problem's tasks yields this plan (the deepest search path "
                       "reproduced the first 0 of its 1 steps)",
                       "task (!PICKUP BANJO) has no step left in the plan after step 0"});
  const ToolRun empty = validate({"(have kiwi)", "(swap banjo kiwi)", "NIL\n"});
  expect_invalid(empty, {"the plan ends, but task (!DROP KIWI) remains"});
  // The same truncated plan replays step by step.
  EXPECT_EQ(validate({"(have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n"}, {"--steps-only"}).code, 0);
}

TEST(Verify, AnExtraStepIsInvalid) {
  const ToolRun r = validate({"(have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n(!pickup banjo)\n(!say 1)\n"});
  expect_invalid(r, {"the first 2 of its 3 steps", "the decomposition is complete after 2 steps, before step 3 (!SAY 1)"});
}

TEST(Verify, AWrongArgumentNamesTheStep) {
  const ToolRun r = validate({"(have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n(!pickup kiwi)\n"});
  expect_invalid(r, {"the first 0 of its 2 steps", "task (!PICKUP BANJO) has no equal step left in the plan after step 0"});
  // A compound task none of whose methods applies is named.
  const ToolRun late = validate({"(have kiwi)", "(any)", "(!pickup kiwi)\n"});
  expect_invalid(late, {"the first 0 of its 1 steps", "no method of task (ANY) is applicable"});
}

TEST(Verify, ALaterBranchIsRejectedWhenAnEarlierOneApplies) {
  // Holding both: branch 1 (drop banjo, pick up kiwi) applies, so branch 2's plan is not
  // SHOP's even though its steps replay.
  const Case later{"(have banjo) (have kiwi)", "(swap banjo kiwi)", "(!drop kiwi)\n(!pickup banjo)\n"};
  const ToolRun r = validate(later);
  expect_invalid(r, {"task (!DROP BANJO) has no equal step left in the plan after step 0"});
  EXPECT_EQ(validate(later, {"--steps-only"}).code, 0);
  EXPECT_EQ(validate({"(have banjo) (have kiwi)", "(swap banjo kiwi)", "(!drop banjo)\n(!pickup kiwi)\n"}).code, 0);
}

TEST(Verify, UnorderedTasksMayComeInEitherOrder) {
  EXPECT_EQ(validate({"", "(both a b)", "(!pickup a)\n(!pickup b)\n"}).code, 0);
  EXPECT_EQ(validate({"", "(both a b)", "(!pickup b)\n(!pickup a)\n"}).code, 0);
  // Top-level tasks are ordered unless said otherwise, and so are method task lists.
  EXPECT_EQ(validate({"", "(in-order a b)", "(!pickup b)\n(!pickup a)\n"}).code, 1);
  EXPECT_EQ(validate({"", "(!pickup a) (!pickup b)", "(!pickup b)\n(!pickup a)\n"}).code, 1);
  EXPECT_EQ(validate({"", ":unordered (!pickup a) (!pickup b)", "(!pickup b)\n(!pickup a)\n"}).code, 0);
}

TEST(Verify, AnImmediateTaskComesFirst) {
  EXPECT_EQ(validate({"", "(urgent a b)", "(!pickup b)\n(!pickup a)\n"}).code, 0);
  const ToolRun r = validate({"", "(urgent a b)", "(!pickup a)\n(!pickup b)\n"});
  expect_invalid(r, {"step 1 (!PICKUP A): the decomposition's operator applies as (!PICKUP B)"});
}

TEST(Verify, EveryMethodUnifierIsTried) {
  // ANY picks up some item: the precondition's answers are choice points.
  EXPECT_EQ(validate({"(item x) (item y) (item z)", "(any)", "(!pickup y)\n"}).code, 0);
  EXPECT_EQ(validate({"(item x) (item y) (item z)", "(any)", "(!pickup z)\n"}).code, 0);
  const ToolRun r = validate({"(item x) (item y)", "(any)", "(!pickup w)\n"});
  EXPECT_EQ(r.code, 1) << r.out;
}

TEST(Verify, LispCallsBindArguments) {
  EXPECT_EQ(validate({"", "(count)", "(!say 3)\n"}).code, 0);
  const ToolRun r = validate({"", "(count)", "(!say 4)\n"});
  expect_invalid(r, {"task (!SAY 3) has no equal step left in the plan after step 0"});
}

TEST(Verify, ProtectionsHold) {
  const ToolRun r = validate({"(have kiwi)", "(watch kiwi)", "(!guard kiwi)\n(!drop kiwi)\n"});
  expect_invalid(r, {"step 2 (!DROP KIWI): violates the protected condition (HAVE KIWI)"});
}

TEST(Verify, TheWholeFailingLiteralIsNamed) {
  // The axiom (holding a) holds after !pickup; the long literal after it does not.
  const std::string literal =
      "precondition not satisfied: (A-RATHER-LONG-PREDICATE-NAME-THAT-THE-OLD-MESSAGE-CUT-OFF A AND-A-LONG-CONSTANT-TOO)";
  const Case c{"", "(then-take a)", "(!pickup a)\n(!take a)\n"};
  const ToolRun r = validate(c);
  expect_invalid(r, {"the first 1 of its 2 steps", "step 2 (!TAKE A): " + literal});
  const ToolRun steps = validate(c, {"--steps-only"});
  expect_invalid(steps, {"invalid: step 2 (!TAKE A): " + literal});
}

TEST(Verify, TheNodeLimitStopsTheSearch) {
  const ToolRun r = validate({"", "(both a b)", "(!pickup b)\n(!pickup a)\n"}, {"--node-limit", "2"});
  EXPECT_EQ(r.code, 3) << r.out;
}

TEST(Verify, PlansInEveryFormatTheShopCommandWrites) {
  const auto dir = test_dir();
  const std::string d = write_file(dir, "d.lisp", kDomain);
  const std::string p = write_file(dir, "p.lisp", "(defproblem p hands ((have kiwi)) ((swap banjo kiwi) (both a b)))\n");
  for (const char* format : {"text", "lisp", "json", "ipc"}) {
    const ToolRun planned = run_shopchimp("shop", {d, p, "--format", format});
    ASSERT_EQ(planned.code, 0) << planned.out;
    const std::string plan = write_file(dir, std::string("plan.") + format, planned.out);
    const ToolRun r = run_shopchimp("validate", {d, p, plan});
    EXPECT_EQ(r.code, 0) << format << "\n" << r.out;
    EXPECT_TRUE(has(r, "4 steps")) << format << "\n" << r.out;
  }
}

// A CHIMP-style JSON plan: lower-case names, time windows and precedences. (!pickup a) and
// (!pickup b) may run in either order; (!drop a) follows both.
std::string json_plan(const std::string& drop_after) {
  return std::string(R"({"format": "shopchimp-plan-1", "planner": "chimp", "problem": "p", "time_unit": "ms",
  "total_cost": null, "makespan": 30,
  "actions": [
    {"id": 0, "name": "!pickup", "args": ["b"], "cost": null, "time": {"earliest_start": 0, "latest_start": 10, "earliest_end": 10, "latest_end": 20}, "resources": [], "task": null},
    {"id": 1, "name": "!pickup", "args": ["a"], "cost": null, "time": {"earliest_start": 0, "latest_start": 10, "earliest_end": 10, "latest_end": 20}, "resources": [], "task": null},
    {"id": 2, "name": "!drop", "args": ["a"], "cost": null, "time": {"earliest_start": 20, "latest_start": 20, "earliest_end": 30, "latest_end": 30}, "resources": [], "task": null}
  ],
  "precedences": [)") + drop_after + R"(],
  "tree": []
})";
}

TEST(Verify, EveryLinearisationOfAPartialOrderIsChecked) {
  const auto dir = test_dir();
  const std::string d = write_file(dir, "d.lisp", kDomain);
  const std::string p = write_file(dir, "p.lisp", "(defproblem p hands () ((job)))\n");
  const std::string good = write_file(dir, "good.json", json_plan("[0, 2], [1, 2]"));
  const ToolRun r = run_shopchimp("validate", {d, p, good, "--orders", "20"});
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(has(r, "earliest-start order: valid")) << r.out;
  EXPECT_TRUE(has(r, "valid: 2 of 2 distinct orders (20 drawn, seed 1)")) << r.out;
  // Same input, same bytes.
  EXPECT_EQ(run_shopchimp("validate", {d, p, good, "--orders", "20"}).out, r.out);
  // Without the precedences, (!drop a) could start as early as 20 but latest_start 10 of the
  // pickups still puts them first: the windows alone order the plan.
  const std::string windows = write_file(dir, "windows.json", json_plan(""));
  EXPECT_EQ(run_shopchimp("validate", {d, p, windows, "--orders", "20"}).code, 0);
}

TEST(Verify, AChimpPlanOfATranslationIsReadAsItsShop2Actions) {
  // The translation's negation-check helper (!!NOT3) is not a SHOP2 step, and the argument
  // it appended to an operator head (here "extra") is not a SHOP2 argument.
  const auto dir = test_dir();
  const std::string d = write_file(dir, "d.lisp", kDomain);
  const std::string p = write_file(dir, "p.lisp", "(defproblem p hands () ((job)))\n");
  std::string text = json_plan("[3, 0], [3, 1], [0, 2], [1, 2]");
  text.replace(text.find("\"args\": [\"a\"], \"cost\": null, \"time\": {\"earliest_start\": 0"), 13, "\"args\": [\"a\", \"extra\"]");
  const std::string helper = R"(,
    {"id": 3, "name": "!!NOT3", "args": ["b"], "cost": null, "time": {"earliest_start": 0, "latest_start": 0, "earliest_end": 0, "latest_end": 0}, "resources": [], "task": null}
  ])";
  text.replace(text.find("\n  ],\n  \"precedences\""), 4, helper);
  const std::string plan = write_file(dir, "translated.json", text);
  const ToolRun r = run_shopchimp("validate", {d, p, plan, "--orders", "20"});
  EXPECT_EQ(r.code, 0) << text << "\n" << r.out;
  EXPECT_TRUE(has(r, "valid: 2 of 2 distinct orders (20 drawn, seed 1)")) << r.out;
}

TEST(Verify, AnInconsistentLinearisationIsReported) {
  const auto dir = test_dir();
  const std::string d = write_file(dir, "d.lisp", kDomain);
  const std::string p = write_file(dir, "p.lisp", "(defproblem p hands () ((job)))\n");
  // Loosen (!drop a)'s window so that it may start first: some orders put it before its pickup.
  std::string text = json_plan("");
  text.replace(text.find("\"earliest_start\": 20, \"latest_start\": 20"), 40, "\"earliest_start\": 0, \"latest_start\": 20");
  const std::string loose = write_file(dir, "loose.json", text);
  const ToolRun r = run_shopchimp("validate", {d, p, loose, "--orders", "30"});
  expect_invalid(r, {"invalid: ", "of 6 distinct orders (30 drawn, seed 1)"});
  const ToolRun steps = run_shopchimp("validate", {d, p, loose, "--orders", "30", "--steps-only"});
  expect_invalid(steps, {"precondition not satisfied: (HAVE A)"});
}

TEST(Verify, ABrokenJsonPlanNamesItsLocation) {
  const auto dir = test_dir();
  const std::string d = write_file(dir, "d.lisp", kDomain);
  const std::string p = write_file(dir, "p.lisp", "(defproblem p hands () ((job)))\n");
  const std::string bad = write_file(dir, "bad.json", "{\"format\": \"shopchimp-plan-1\",\n  \"actions\": [1]}\n");
  const ToolRun r = run_shopchimp("validate", {d, p, bad});
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(has(r, bad + ":2:15: error: expected an object as an action but found a number")) << r.out;
}

}  // namespace
}  // namespace sc::test

namespace sc::test {
namespace {

TEST(Verify, NewObjectsMatchTheNamesSHOPMakesOneToOne) {
  // SHOP names the boxes BOX-KIWI and BOX-BANJO; a plan (CHIMP's, say) may call them
  // anything that neither file names, as long as each name stands for one of them.
  const std::string tasks = "(two-boxes kiwi banjo)";
  EXPECT_EQ(validate({"", tasks, "(!pickup crate1)\n(!pickup crate2)\n"}).code, 0);
  EXPECT_EQ(validate({"", tasks, "(!pickup box-kiwi)\n(!pickup box-banjo)\n"}).code, 0);
  // One plan name for both of SHOP's objects.
  expect_invalid(validate({"", tasks, "(!pickup crate1)\n(!pickup crate1)\n"}),
                 {"step 2 (!PICKUP CRATE1): the decomposition's operator applies as (!PICKUP BOX-BANJO)"});
  // A name the problem uses is that object, never a new one.
  expect_invalid(validate({"(item kiwi)", tasks, "(!pickup kiwi)\n(!pickup crate2)\n"}),
                 {"step 1 (!PICKUP KIWI): the decomposition's operator applies as (!PICKUP BOX-KIWI)"});
}

}  // namespace
}  // namespace sc::test
