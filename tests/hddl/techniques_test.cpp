// The search techniques of the HDDL front end (docs/hddl.md), each on a small hand-made
// domain where plain SHOP depth-first search does not come back within a limit: with the
// technique the problem is planned, the plan is the one worked out by hand, and our own
// decomposition check (`shopchimp validate`) accepts it.
#include <gtest/gtest.h>

#include <string>

#include "../plan/cli_test.hpp"

namespace sc::parsers::hddl::test {
namespace {

// Right recursion: goto walks one door at a time and recurs after the move; m-step-door is
// tried before m-step-exit, and the doors only join a and b, so plain search walks
// a-b-a-b... for ever. The walk back to a recurs goto(c) under the state it started in.
const char* kCorridor = R"((define (domain corridor)
  (:requirements :typing :hierarchy :negative-preconditions)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (exit ?a ?b - room))
  (:task goto :parameters (?to - room))
  (:method m-arrived :parameters (?to - room) :task (goto ?to) :precondition (at ?to) :ordered-subtasks ())
  (:method m-step-door
    :parameters (?to ?from ?next - room)
    :task (goto ?to)
    :precondition (and (not (at ?to)) (at ?from) (door ?from ?next))
    :ordered-subtasks (and (move ?from ?next) (goto ?to)))
  (:method m-step-exit
    :parameters (?to ?from ?next - room)
    :task (goto ?to)
    :precondition (and (not (at ?to)) (at ?from) (exit ?from ?next))
    :ordered-subtasks (and (move ?from ?next) (goto ?to)))
  (:action move :parameters (?a ?b - room) :precondition (and (at ?a) (or (door ?a ?b) (exit ?a ?b)))
    :effect (and (not (at ?a)) (at ?b)))))";
const char* kCorridorProblem = R"((define (problem walk) (:domain corridor)
  (:objects a b c - room)
  (:htn :ordered-subtasks (goto c))
  (:init (door a b) (door b a) (exit b c) (at a))))";

// Static pull-up: m-job picks a ?tool by its type (nothing earlier constrains it), then
// sets 22 switches one by one (every setting a new state, so there are no cycles to cut)
// and only its last action, use, needs the static (fits ?tool ?part). Plain search tries
// all 2^22 switch settings with the first tool it enumerates (hammer or drill, whichever
// end of the list it starts from); pulled up, (fits ?tool ?part) picks the saw before any
// switch is set.
std::string switches_domain() {
  return R"((define (domain switches)
  (:requirements :typing :hierarchy :negative-preconditions)
  (:types tool part level)
  (:predicates (fits ?t - tool ?p - part) (next ?a ?b - level) (at-level ?l - level) (on ?l - level) (done ?p - part))
  (:task job :parameters (?p - part))
  (:task set-all :parameters ())
  (:method m-job :parameters (?p - part ?t - tool) :task (job ?p) :ordered-subtasks (and (set-all) (use ?t ?p)))
  (:method m-set-on :parameters (?l ?m - level) :task (set-all) :precondition (and (at-level ?l) (next ?l ?m))
    :ordered-subtasks (and (switch-on ?l ?m) (set-all)))
  (:method m-set-off :parameters (?l ?m - level) :task (set-all) :precondition (and (at-level ?l) (next ?l ?m))
    :ordered-subtasks (and (skip ?l ?m) (set-all)))
  (:method m-set-done :parameters () :task (set-all) :ordered-subtasks ())
  (:action switch-on :parameters (?l ?m - level) :precondition (at-level ?l)
    :effect (and (on ?l) (not (at-level ?l)) (at-level ?m)))
  (:action skip :parameters (?l ?m - level) :precondition (at-level ?l) :effect (and (not (at-level ?l)) (at-level ?m)))
  (:action use :parameters (?t - tool ?p - part) :precondition (fits ?t ?p) :effect (done ?p))))";
}
std::string switches_problem() {
  std::string levels, next;
  for (int i = 0; i <= 22; ++i) {
    levels += " l" + std::to_string(i);
    if (i > 0) next += " (next l" + std::to_string(i - 1) + " l" + std::to_string(i) + ")";
  }
  return "(define (problem s) (:domain switches) (:objects hammer saw drill - tool plank - part" + levels +
         " - level) (:htn :ordered-subtasks (job plank)) (:init (at-level l0)" + next + " (fits saw plank)) (:goal (done plank)))";
}

