// Effects beyond plain atom lists: add/delete items written as variables, and PDDL :action
// effects (and / not / forall / when) applied as SHOP3 splits them into adds and deletes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

// :add (?fact) / :delete (?fact) change the atom ?fact is bound to when the operator applies.
TEST(VariableEffects, AddAndDeleteTheBoundAtom) {
  const char* text = R"lisp(
(defdomain d (
  (:operator (!!assert ?fact) () () (?fact) 0)
  (:operator (!!delete ?fact) () (?fact) () 0)
  (:operator (!use ?x) ((p ?x) (not (q b))) () ())
  (:method (t) () ((!!assert (p a)) (!!delete (q b)) (!use a)))))
(defproblem p d ((q b)) ((t)))
)lisp";
  EXPECT_EQ(plans(text), (std::vector<std::string>{"(!!ASSERT (P A)) (!!DELETE (Q B)) (!USE A)"}));
}

TEST(VariableEffects, AnAtomThatWasNotAddedIsNotThere) {
  const char* text = R"lisp(
(defdomain d (
  (:operator (!!assert ?fact) () () (?fact) 0)
  (:operator (!use ?x) ((p ?x)) () ())
  (:method (t) () ((!!assert (p b)) (!use a)))))
(defproblem p d () ((t)))
)lisp";
  EXPECT_TRUE(plans(text).empty());
}

TEST(VariableEffects, AnUnboundItemIsAnError) {
  const char* text = R"lisp(
(defdomain d (
  (:operator (!bad) () () (?x))
  (:method (t) () ((!bad)))))
(defproblem p d () ((t)))
)lisp";
  EXPECT_THROW(plans(text), Error);
}

// Plans the only problem of a PDDL-flavoured domain text with the full loader and interpreter.
std::vector<std::string> plan_pddl(const std::string& text) {
  lisp::Interpreter interpreter;
  Loader loader{&interpreter};
  loader.load_text("pddl.lisp", text);
  const Problem& problem = loader.problems().at(0);
  Planner planner(loader.domain_for(problem), interpreter);
  PlanOptions options;
  options.which = PlanOptions::Which::All;
  std::vector<std::string> out;
  for (const auto& found : planner.plan(problem, options).plans) {
    std::string s;
    for (const auto& step : found.steps) s += (s.empty() ? "" : " ") + lisp::print(step.action);
    out.push_back(s);
  }
  return out;
}

// move deletes (clear ?b) and, for every table that is free, adds (on ?b table).
const std::string kMoveDomain = R"lisp(
(defdomain (d :type pddl-domain)
  ((:types block table)
   (:action move :parameters (?b - block)
    :precondition (clear ?b)
    :effect (and (not (clear ?b)) (forall (?y - table) (when (free ?y) (on ?b ?y)))))
   (:operator (!check) ((on b t1) (on b t3) (not (on b t2)) (not (clear b))) () ())
   (:method (once) () ((!move b) (!check)))
   (:method (twice) () ((!move b) (!move b)))))
)lisp";

std::string problem_with(const char* task) {
  return kMoveDomain + "(defproblem p d ((block b) (table t1) (table t2) (table t3) (free t1) (free t3) (clear b)) ((" +
         task + ")))";
}

TEST(PddlActionEffects, ConditionalForallAddsAndNegatedDeletes) {
  EXPECT_EQ(plan_pddl(problem_with("once")), (std::vector<std::string>{"(!MOVE B) (!CHECK)"}));
}

TEST(PddlActionEffects, TheDeletedPreconditionBlocksASecondMove) {
  EXPECT_TRUE(plan_pddl(problem_with("twice")).empty());
}

}  // namespace
}  // namespace sc::shop::testing
