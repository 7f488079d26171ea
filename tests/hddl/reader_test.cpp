// The HDDL reader on every construct of the IPC 2020 total-order subset.
#include <gtest/gtest.h>

#include "hddl_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers::hddl::test {
namespace {

using K = Formula::Kind;

class ReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    d_ = read_domain(add_text("tiny-domain.hddl", kDomain));
    p_ = read_problem(add_text("tiny-problem.hddl", kProblem), d_);
  }
  const Method& method(const std::string& name) {
    for (const auto& m : d_.methods)
      if (m.name.text == name) return m;
    throw std::runtime_error("no method " + name);
  }
  const Action& action(const std::string& name) {
    for (const auto& a : d_.actions)
      if (a.name.text == name) return a;
    throw std::runtime_error("no action " + name);
  }
  Domain d_;
  Problem p_;
};

TEST_F(ReaderTest, HeaderRequirementsTypesConstants) {
  EXPECT_EQ(d_.name.text, "Tiny-Transport");
  ASSERT_EQ(d_.requirements.size(), 5u);
  EXPECT_EQ(d_.requirements[0].text, ":negative-preconditions");
  // "package vehicle - Locatable" then "locatable location - object": spelling kept.
  ASSERT_EQ(d_.types.size(), 4u);
  EXPECT_EQ(d_.types[0].name.text, "package");
  EXPECT_EQ(d_.types[0].parent.text, "Locatable");
  EXPECT_EQ(d_.types[1].parent.text, "Locatable");
  EXPECT_EQ(d_.types[3].name.text, "location");
  EXPECT_EQ(d_.types[3].parent.text, "object");
  ASSERT_EQ(d_.constants.size(), 1u);
  EXPECT_EQ(d_.constants[0].name.text, "depot");
  EXPECT_EQ(d_.constants[0].type.text, "location");
  EXPECT_EQ(d_.constants[0].name.loc.line, 5u);
  EXPECT_EQ(d_.constants[0].name.loc.column, 15u);
}

TEST_F(ReaderTest, PredicatesAndTasks) {
  ASSERT_EQ(d_.predicates.size(), 5u);
  // (road ?a ?b - location): both typed by the one group.
  ASSERT_EQ(d_.predicates[0].parameters.size(), 2u);
  EXPECT_EQ(d_.predicates[0].parameters[0].type.text, "location");
  EXPECT_TRUE(d_.predicates[4].parameters.empty());
  ASSERT_EQ(d_.tasks.size(), 2u);
  EXPECT_EQ(d_.tasks[1].name.text, "get-to");
  EXPECT_EQ(d_.tasks[1].parameters[0].type.text, "vehicle");
}

TEST_F(ReaderTest, SubtasksSortedByOrdering) {
  const Method& m = method("m-deliver");
  EXPECT_EQ(m.task.name.text, "deliver");
  ASSERT_EQ(m.parameters.size(), 4u);
  EXPECT_EQ(m.parameters[1].type.text, "location");
  // Written t1 t2 t3 t4, ordered t1<t2, t3<t4, t2<t3.
  ASSERT_EQ(m.subtasks.size(), 4u);
  EXPECT_EQ(m.subtasks[0].id.text, "t1");
  EXPECT_EQ(m.subtasks[1].name.text, "pick");
  EXPECT_EQ(m.subtasks[2].id.text, "t3");
  EXPECT_EQ(m.subtasks[3].name.text, "drop");
  ASSERT_EQ(m.precondition.kind, K::And);
  EXPECT_EQ(m.precondition.children[1].kind, K::Not);
  EXPECT_EQ(m.precondition.children[1].children[0].kind, K::Equal);
}

TEST_F(ReaderTest, OrderedSubtasksWithAndWithoutIds) {
  EXPECT_TRUE(method("m-there").subtasks.empty());
  EXPECT_EQ(method("m-there").precondition.kind, K::Atom);
  const Method& drive = method("m-drive");
  ASSERT_EQ(drive.subtasks.size(), 1u);
  EXPECT_TRUE(drive.subtasks[0].id.text.empty());
  EXPECT_EQ(drive.subtasks[0].args[2].text, "?l2");
  const Method& via = method("m-drive-via");
  ASSERT_EQ(via.subtasks.size(), 2u);
  EXPECT_EQ(via.subtasks[0].name.text, "get-to");
}

TEST_F(ReaderTest, PreconditionConnectives) {
  const Formula& drive = action("drive").precondition;
  ASSERT_EQ(drive.children.size(), 2u);
  EXPECT_EQ(drive.children[1].kind, K::Or);
  const Formula& pick = action("pick").precondition;
  ASSERT_EQ(pick.children.size(), 4u);
  EXPECT_EQ(pick.children[2].kind, K::Imply);
  ASSERT_EQ(pick.children[3].kind, K::Forall);
  EXPECT_EQ(pick.children[3].variables[0].name.text, "?q");
  EXPECT_EQ(pick.children[3].variables[0].type.text, "package");
  const Formula& drop = action("drop").precondition;
  ASSERT_EQ(drop.children[2].kind, K::Exists);
  EXPECT_EQ(drop.children[2].children[0].kind, K::Equal);
}

