// The broken-input corpus: every malformed HDDL text is an sc::Error at the offending token,
// "file:line:col: error: ... expected ...", never a crash or a silent acceptance.
#include <gtest/gtest.h>

#include "hddl_text.hpp"
#include "parsers/hddl/sexpr.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers::hddl::test {
namespace {

struct Broken {
  const char* what;
  std::string text;
  std::string where;    // "line:col"
  std::string message;  // a part of the message
};

std::string domain_with(const std::string& body) {
  return "(define (domain d)\n(:types t - object)\n(:predicates (p ?x - t) (q))\n(:task k :parameters (?x - t))\n" + body + ")";
}

std::string render_error(const std::function<void()>& read) {
  try {
    read();
  } catch (const Error& e) {
    return e.render();
  }
  return "no error";
}

void expect_error(const std::string& file, const std::function<void()>& read, const Broken& b) {
  const std::string got = render_error(read);
  EXPECT_NE(got.find(file + ":" + b.where + ": error: "), std::string::npos) << b.what << ": " << got;
  EXPECT_NE(got.find(b.message), std::string::npos) << b.what << ": " << got;
  EXPECT_NE(got.find("expected"), std::string::npos) << b.what << ": " << got;
}

TEST(HddlErrors, Domains) {
  const std::vector<Broken> corpus = {
      {"unclosed list", "(define (domain d)\n(:types t)", "1:1", "unclosed '('"},
      {"stray paren", "(define (domain d)))", "1:20", "unbalanced ')'"},
      {"string", "(define (domain \"d\"))", "1:17", "unexpected character '\"'"},
      {"not define", "(domain d)", "1:1", "(define (domain NAME) ...)"},
      {"no name", "(define (domain))", "1:9", "(domain NAME)"},
      {"two forms", "(define (domain d)) (x)", "1:21", "end of the file"},
      {"unknown section", "(define (domain d) (:functions (f)))", "1:21", "but found ':functions'"},
      {"undeclared type", "(define (domain d) (:predicates (p ?x - u)))", "1:41", "declared type but found 'u'"},
      {"dangling dash", "(define (domain d) (:types a -))", "1:30", "type after '-'"},
      {"either", "(define (domain d) (:types a - (either b c)))", "1:32", "(either ...)"},
      {"variable constant", "(define (domain d) (:constants ?c))", "1:32", "constant name"},
      {"undeclared predicate", domain_with("(:action a :parameters (?x - t) :precondition (r ?x))"), "5:48", "declared predicate but found 'r'"},
      {"wrong arity", domain_with("(:action a :parameters (?x - t) :precondition (p ?x ?x))"), "5:47", "expected 1 arguments"},
      {"undeclared variable", domain_with("(:action a :parameters (?x - t) :effect (p ?y))"), "5:44", "declared variable but found '?y'"},
      {"undeclared constant", domain_with("(:action a :parameters () :effect (p c))"), "5:38", "undeclared name 'c'"},
      {"bad not effect", domain_with("(:action a :parameters () :effect (not q))"), "5:35", "(not (predicate ...))"},
      {"numeric effect", domain_with("(:action a :parameters () :effect (increase (total-cost) 1))"), "5:35", "numeric effects"},
      {"imply arity", domain_with("(:action a :parameters () :precondition (imply (q)))"), "5:41", "with 2 arguments"},
      {"missing value", domain_with("(:action a :parameters)"), "5:12", "value after :parameters"},
      {"unknown action key", domain_with("(:action a :duration 1)"), "5:12", "but found ':duration'"},
      {"method without task", domain_with("(:method m :parameters ())"), "5:1", ":task in method 'm'"},
      {"method of an action", domain_with("(:action a :parameters ()) (:method m :task (a))"), "5:46", "abstract task"},
      {"undeclared subtask", domain_with("(:method m :parameters (?x - t) :task (k ?x) :ordered-subtasks (and (z)))"), "5:70", "declared task or action but found 'z'"},
      {"subtask arity", domain_with("(:method m :parameters (?x - t) :task (k ?x) :ordered-subtasks (k))"), "5:64", "expected 1 arguments for task 'k'"},
      {"partial order", domain_with("(:method m :parameters (?x - t) :task (k ?x) :subtasks (and (a (k ?x)) (b (k ?x))))"), "5:1",
       "total order of the subtasks but 'a' and 'b'"},
      {"cyclic order",
       domain_with("(:method m :parameters (?x - t) :task (k ?x) :subtasks (and (a (k ?x)) (b (k ?x))) :ordering (and (< a b) (< b a)))"), "5:1",
       "form a cycle"},
      {"unknown id", domain_with("(:method m :parameters (?x - t) :task (k ?x) :subtasks (and (a (k ?x))) :ordering (< a c))"), "5:88",
       "subtask id but found 'c'"},
      {"bad ordering", domain_with("(:method m :parameters (?x - t) :task (k ?x) :subtasks (and (a (k ?x))) :ordering (a))"), "5:83",
       "ordering (< id1 id2)"},
      {"duplicate ids",
       domain_with("(:method m :parameters (?x - t) :task (k ?x) :subtasks (and (a (k ?x)) (a (k ?x))) :ordering (< a a))"), "5:73",
       "distinct subtask ids"},
      {"ordering beside ordered", domain_with("(:method m :parameters (?x - t) :task (k ?x) :ordered-subtasks (k ?x) :ordering ())"), "5:81",
       "no :ordering"},
      {"constraints", domain_with("(:method m :parameters (?x - t) :task (k ?x) :constraints (= ?x ?x))"), "5:59", "not supported"},
      {"formula atom", domain_with("(:action a :parameters () :precondition q)"), "5:41", "formula in parentheses"},
  };
  int n = 0;
  for (const auto& b : corpus) {
    const std::string file = "broken-domain-" + std::to_string(++n) + ".hddl";
    const uint32_t id = add_text(file, b.text);
    expect_error(file, [&] { (void)read_domain(id); }, b);
  }
}

TEST(HddlErrors, Problems) {
  const Domain d = read_domain(add_text("errors-domain.hddl", kDomain));
  const std::string head = "(define (problem p) (:domain tiny-transport)\n(:objects t1 - vehicle a b - location p1 - package)\n";
  const std::vector<Broken> corpus = {
      {"other domain", "(define (problem p) (:domain other) (:htn :subtasks ()))", "1:30", "domain 'Tiny-Transport'"},
      {"no htn", head + "(:init))", "1:1", "(:htn ...) section"},
      {"two htn", head + "(:htn :subtasks ()) (:htn :subtasks ()))", "3:21", "one :htn section"},
      {"unknown object", head + "(:htn :subtasks (deliver p2 a)))", "3:26", "undeclared name 'p2'"},
      {"undeclared type", "(define (problem p) (:domain tiny-transport) (:objects x - robot))", "1:60", "declared type but found 'robot'"},
      {"non-atom init", head + "(:htn :subtasks ()) (:init (not (at t1 a))))", "3:28", "ground atom"},
      {"variable in init", head + "(:htn :subtasks ()) (:init (at ?x a)))", "3:32", "declared variable"},
      {"goal shape", head + "(:htn :subtasks ()) (:goal))", "3:21", "(:goal FORMULA)"},
      {"htn keyword", head + "(:htn :tasks () :method x))", "3:17", "but found ':method'"},
      {"unknown section", head + "(:htn :subtasks ()) (:metric minimize (total-cost)))", "3:22", "but found ':metric'"},
  };
  int n = 0;
  for (const auto& b : corpus) {
    const std::string file = "broken-problem-" + std::to_string(++n) + ".hddl";
    const uint32_t id = add_text(file, b.text);
    expect_error(file, [&] { (void)read_problem(id, d); }, b);
  }
}

TEST(HddlErrors, DeepNestingIsAnErrorNotACrash) {
  std::string text = "(define (domain d) (:action a :parameters () :precondition ";
  for (size_t i = 0; i < 100000; ++i) text += "(not ";
  const uint32_t id = add_text("deep.hddl", text);
  const std::string got = render_error([&] { (void)read_domain(id); });
  EXPECT_NE(got.find("nested deeper than"), std::string::npos) << got;
}

}  // namespace
}  // namespace sc::parsers::hddl::test