// Lazy binding: m-feed binds a sandwich, a bread, a filling and a plate by independent
// atoms; plain SHOP computes every answer of a precondition before trying the first, 30^4
// per child here. In levels, each binding is solved once the ones before it are chosen.
std::string kitchen_problem(int n) {
  std::string objects, init;
  for (int i = 1; i <= n; ++i) {
    const std::string k = std::to_string(i);
    objects += " c" + k + " - child s" + k + " - sandwich b" + k + " - bread f" + k + " - filling p" + k + " - plate";
    init += " (hungry c" + k + ") (free-s s" + k + ") (free-b b" + k + ") (free-f f" + k + ") (free-p p" + k + ")";
  }
  std::string htn, goal;
  for (int i = 1; i <= n; ++i) {
    htn += " (feed c" + std::to_string(i) + ")";
    goal += " (fed c" + std::to_string(i) + ")";
  }
  return "(define (problem k) (:domain kitchen) (:objects" + objects + ") (:htn :ordered-subtasks (and" + htn + ")) (:init" + init +
         ") (:goal (and" + goal + ")))";
}
const char* kKitchen = R"((define (domain kitchen)
  (:requirements :typing :hierarchy)
  (:types child sandwich bread filling plate)
  (:predicates (hungry ?c - child) (fed ?c - child) (free-s ?s - sandwich) (free-b ?b - bread) (free-f ?f - filling)
               (free-p ?p - plate))
  (:task feed :parameters (?c - child))
  (:method m-feed
    :parameters (?c - child ?s - sandwich ?b - bread ?f - filling ?p - plate)
    :task (feed ?c)
    :precondition (and (hungry ?c) (free-s ?s) (free-b ?b) (free-f ?f) (free-p ?p))
    :ordered-subtasks (and (make ?s ?b ?f) (serve ?c ?s ?p)))
  (:action make :parameters (?s - sandwich ?b - bread ?f - filling)
    :precondition (and (free-s ?s) (free-b ?b) (free-f ?f))
    :effect (and (not (free-s ?s)) (not (free-b ?b)) (not (free-f ?f))))
  (:action serve :parameters (?c - child ?s - sandwich ?p - plate)
    :precondition (and (hungry ?c) (free-p ?p))
    :effect (and (not (hungry ?c)) (fed ?c)))))";

// Literal order: m-route is written with its three stops enumerated first and the one
// selective atom, (start ?a), last. Written order tries about 100 x 200 x 200 stop triples
// per task before it reaches x100; with the fewest unbound variables first, (start ?a)
// checks ?a as soon as (stop ?a) binds it and (link ?a ?b), (link ?b ?c) follow at once.
std::string routes_problem() {
  std::string objects, init;
  for (int i = 1; i <= 200; ++i) {
    objects += " x" + std::to_string(i);
    init += " (stop x" + std::to_string(i) + ")";
    if (i < 200) init += " (link x" + std::to_string(i) + " x" + std::to_string(i + 1) + ")";
  }
  std::string htn;
  for (int i = 0; i < 20; ++i) htn += " (route)";
  return "(define (problem r) (:domain routes) (:objects" + objects + " - place) (:htn :ordered-subtasks (and" + htn +
         ")) (:init" + init + " (start x100)))";
}
const char* kRoutes = R"((define (domain routes)
  (:requirements :typing :hierarchy)
  (:types place)
  (:predicates (stop ?x - place) (link ?x ?y - place) (start ?x - place))
  (:task route :parameters ())
  (:method m-route
    :parameters (?a ?b ?c - place)
    :task (route)
    :precondition (and (stop ?a) (stop ?b) (stop ?c) (link ?b ?c) (link ?a ?b) (start ?a))
    :ordered-subtasks (and (go ?a ?b ?c)))
  (:action go :parameters (?a ?b ?c - place) :precondition () :effect ())))";

