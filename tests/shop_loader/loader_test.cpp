// The SHOP loader against hand-checked expectations taken from SHOP3's parser
// (shop3/io/input.lisp, shop3/pddl/pddl.lisp): operator syntaxes, method labels and
// branches, axiom regularisation, :op conjunction rewriting, PDDL actions and methods,
// problems in SHOP2 and SHOP3 forms, domains defined inside functions, includes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/loader/checks.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop {
namespace {

using lisp::print;

std::string name(lisp::SymbolId id) { return lisp::SymbolTable::global().name(id); }

const Operator& op(const Domain& d, const std::string& n) {
  for (const auto& o : d.operators)
    if (name(o.name()) == n) return o;
  throw std::runtime_error("no operator " + n);
}

const Domain& only_domain(const Loader& l) { return l.domain_for(l.problems().at(0)); }

TEST(ShopLoader, OperatorSyntaxesAndCosts) {
  Loader l;
  l.load_text("ops.lisp", R"(
    (defdomain d ((:operator (!shop1 ?a) ((p ?a)) ((q ?a)))
                  (:operator (!shop1c ?a) ((p ?a)) ((q ?a)) 5)
                  (:operator (!shop2 ?a) ((r ?a)) ((p ?a)) ((q ?a)))
                  (:operator (!shop2c ?a) ((r ?a)) ((p ?a)) ((q ?a)) (+ 1 2))
                  (:op (!new ?a) :precond ((r ?a) (s ?a)) :add ((q ?a)))
                  (:op (!one ?a) :precond ((r ?a)) :delete ((q ?a)) :cost 0)))
    (defproblem p d () ((!shop1 x))))");
  const Domain& d = only_domain(l);
  EXPECT_EQ(print(op(d, "!SHOP1").precondition), "NIL");
  EXPECT_EQ(print(op(d, "!SHOP1").delete_list), "((P ?A))");
  EXPECT_EQ(print(op(d, "!SHOP1").cost), "1.0");
  EXPECT_EQ(print(op(d, "!SHOP1C").cost), "5");
  EXPECT_EQ(print(op(d, "!SHOP2").precondition), "((R ?A))");
  EXPECT_EQ(print(op(d, "!SHOP2C").cost), "(+ 1 2)");
  EXPECT_EQ(print(op(d, "!NEW").precondition), "(AND (R ?A) (S ?A))");
  EXPECT_EQ(print(op(d, "!ONE").precondition), "(R ?A)");
  EXPECT_EQ(print(op(d, "!ONE").cost), "0");
  EXPECT_EQ(print(op(d, "!!INOP").cost), "0");  // SHOP3 adds (!!inop) with cost 0
}

TEST(ShopLoader, MethodLabelsAndBranches) {
  Loader l;
  l.load_text("methods.lisp", R"(
    (defdomain d ((:operator (!a) () () ())
                  (:method (m1) first ((p)) ((!a)) second () ())
                  (:method (m2) ((p)) ((!a)) ((q)) ((!a)))
                  (:method my-label (m3) ((p)) ((!a)))
                  (:method (m4) only ((p)) ((!a)))))
    (defproblem p d () ((m1))))");
  const Domain& d = only_domain(l);
  ASSERT_EQ(d.methods.size(), 4u);
  EXPECT_EQ(print(d.methods[0].branches[0].name), "FIRST");
  EXPECT_EQ(print(d.methods[0].branches[1].name), "SECOND");
  EXPECT_EQ(print(d.methods[0].branches[1].precondition), "NIL");
  ASSERT_EQ(d.methods[1].branches.size(), 2u);
  EXPECT_EQ(print(d.methods[1].branches[1].precondition), "((Q))");
  // SHOP3 counts a label-less precondition/task-list pair as a branch of its own, so even a
  // labelled method with one pair gets a generated branch name <label>0--<n>.
  EXPECT_EQ(print(d.methods[2].branches[0].name).rfind("#:MY-LABEL0--", 0), 0u);
  EXPECT_EQ(print(d.methods[3].branches[0].name), "ONLY");
}

TEST(ShopLoader, AxiomsShop1AndShop2Styles) {
  Loader l;
  l.load_text("axioms.lisp", R"(
    (defdomain d ((:operator (!a) () () ())
                  (:- (same ?x ?x) nil)
                  (:- (two ?x) ((p ?x)) ((q ?x)))
                  (:- (named ?x) b1 ((p ?x)) b2 ((q ?x)))))
    (defproblem p d () ((!a))))");
  const Domain& d = only_domain(l);
  ASSERT_EQ(d.axioms.size(), 3u);
  ASSERT_EQ(d.axioms[0].branches.size(), 1u);
  EXPECT_EQ(print(d.axioms[0].branches[0].precondition), "NIL");
  ASSERT_EQ(d.axioms[1].branches.size(), 2u);  // SHOP1: every list is a body
  EXPECT_EQ(print(d.axioms[1].branches[1].precondition), "((Q ?X))");
  ASSERT_EQ(d.axioms[2].branches.size(), 2u);
  EXPECT_EQ(print(d.axioms[2].branches[1].name), "B2");
}

TEST(ShopLoader, PddlActionIsTranslatedAsShop3Does) {
  Loader l;
  l.load_text("pddl.lisp", R"(
    (defdomain (d :type pddl-domain)
      ((:types block table)
       (:action move :parameters (?b - block ?t)
        :precondition (and (clear ?b) (forall (?x - block) (not (on ?x ?b))))
        :effect (and (not (clear ?b)) (forall (?y - table) (when (free ?y) (on ?b ?y)))))
       (:pddl-method (go ?b) (exists (?t - table) (free ?t)) (!move ?b ?b))))
    (defproblem p d ((block b)) ((go b))))");
  const Domain& d = only_domain(l);
  const Operator& move = op(d, "!MOVE");
  EXPECT_TRUE(move.pddl_action);
  EXPECT_EQ(print(move.head), "(!MOVE ?B ?T)");
  EXPECT_EQ(print(move.precondition),
            "(AND (AND (ENFORCE (BLOCK ?B) \"Parameter ~a unbound or ill-typed. Should be ~a\" '?B 'BLOCK) "
            "(ENFORCE (OBJECT ?T) \"Parameter ~a unbound or ill-typed. Should be ~a\" '?T 'OBJECT)) "
            "(AND (CLEAR ?B) (FORALL (?X) (BLOCK ?X) (NOT (ON ?X ?B)))))");
  EXPECT_EQ(print(move.effect), "(AND (NOT (CLEAR ?B)) (FORALL (?Y) (TABLE ?Y) (WHEN (FREE ?Y) (ON ?B ?Y))))");
  ASSERT_EQ(d.methods.size(), 1u);
  EXPECT_EQ(print(d.methods[0].branches[0].precondition), "(EXISTS (?T) (TABLE ?T) (FREE ?T))");
  // equality axiom first, type axioms last in reverse declaration order
  ASSERT_EQ(d.axioms.size(), 3u);
  EXPECT_EQ(print(d.axioms[0].head), "(= ?X ?X)");
  EXPECT_EQ(print(d.axioms[1].branches[0].precondition), "(TABLE ?X)");
  EXPECT_EQ(print(d.axioms[2].branches[0].precondition), "(BLOCK ?X)");
}

TEST(ShopLoader, ActionsNeedAPddlDomainClass) {
  Loader l;
  EXPECT_THROW(l.load_text("plain.lisp", "(defdomain d ((:action a :parameters () :effect (p))))"), Error);
}

TEST(ShopLoader, ProblemForms) {
  Loader l;
  l.load_text("problems.lisp", R"(
    (defdomain d1 ((:operator (!a) () () ())))
    (defdomain d2 ((:operator (!a) () () ())))
    (defproblem four d1 ((p 1)) ((!a)))
    (defproblem three ((p 2)) ((!a)))
    (make-problem 'made '((p 3)) '(:unordered (!a)))
    (make-problem '(keyed :domain d1) '() '((!a)))
    #.(make-problem 'readtime 'd1 '() '((!a)))
    (defproblem three ((p 4)) ((!a))))");
  ASSERT_EQ(l.problems().size(), 5u);
  EXPECT_EQ(name(l.problems()[0].name), "FOUR");
  EXPECT_EQ(name(l.domain_for(l.problems()[0]).name), "D1");
  EXPECT_EQ(name(l.domain_for(*l.find_problem(lisp::intern("MADE"))).name), "D2");  // *domain*: the last defined
  EXPECT_EQ(name(l.domain_for(*l.find_problem(lisp::intern("KEYED"))).name), "D1");
  EXPECT_EQ(print(l.find_problem(lisp::intern("MADE"))->tasks), "(:UNORDERED (!A))");
  // the redefinition replaces the first THREE and comes last
  EXPECT_EQ(name(l.problems().back().name), "THREE");
  EXPECT_EQ(print(l.problems().back().state.at(0)), "(P 4)");
  EXPECT_EQ(Loader::read_symbol("three"), lisp::intern("THREE"));
}

TEST(ShopLoader, DomainDefinedInsideAFunctionThatTheFileCalls) {
  Loader l;
  l.load_text("wrapped.lisp", R"(
    (defun define-it ()
      (let ((*define-silently* t))
        (defdomain (wrapped :redefine-ok t) ((:operator (!a) () () ())))))
    (eval-when (:load-toplevel :execute) (define-it))
    (defproblem p wrapped () ((!a))))");
  EXPECT_EQ(name(only_domain(l).name), "WRAPPED");
}

TEST(ShopLoader, WithTheInterpreterFormsRunInOrderAndArgumentsAreEvaluated) {
  lisp::Interpreter interp;
  Loader l(&interp);
  l.load_text("interp.lisp", R"(
    (defparameter *world* '((at home) (fuel 3)))
    (defun define-it ()
      (let ((*define-silently* t))
        (defdomain (wrapped :redefine-ok t) ((:operator (!go ?to) () () ((at ?to)))))))
    (eval-when (:load-toplevel :execute) (define-it))
    (make-problem 'trip 'wrapped (append *world* (list '(extra 1))) '((!go shop))))");
  ASSERT_EQ(l.problems().size(), 1u);
  EXPECT_EQ(name(l.domain_for(l.problems()[0]).name), "WRAPPED");
  EXPECT_EQ(print(lisp::list_from(l.problems()[0].state)), "((AT HOME) (FUEL 3) (EXTRA 1))");
  EXPECT_TRUE(l.helper_forms().empty());
  EXPECT_EQ(print(interp.eval(lisp::list({lisp::sym("LENGTH"), lisp::sym("*WORLD*")}))), "2");
}

TEST(ShopLoader, IncludeOfAPddlDomainFile) {
  const auto dir = std::filesystem::temp_directory_path() / "shopchimp-loader-include";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "base.pddl") << "(define (domain base) (:requirements :typing) (:types thing)"
                                      " (:action poke :parameters (?t - thing) :precondition (ok ?t) :effect (poked ?t)))\n";
  std::ofstream(dir / "top.lisp") << "(defdomain (top :type pddl-domain) ((:include base \"base.pddl\")"
                                     " (:method (go ?t) () ((!poke ?t)))))\n(defproblem p top ((thing a)) ((go a)))\n";
  Loader l;
  l.load_file((dir / "top.lisp").string());
  const Domain& d = only_domain(l);
  EXPECT_TRUE(op(d, "!POKE").pddl_action);
  EXPECT_NO_THROW(check_domain(d));
  EXPECT_NO_THROW(check_problem(d, l.problems()[0]));
}

TEST(ShopLoader, ErrorsCarryTheirLocation) {
  Loader l;
  try {
    l.load_text("bad.lisp", "(defdomain d\n  ((:operator (!a) () () ())\n   (:bogus x)))\n");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.render().rfind("bad.lisp:3:4: error: unknown domain item keyword :BOGUS", 0), 0u) << e.render();
  }
}

TEST(ShopLoader, ChecksArityUndefinedTasksAndUnboundEffects) {
  Loader l;
  l.load_text("checks.lisp", R"(
    (defdomain d ((:operator (!a ?x) () () ((p ?x)))
                  (:operator (!b ?x) () () ((p ?y)))
                  (:operator (!c ?x) ((q ?y)) () ((forall (?z) ((r ?z)) ((p ?x ?y ?z)))))))
    (defproblem ok d () ((!a 1)))
    (defproblem arity d () ((!a 1 2)))
    (defproblem undefined d () ((nothing))))");
  const Domain& d = only_domain(l);
  const auto& probs = l.problems();
  try {
    check_domain(d);
    FAIL() << "expected the unbound ?Y";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unbound variable ?Y in the add list of operator !B"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_problem(d, probs[0]));
  EXPECT_THROW(check_problem(d, probs[1]), Error);
  EXPECT_THROW(check_problem(d, probs[2]), Error);
}

}  // namespace
}  // namespace sc::shop