TEST_F(ReaderTest, Effects) {
  const Effect& drive = action("drive").effect;
  ASSERT_EQ(drive.children.size(), 3u);
  EXPECT_EQ(drive.children[0].kind, Effect::Delete);
  EXPECT_EQ(drive.children[1].kind, Effect::Add);
  EXPECT_EQ(drive.children[1].predicate.text, "at");
  const Effect& drop = action("drop").effect;
  ASSERT_EQ(drop.children[2].kind, Effect::Forall);
  ASSERT_EQ(drop.children[2].children[0].kind, Effect::When);
  EXPECT_EQ(drop.children[2].children[0].condition.predicate.text, "in");
  EXPECT_EQ(drop.children[2].children[0].children[0].predicate.text, "done");
}

TEST_F(ReaderTest, Problem) {
  EXPECT_EQ(p_.name.text, "tiny-1");
  EXPECT_EQ(p_.domain.text, "tiny-transport");  // names compare case-insensitively
  ASSERT_EQ(p_.objects.size(), 6u);
  EXPECT_EQ(p_.objects[2].name.text, "Truck");
  EXPECT_EQ(p_.objects[2].type.text, "vehicle");
  ASSERT_EQ(p_.htn.size(), 2u);
  EXPECT_EQ(p_.htn[1].args[0].text, "p2");
  ASSERT_EQ(p_.init.size(), 6u);
  EXPECT_EQ(p_.init[5].args[0].text, "truck");
  ASSERT_TRUE(p_.goal.has_value());
  EXPECT_EQ(p_.goal->kind, K::And);
  EXPECT_EQ(p_.init[0].loc.line, 7u);
}

TEST(Reader, HtnParametersAndOrderedTasks) {
  const Domain d = read_domain(add_text("d2.hddl", kDomain));
  const Problem p = read_problem(add_text("p2.hddl", R"((define (problem q) (:domain tiny-transport)
    (:objects p1 - package tr - vehicle a - location)
    (:htn :parameters (?l - location) :ordered-tasks (and (deliver p1 ?l) (get-to tr depot)))
    (:init)))"), d);
  ASSERT_EQ(p.htn_parameters.size(), 1u);
  EXPECT_EQ(p.htn_parameters[0].type.text, "location");
  ASSERT_EQ(p.htn.size(), 2u);
  EXPECT_EQ(p.htn[1].args[1].text, "depot");
  EXPECT_FALSE(p.goal.has_value());
}

// Declared names (types, constants and objects, predicates, tasks, variables) are found
// whatever the case of a reference; the spelling of each occurrence is kept.
TEST(Reader, NamesMatchInAnyCase) {
  const std::string domain =
      "(define (domain Mixed) (:types Thing) (:constants Home - THING)\n"
      " (:predicates (Holds ?X - thing))\n"
      " (:task Do :parameters (?T - THING))\n"
      " (:action Act :parameters (?a - thing) :precondition (holds ?A) :effect (not (HOLDS ?a)))\n"
      " (:method M :parameters (?Y - Thing) :task (do ?y) :ordered-subtasks (ACT ?y)))";
  const Domain d = read_domain(add_text("mixed-domain.hddl", domain));
  ASSERT_EQ(d.methods.size(), 1u);
  EXPECT_EQ(d.methods[0].task.args[0].text, "?y");
  EXPECT_EQ(d.methods[0].subtasks[0].name.text, "ACT");
  EXPECT_EQ(d.actions[0].precondition.predicate.text, "holds");
  const Problem p = read_problem(add_text("mixed-problem.hddl",
                                          "(define (problem P) (:domain MIXED) (:objects Obj - thing)\n"
                                          " (:htn :ordered-subtasks (DO obj)) (:init (holds OBJ) (Holds home)))"),
                                 d);
  ASSERT_EQ(p.init.size(), 2u);
  EXPECT_EQ(p.init[1].args[0].text, "home");
  EXPECT_EQ(p.htn[0].name.text, "DO");
  // A name that differs by more than case is still undeclared.
  EXPECT_THROW(read_problem(add_text("near-miss.hddl", "(define (problem P) (:domain mixed) (:objects o - thing)\n"
                                                        " (:htn :ordered-subtasks (do o)) (:init (holdz o)))"),
                            d),
               Error);
}

TEST(Reader, Sniff) {
  EXPECT_EQ(sniff("; c\n( define\n(domain x))"), FileKind::Domain);
  EXPECT_EQ(sniff("(DEFINE (Problem x))"), FileKind::Problem);
  EXPECT_EQ(sniff("(defdomain x ())"), FileKind::NotHddl);
  EXPECT_EQ(sniff("(define (foo x))"), FileKind::NotHddl);
  EXPECT_EQ(sniff(""), FileKind::NotHddl);
}

}  // namespace
}  // namespace sc::parsers::hddl::test