// Deferred binding (the switches again, with a paint task): m-job's ?c is only passed on to
// paint, whose two methods bind it by their own preconditions. Enumerated in m-job (plain
// literal order), the first colour
// tried is red or blue, whichever end of the list it starts from; paint fails with it
// after set-all, and all 2^22 switch settings are searched again before the next colour.
// Deferred, set-all is searched once and m-spray's (sprayable ?c) picks green.
const char* kPaint = R"((define (domain switches)
  (:requirements :typing :hierarchy)
  (:types part level colour)
  (:predicates (next ?a ?b - level) (at-level ?l - level) (on ?l - level) (sprayable ?c - colour) (brushable ?c - colour)
               (painted ?p - part ?c - colour))
  (:task job :parameters (?p - part))
  (:task set-all :parameters ())
  (:task paint :parameters (?p - part ?c - colour))
  (:method m-job :parameters (?p - part ?c - colour) :task (job ?p) :ordered-subtasks (and (set-all) (paint ?p ?c)))
  (:method m-spray :parameters (?p - part ?c - colour) :task (paint ?p ?c) :precondition (sprayable ?c)
    :ordered-subtasks (spray ?p ?c))
  (:method m-brush :parameters (?p - part ?c - colour) :task (paint ?p ?c) :precondition (brushable ?c)
    :ordered-subtasks (brush ?p ?c))
  (:method m-set-on :parameters (?l ?m - level) :task (set-all) :precondition (and (at-level ?l) (next ?l ?m))
    :ordered-subtasks (and (switch-on ?l ?m) (set-all)))
  (:method m-set-off :parameters (?l ?m - level) :task (set-all) :precondition (and (at-level ?l) (next ?l ?m))
    :ordered-subtasks (and (skip ?l ?m) (set-all)))
  (:method m-set-done :parameters () :task (set-all) :ordered-subtasks ())
  (:action switch-on :parameters (?l ?m - level) :precondition (at-level ?l)
    :effect (and (on ?l) (not (at-level ?l)) (at-level ?m)))
  (:action skip :parameters (?l ?m - level) :precondition (at-level ?l) :effect (and (not (at-level ?l)) (at-level ?m)))
  (:action spray :parameters (?p - part ?c - colour) :precondition (sprayable ?c) :effect (painted ?p ?c))
  (:action brush :parameters (?p - part ?c - colour) :precondition (brushable ?c) :effect (painted ?p ?c))))";
std::string paint_problem() {
  std::string p = switches_problem();
  p.replace(p.find("hammer saw drill - tool"), std::string("hammer saw drill - tool").size(), "red green blue - colour");
  p.replace(p.find("(fits saw plank)) (:goal (done plank))"), std::string("(fits saw plank)) (:goal (done plank))").size(),
            "(sprayable green)) (:goal (painted plank green))");
  return p;
}

