// The search techniques of the HDDL front end (docs/hddl.md), each on a small hand-made
// domain where plain SHOP depth-first search does not come back within a limit: with the
// technique the problem is planned, the plan is the one worked out by hand, and our own
// decomposition check (`shopchimp validate`) accepts it.
#include <gtest/gtest.h>

#include <string>

#include "../plan/cli_test.hpp"

namespace sc::parsers::hddl::test {
namespace {

// Right recursion: goto walks one door at a time and recurs after the move. From b the
// first door (in SHOP's state order, most recent first) leads back to a, so plain search
// walks a-b-a-b... for ever; the walk back to a recurs goto(c) under the state it started in.
const char* kCorridor = R"((define (domain corridor)
  (:requirements :typing :hierarchy :negative-preconditions)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room))
  (:task goto :parameters (?to - room))
  (:method m-arrived :parameters (?to - room) :task (goto ?to) :precondition (at ?to) :ordered-subtasks ())
  (:method m-step
    :parameters (?to ?from ?next - room)
    :task (goto ?to)
    :precondition (and (not (at ?to)) (at ?from) (door ?from ?next))
    :ordered-subtasks (and (move ?from ?next) (goto ?to)))
  (:action move :parameters (?a ?b - room) :precondition (and (at ?a) (door ?a ?b)) :effect (and (not (at ?a)) (at ?b)))))";
const char* kCorridorProblem = R"((define (problem walk) (:domain corridor)
  (:objects a b c - room)
  (:htn :ordered-subtasks (goto c))
  (:init (door b c) (door a b) (door b a) (at a))))";

// Static pull-up: m-job picks a ?tool by its type (nothing earlier constrains it), then
// sets 22 switches one by one (every setting a new state, so there are no cycles to cut)
// and only its last action, use, needs the static (fits ?tool ?part). Plain search tries
// all 2^22 switch settings with the first tool; pulled up, (fits ?tool ?part) picks the
// right tool before any switch is set.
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
  return "(define (problem s) (:domain switches) (:objects saw hammer - tool plank - part" + levels +
         " - level) (:htn :ordered-subtasks (job plank)) (:init (at-level l0)" + next + " (fits saw plank)) (:goal (done plank)))";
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

}  // namespace
}  // namespace sc::parsers::hddl::test
