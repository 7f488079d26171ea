#pragma once
// The SHOP domain and problem as the loader delivers them: every element is a normalised
// Lisp form (lisp::Value, cons cells carry source locations) wrapped in a typed record. The
// loader has already resolved the surface syntaxes (SHOP2 :operator / :method / :- , SHOP3
// :op / :action / :pddl-method, PDDL problems, domains defined inside functions) into this
// one form; the engine compiles these records into its own indexed representation.
#include <string>
#include <vector>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::shop {

using lisp::SymbolId;
using lisp::Value;

// (:operator head precondition delete-list add-list [cost]), SHOP1 (:operator head del add [cost]),
// SHOP3 (:op head :precond p :delete d :add a :cost c) and PDDL (:action name :parameters ...).
struct Operator {
  Value head;           // (!name ?v ...)
  Value precondition;   // a logical expression or a list of goals (implicit conjunction); NIL = true.
                        // :op implicit conjunctions are already rewritten to (and ...) as SHOP3 does.
  Value delete_list;    // list of atoms, (forall (?v..) bounds atoms) forms and (:protection a) items;
                        // may also be a single variable (meta-operators such as (!!assert ?g) with add ?g)
  Value add_list;       // same
  Value cost;           // cost form; the loader supplies 1.0 (single-float) when absent
  // PDDL :action only (pddl_action = true): delete_list/add_list are NIL and `effect` is the
  // PDDL effect, already translated to SHOP quantifier syntax: (and e...), (not atom),
  // (forall (?v..) bounds effect), (when condition effect), atom. SHOP3 (apply-action) splits
  // it into adds and deletes in the pre-state at application time; `when` conditions are
  // solved just-one, forall bounds all-solutions.
  Value effect;
  bool pddl_action = false;
  SourceLoc loc;
  [[nodiscard]] SymbolId name() const { return lisp::car(head).as_symbol(); }
};

struct Branch {
  Value name;          // branch name symbol (generated when absent)
  Value precondition;  // as written (NIL = true); `(:first ...)` / `(:sort-by ...)` kept as the head
  Value task_list;     // as written (the engine normalises ordered/unordered/immediate)
  SourceLoc loc;
};

// (:method head [name1] pre1 tasks1 [name2] pre2 tasks2 ...)
struct Method {
  Value head;  // (name ?v ...)
  std::vector<Branch> branches;
  SourceLoc loc;
  [[nodiscard]] SymbolId name() const { return lisp::car(head).as_symbol(); }
};

// (:- head [name1] body1 [name2] body2 ...)
struct Axiom {
  Value head;
  std::vector<Branch> branches;  // task_list unused (NIL)
  SourceLoc loc;
  [[nodiscard]] SymbolId name() const { return lisp::car(head).as_symbol(); }
};

struct Domain {
  SymbolId name = 0;
  SymbolId type = 0;                // the :type option (DOMAIN, PDDL-DOMAIN, ...), NIL when absent
  std::vector<Operator> operators;  // definition order
  std::vector<Method> methods;      // definition order (SHOP tries methods in this order)
  std::vector<Axiom> axioms;        // definition order (PDDL :types become (:- (super ?x) (type ?x)) axioms
                                    // and PDDL domains get SHOP3's (:- (= ?x ?x) nil) first)
  // The loader adds SHOP3's (:operator (!!inop) () () () 0) unless the domain defines !!INOP.
  SourceLoc loc;
  // Methods may bind variables their task left unbound (HDDL's deferred binding). Two answers
  // of a precondition that give equal subtasks then still differ in those bindings, which the
  // rest of the network reads, so they are not merged as SHOP3 merges equal reductions.
  bool reductions_bind_task_variables = false;
};

struct Problem {
  SymbolId name = 0;
  SymbolId domain = 0;        // 0 when the problem names no domain
  std::vector<Value> state;   // initial atoms, in the order written
  std::vector<SourceLoc> state_locs;
  Value tasks;                // task list as written: ((t1 ..) (t2 ..)) or (:ordered ...) / (:unordered ...)
  SourceLoc tasks_loc;
  SourceLoc loc;
};

}  // namespace sc::shop