// Failure memo: get-to is left-recursive (Transport's m_drive_to_via): a route to ?to is a
// route to a neighbour ?mid, then the drive. The target t has two dead-end cliques of 9
// places as neighbours, written before and after the one road towards the start (s - a -
// t), so whichever end the neighbours are enumerated from, a clique comes first. Path
// marks alone cut only places on the current route, so the search walks every simple path
// through the clique (about 9! of them) before it tries a; with the memo each clique place
// fails once under the unchanged state.
// Two 9-cliques next to the target t; s reaches t through a, unless `connected` is false.
std::string graph_problem(bool connected = true) {
  std::string objects = " s a t", roads;
  auto road = [&](const std::string& x, const std::string& y) { roads += " (road " + x + " " + y + ") (road " + y + " " + x + ")"; };
  auto clique = [&](const std::string& prefix) {
    for (int i = 1; i <= 9; ++i) {
      objects += " " + prefix + std::to_string(i);
      road(prefix + std::to_string(i), "t");
      for (int j = 1; j < i; ++j) road(prefix + std::to_string(i), prefix + std::to_string(j));
    }
  };
  clique("k");
  road("a", "t");
  if (connected) road("s", "a");
  clique("j");
  return "(define (problem g) (:domain graph) (:objects" + objects + " - place) (:htn :ordered-subtasks (get-to t)) (:init (at s)" +
         roads + ") (:goal (at t)))";
}
const char* kGraph = R"((define (domain graph)
  (:requirements :typing :hierarchy)
  (:types place)
  (:predicates (at ?x - place) (road ?x ?y - place))
  (:task get-to :parameters (?to - place))
  (:method m-drive :parameters (?from ?to - place) :task (get-to ?to) :ordered-subtasks (drive ?from ?to))
  (:method m-via :parameters (?mid ?to - place) :task (get-to ?to)
    :ordered-subtasks (and (get-to ?mid) (drive ?mid ?to)))
  (:method m-here :parameters (?to - place) :task (get-to ?to) :ordered-subtasks (noop ?to))
  (:action drive :parameters (?x ?y - place) :precondition (and (at ?x) (road ?x ?y)) :effect (and (not (at ?x)) (at ?y)))
  (:action noop :parameters (?x - place) :precondition (at ?x) :effect ())))";

// Settled goal literals: light li is tried first by resetting every lamp, which spoils
// the lamps the tasks before have lit; the goal wants all lit. Only l1 may reset, so plain
// search (goal checked at the end) tries 2^(n-1) combinations of the later tasks' methods,
// the one plan last. After light li no later task can light li, so (lit li) is checked from
// then on after each task that may reset it: each reset after the first fails at once.
const char* kLamps = R"((define (domain lamps)
  (:requirements :typing :hierarchy :universal-preconditions)
  (:types lamp)
  (:predicates (lit ?l - lamp))
  (:task light :parameters (?l - lamp))
  (:method m-reset :parameters (?l - lamp) :task (light ?l) :ordered-subtasks (and (reset-all) (switch ?l)))
  (:method m-switch :parameters (?l - lamp) :task (light ?l) :ordered-subtasks (switch ?l))
  (:action reset-all :parameters () :effect (forall (?x - lamp) (not (lit ?x))))
  (:action switch :parameters (?l - lamp) :effect (lit ?l))))";
std::string lamps_problem(int n) {
  std::string objects, tasks, goal;
  for (int i = 1; i <= n; ++i) {
    const std::string l = " l" + std::to_string(i);
    objects += l;
    tasks += " (light" + l + ")";
    goal += " (lit" + l + ")";
  }
  return "(define (problem row) (:domain lamps) (:objects" + objects + " - lamp) (:htn :ordered-subtasks (and" + tasks +
         ")) (:init) (:goal (and" + goal + ")))";
}

class HddlTechniques : public plan::test::CliTest {
 protected:
  // Plans with the techniques on, expects exactly `actions` (text format, one a line) and
  // has our decomposition check accept the IPC plan.
  void expect_plan(const std::string& files, const std::string& actions) {
    ASSERT_EQ(run("shop " + files + " --time-limit 20"), 0) << err_;
    EXPECT_EQ(out_.substr(out_.find("\n(") + 1), actions);
    ASSERT_EQ(run("shop " + files + " --format ipc --time-limit 20"), 0) << err_;
    const std::string plan = write("plan.ipc", out_);
    EXPECT_EQ(run("validate " + files + " " + plan), 0) << out_;
    EXPECT_EQ(out_.rfind("valid: a decomposition", 0), 0u) << out_;
  }
};

TEST_F(HddlTechniques, CycleAvoidanceCutsTheWalkBackInRightRecursion) {
  const std::string files = write("d.hddl", kCorridor) + " " + write("p.hddl", kCorridorProblem);
  // Plain SHOP search walks back and forth until the limit (exit 3).
  EXPECT_EQ(run("shop " + files + " --no-cycle-avoidance --time-limit 2 --memory-limit 500"), 3) << out_;
  expect_plan(files, "(move a b)\n(move b c)\n");
}

