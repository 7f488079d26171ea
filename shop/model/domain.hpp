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

// (:operator head precondition delete-list add-list [cost])
struct Operator {
  Value head;           // (!name ?v ...)
  Value precondition;   // a logical expression or a list of goals (implicit conjunction); NIL = true
  Value delete_list;    // list of atoms, (forall ...) forms and (:protection a) items
  Value add_list;       // same
  Value cost;           // cost form; the loader supplies 1.0 (single-float) when absent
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
  std::vector<Operator> operators;  // definition order
  std::vector<Method> methods;      // definition order (SHOP tries methods in this order)
  std::vector<Axiom> axioms;        // definition order
  SourceLoc loc;
};

struct Problem {
  SymbolId name = 0;
  SymbolId domain = 0;        // 0 when the problem names no domain
  std::vector<Value> state;   // initial atoms, in the order written
  std::vector<SourceLoc> state_locs;
  Value tasks;                // task list as written: ((t1 ..) (t2 ..)) or (:ordered ...) / (:unordered ...)
  SourceLoc loc;
};

}  // namespace sc::shop
