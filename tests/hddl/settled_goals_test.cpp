// Settled goal literals (shop/hddl/settled_goals.hpp): which goal literals are checked
// before which task of the initial task network, worked out by hand on a small domain.
#include <gtest/gtest.h>

#include <string>

#include "hddl_text.hpp"
#include "lisp/printer.hpp"
#include "shop/hddl/settled_goals.hpp"

namespace sc::parsers::hddl::test {
namespace {

// light ?l may switch ?l on, and (by m-reset) switch every lamp off; fix ?l switches ?l on,
// lamp l9 (a constant) off, and breaks ?l. Nothing switches a lamp on except for its own
// task, nothing mends a lamp.
const char* kDomain = R"((define (domain lamps)
  (:requirements :typing :hierarchy :universal-preconditions)
  (:types lamp)
  (:constants l9 - lamp)
  (:predicates (lit ?l - lamp) (broken ?l - lamp))
  (:task light :parameters (?l - lamp))
  (:task fix :parameters (?l - lamp))
  (:method m-reset :parameters (?l - lamp) :task (light ?l) :ordered-subtasks (and (reset-all) (switch ?l)))
  (:method m-switch :parameters (?l - lamp) :task (light ?l) :ordered-subtasks (switch ?l))
  (:method m-fix :parameters (?l - lamp) :task (fix ?l) :ordered-subtasks (and (switch ?l) (unswitch l9) (break ?l)))
  (:action reset-all :parameters () :effect (forall (?x - lamp) (not (lit ?x))))
  (:action unswitch :parameters (?l - lamp) :effect (not (lit ?l)))
  (:action switch :parameters (?l - lamp) :effect (lit ?l))
  (:action break :parameters (?l - lamp) :effect (broken ?l))))";

std::vector<std::vector<std::string>> settled(const char* problem) {
  static int n = 0;
  ++n;
  const Domain d = read_domain(add_text("settled-domain-" + std::to_string(n) + ".hddl", kDomain));
  const Problem p = read_problem(add_text("settled-problem-" + std::to_string(n) + ".hddl", problem), d);
  std::vector<std::vector<std::string>> out;
  for (const auto& at : shop::hddl::settled_goal_literals(d, p)) {
    auto& names = out.emplace_back();
    for (const Formula* f : at) {
      const Formula& atom = f->kind == Formula::Kind::Not ? f->children[0] : *f;
      names.push_back((f->kind == Formula::Kind::Not ? "-" : "") + atom.predicate.text + " " + atom.args[0].text);
    }
  }
  return out;
}

TEST(HddlSettledGoals, ALiteralIsCheckedAfterItsLastChanceAndAfterEachTaskThatMaySpoilIt) {
  const auto out = settled(R"((define (problem p) (:domain lamps) (:objects l1 l2 l3 l4 - lamp)
    (:htn :ordered-subtasks (and (light l1) (fix l2) (light l3)))
    (:init) (:goal (and (lit l1) (lit l2) (not (lit l3)) (lit l4) (not (lit l9)) (not (broken l2))))))");
  // lit l4: no task lights l4, so it must hold at once, and again after each light (a
  // reset may switch it off); fix never switches l4 off. lit l1: settled after light l1,
  // spoilt only by light l3. lit l2: settled after fix l2. not lit l3: light l3 may make it
  // true, so only the goal checks it; so for not lit l9 (fix l2 and light l3 may switch
  // l9 off). not broken l2: nothing mends, so it must hold at once, and again after fix l2.
  const std::vector<std::vector<std::string>> expected{
      {"lit l4", "-broken l2"}, {"lit l1", "lit l4"}, {"lit l2", "-broken l2"}};
  EXPECT_EQ(out, expected);
}

TEST(HddlSettledGoals, AnHtnParameterMayBeAnyObject) {
  const auto out = settled(R"((define (problem p) (:domain lamps) (:objects l1 l2 - lamp)
    (:htn :parameters (?x - lamp) :ordered-subtasks (and (fix l1) (fix ?x)))
    (:init) (:goal (and (lit l1) (lit l2)))))");
  // fix ?x may light l1 or l2: nothing is settled before the last task; after fix l1,
  // lit l2 may still come from fix ?x.
  const std::vector<std::vector<std::string>> expected{{}, {}};
  EXPECT_EQ(out, expected);
}

}  // namespace
}  // namespace sc::parsers::hddl::test