TEST_F(HddlTechniques, StaticPullUpFromALaterActionPicksTheToolFirst) {
  const std::string files = write("d.hddl", switches_domain()) + " " + write("p.hddl", switches_problem());
  EXPECT_EQ(run("shop " + files + " --no-pull-up --time-limit 3"), 3) << out_;
  // With the pull-up: all 22 switches on (m-set-on is tried first), then the saw.
  std::string expected;
  for (int i = 0; i < 22; ++i) expected += "(switch-on l" + std::to_string(i) + " l" + std::to_string(i + 1) + ")\n";
  expect_plan(files, expected + "(use saw plank)\n");
}

// 60 children: without lazy binding the search's cost grows about with the fifth power of
// their number (30: 2.3 s, 40: 14 s of CPU), so 60 stays far beyond the 3 s limit however
// fast the engine gets; with it the plan takes milliseconds.
TEST_F(HddlTechniques, LazyBindingSolvesIndependentBindingsOneAtATime) {
  const std::string files = write("d.hddl", kKitchen) + " " + write("p.hddl", kitchen_problem(60));
  EXPECT_EQ(run("shop " + files + " --no-lazy-binding --time-limit 3"), 3) << out_;
  ASSERT_EQ(run("shop " + files + " --time-limit 20"), 0) << err_;
  // Each child: a make then a serve, in the order of the initial task network.
  int lines = 0;
  for (size_t at = out_.find("\n("); at != std::string::npos; at = out_.find("\n(", at + 1)) ++lines;
  EXPECT_EQ(lines, 120) << out_;
  EXPECT_NE(out_.find("(serve c1 "), std::string::npos) << out_;
  EXPECT_LT(out_.find("(serve c1 "), out_.find("(serve c2 ")) << out_;
  ASSERT_EQ(run("shop " + files + " --format ipc --time-limit 20"), 0) << err_;
  const std::string plan = write("plan.ipc", out_);
  EXPECT_EQ(run("validate " + files + " " + plan), 0) << out_;
}

TEST_F(HddlTechniques, DeferredBindingLeavesAPassedOnVariableToTheSubtask) {
  const std::string files = write("d.hddl", kPaint) + " " + write("p.hddl", paint_problem());
  EXPECT_EQ(run("shop " + files + " --no-deferred-binding --time-limit 3"), 3) << out_;
  std::string expected;
  for (int i = 0; i < 22; ++i) expected += "(switch-on l" + std::to_string(i) + " l" + std::to_string(i + 1) + ")\n";
  expect_plan(files, expected + "(spray plank green)\n");
}

// Deferred binding leaves m-load's ?t to do-get-truck, where m-here binds it. Its two
// answers (t1, t4: both trucks are at a) give the same subtasks, (nop); they differ only in
// the binding the later (load c1 ?t a) reads, so both must be tried: only t4 fits. Merging
// them as equal reductions had left "no plan", and the verifier rejected the plan with t4.
const char* kTrucks = R"((define (domain trucks)
  (:requirements :negative-preconditions :typing :hierarchy)
  (:types truck place crate - object)
  (:predicates (at ?x - object ?p - place) (in ?c - crate ?t - truck) (fits ?c - crate ?t - truck))
  (:task do-load :parameters (?c - crate ?p - place))
  (:task do-get-truck :parameters (?t - truck ?p - place))
  (:method m-load :parameters (?c - crate ?p - place ?t - truck) :task (do-load ?c ?p) :precondition (at ?c ?p)
    :ordered-subtasks (and (t1 (do-get-truck ?t ?p)) (t2 (load ?c ?t ?p))))
  (:method m-here :parameters (?t - truck ?p - place) :task (do-get-truck ?t ?p) :precondition (at ?t ?p)
    :ordered-subtasks (and (t1 (nop))))
  (:method m-drive :parameters (?t - truck ?p ?from - place) :task (do-get-truck ?t ?p) :precondition (not (at ?t ?p))
    :ordered-subtasks (and (t1 (drive ?t ?from ?p))))
  (:action nop :parameters () :precondition () :effect ())
  (:action drive :parameters (?t - truck ?from ?to - place) :precondition (at ?t ?from)
    :effect (and (not (at ?t ?from)) (at ?t ?to)))
  (:action load :parameters (?c - crate ?t - truck ?p - place) :precondition (and (at ?c ?p) (at ?t ?p) (fits ?c ?t))
    :effect (and (not (at ?c ?p)) (in ?c ?t)))))";

TEST_F(HddlTechniques, DeferredBindingTriesEveryBindingOfAPassedOnVariable) {
  for (const char* fits : {"t1", "t4"}) {
    SCOPED_TRACE(fits);
    const std::string problem = std::string("(define (problem p) (:domain trucks) (:objects t1 t4 - truck a - place c1 - crate)\n") +
                                "  (:htn :subtasks (and (x (do-load c1 a))))\n  (:init (at t1 a) (at t4 a) (at c1 a) (fits c1 " +
                                fits + ")))";
    const std::string files = write("d.hddl", kTrucks) + " " + write("p.hddl", problem);
    // Pull-up would check (fits c1 ?t) in m-load already: without it the binding is made in m-here.
    ASSERT_EQ(run("shop " + files + " --no-pull-up --time-limit 20"), 0) << out_ << err_;
    EXPECT_EQ(out_.substr(out_.find("\n(") + 1), "(nop)\n(load c1 " + std::string(fits) + " a)\n");
    const std::string plan = write("plan.ipc", "==>\n0 nop\n1 load c1 " + std::string(fits) + " a\nroot 0\n<==\n");
    EXPECT_EQ(run("validate " + files + " " + plan), 0) << out_;
  }
}

TEST_F(HddlTechniques, FailureMemoWalksADeadEndOnceInLeftRecursion) {
  const std::string files = write("d.hddl", kGraph) + " " + write("p.hddl", graph_problem());
  // Path marks alone walk the cliques along every simple path before trying a.
  EXPECT_EQ(run("shop " + files + " --no-failure-memo --time-limit 3"), 3) << out_;
  expect_plan(files, "(drive s a)\n(drive a t)\n");
}

TEST_F(HddlTechniques, FailureMemoWithPathMarksProvesNoPlan) {
  // t cannot be reached from s: the search must end with "no plan". The memo alone does
  // not end (a completed instance's record is erased, and backtracking into it re-enters
  // it deeper at the same state); the marks alone take every simple path through the cliques.
  const std::string files = write("d.hddl", kGraph) + " " + write("p.hddl", graph_problem(false));
  EXPECT_EQ(run("shop " + files + " --no-failure-memo --time-limit 3"), 3) << out_;
  EXPECT_EQ(run("shop " + files + " --stats --time-limit 20"), 1) << out_ << err_;
  EXPECT_NE(out_.find("no plan"), std::string::npos) << out_;
}

TEST_F(HddlTechniques, SettledGoalLiteralsCutASpoiltPrefixAtOnce) {
  const std::string files = write("d.hddl", kLamps) + " " + write("p.hddl", lamps_problem(30));
  EXPECT_EQ(run("shop " + files + " --no-settled-goals --time-limit 3"), 3) << out_;
  std::string expected = "(reset-all)\n";
  for (int i = 1; i <= 30; ++i) expected += "(switch l" + std::to_string(i) + ")\n";
  expect_plan(files, expected);
}

TEST_F(HddlTechniques, LiteralOrderBindsTheSelectiveAtomFirst) {
  const std::string files = write("d.hddl", kRoutes) + " " + write("p.hddl", routes_problem());
  EXPECT_EQ(run("shop " + files + " --no-literal-order --time-limit 3"), 3) << out_;
  std::string expected;
  for (int i = 0; i < 20; ++i) expected += "(go x100 x101 x102)\n";
  expect_plan(files, expected);
}

}  // namespace
}  // namespace sc::parsers::hddl::test
