#pragma once
// The domain compiled once: every schema (operator, method, axiom) gets a binding frame
// whose slots are its variables; atoms become patterns of Terms; logical expressions become
// Goal nodes laid out as SHOP3's prover reads them (docs/shop3-semantics.md §4.1); task lists
// are normalised as process-task-list does (§2.1).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "lisp/value.hpp"
#include "shop/engine/overlay.hpp"
#include "support/source.hpp"

namespace sc::shop::engine {

using lisp::SymbolId;
using lisp::Value;

struct Term {
  enum Kind : uint8_t { Const, Var, List };
  Kind kind = Const;
  uint32_t slot = 0;    // Var: frame slot
  uint32_t first = 0;   // List: first element in CompiledDomain::terms
  uint32_t count = 0;   // List: number of elements
  bool dotted = false;  // List: terms[first + count] is the tail (?x . ?rest)
  Value value;          // Const: the datum; Var: the variable symbol (printed when unbound)
};

struct TermRange {
  uint32_t first = 0;
  uint32_t count = 0;
};

enum class GoalKind : uint8_t {
  True,       // the empty goal
  Atom,       // (pred args...)
  SubQuery,   // (and ...) / (imply A B): ALL of the child sequence, then the continuation
  Or,         // (or d1 d2 ...): ALL of each disjunct
  Not,        // (not g)
  Forall,     // (forall (?v) bounds conds)
  Exists,     // (exists (?v) bounds conds)
  Eval,       // (eval form) / (call f args...)
  Assign,     // (assign ?v form)
  AssignStar, // (assign* ?v form)
  Setof,      // (setof ?t g ?out)
  Bagof,      // (bagof ?t g ?out)
  Enforce,    // (enforce g fmt args...)
  Meta,       // a variable used as a goal: its value, a ground atom, must hold
  Malformed,  // not a logical expression: an error only when the prover reaches it (as SHOP3)
};

// A sequence of goals solved head first (an implicit conjunction).
struct GoalSeq {
  std::vector<uint32_t> goals;
};

struct Goal {
  GoalKind kind = GoalKind::True;
  SymbolId predicate = 0;      // Atom
  bool has_axioms = false;     // Atom: some axiom concludes this predicate
  TermRange args;              // Atom: arguments; Setof/Bagof: [term]; Enforce: error args
  std::vector<uint32_t> seqs;  // children (GoalSeq ids): SubQuery [body]; Or: disjuncts;
                               // Not [g]; Forall/Exists [bounds, conds]; Setof [g]; Enforce [g]
  std::vector<uint32_t> query_slots;  // slots of the variables of a sub-query's answers
  uint32_t form = 0;           // evaluator handle (Eval, Assign, AssignStar)
  uint32_t var_slot = 0;       // Assign/AssignStar variable; Setof/Bagof output
  bool var_is_slot = true;     // false: Assign's first argument is a constant
  Value var_value;             // that constant
  bool imply = false;          // SubQuery made from imply: its antecedent must be ground
  uint32_t imply_antecedent = 0;  // seq id of A (groundness check)
  Value source;                // the goal form as written (messages)
  SourceLoc loc;
};

// A precondition as find-satisfiers sees it.
struct Precondition {
  enum Mode : uint8_t { Plain, First, SortBy };
  Mode mode = Plain;
  uint32_t seq = 0;        // GoalSeq id
  uint32_t sort_key = 0;   // evaluator handle of the key (SortBy)
  bool has_pred = false;
  Value sort_pred;         // the predicate form, evaluated once per use (default #'<)
  uint32_t sort_pred_form = 0;
  bool empty = true;       // () -- exactly one solution
  SourceLoc loc;           // of the (:sort-by ...) form: errors of its key and predicate point there
};

// Task list templates (process-task-list normal form).
struct TaskTemplate {
  enum Kind : uint8_t { Ordered, Unordered, Task };
  Kind kind = Task;
  std::vector<uint32_t> children;  // Ordered / Unordered
  SymbolId name = 0;               // Task
  bool immediate = false;
  TermRange args;
  // Per argument: evaluator handle + 1 for (call ...), 0 = term; empty when no argument is
  // a call (the common case, and problem task lists are compiled on every plan).
  std::vector<int32_t> arg_forms;
  [[nodiscard]] int32_t arg_form(uint32_t i) const { return arg_forms.empty() ? 0 : arg_forms[i]; }
  SourceLoc loc;
};

struct Effect {
  enum Kind : uint8_t { Atom, Protection, Forall, Splice };  // Splice: a variable bound to a list of atoms
  Kind kind = Atom;
  SymbolId predicate = 0;
  TermRange args;               // Atom / Protection atom
  uint32_t bounds = 0;          // Forall: GoalSeq of the bounds
  std::vector<uint32_t> query_slots;
  std::vector<uint32_t> atoms;  // Forall: Effect ids (atoms / protections)
  Term list;                    // Splice: the variable
  bool protected_atom = false;  // Splice of (:protection ?g): the value is one atom
  bool single_atom = false;     // Splice of an item ?g: the value is one atom (or (:protection a))
  SourceLoc loc;
};

struct CompiledOperator {
  SymbolId name = 0;
  TermRange head;  // arguments after the name
  uint32_t nslots = 0;
  Precondition pre;
  std::vector<uint32_t> deletes;  // Effect ids
  std::vector<uint32_t> adds;
  bool written_order = false;  // PDDL action: effects apply in written order (SHOP3 appends them)
  bool constant_cost = true;
  Value cost;          // when constant
  uint32_t cost_form = 0;
  std::vector<Value> slot_names;
  Value pre_source;  // the precondition as written (messages)
  SourceLoc loc;
};

struct CompiledBranch {
  Value label;
  Precondition pre;
  uint32_t tasks = 0;  // TaskTemplate root
  SourceLoc loc;
};

struct CompiledMethod {
  SymbolId name = 0;
  TermRange head;
  uint32_t arity = 0;
  uint32_t nslots = 0;
  std::vector<CompiledBranch> branches;
  std::vector<Value> slot_names;
  SourceLoc loc;
};

struct CompiledAxiom {
  SymbolId name = 0;
  TermRange head;
  uint32_t nslots = 0;
  struct Body {
    bool first = false;
    uint32_t seq = 0;
  };
  std::vector<Body> bodies;
  std::vector<Value> slot_names;
  SourceLoc loc;
};

// What a compiled Lisp form reads from the frame: the slots and their variable symbols
// (an unbound variable is passed as its symbol).
struct FormInfo {
  std::vector<std::pair<uint32_t, Value>> slots;
  uint32_t width = 0;
};

// Definitions by name in one array access (a hash lookup per task was a few percent of a
// small problem's planning time). Symbol ids are dense; a name interned after the domain was
// compiled is simply not found.
template <class V>
class BySymbol {
 public:
  [[nodiscard]] const V* find(SymbolId s) const {
    return s < slot_.size() && slot_[s] != kNone ? &values_[slot_[s]] : nullptr;
  }
  [[nodiscard]] size_t count(SymbolId s) const { return find(s) != nullptr ? 1 : 0; }
  V& operator[](SymbolId s) {
    if (s >= slot_.size()) slot_.resize(size_t{s} + 1, kNone);
    if (slot_[s] == kNone) {
      slot_[s] = static_cast<uint32_t>(values_.size());
      values_.emplace_back();
    }
    return values_[slot_[s]];
  }

 private:
  static constexpr uint32_t kNone = ~0u;
  std::vector<uint32_t> slot_;  // symbol -> index into values_
  std::vector<V> values_;
};

struct CompiledDomain {
  std::vector<FormInfo> forms;  // indexed by evaluator handle
  std::vector<Term> terms;
  std::vector<Goal> goals;
  std::vector<GoalSeq> seqs;
  std::vector<TaskTemplate> task_templates;
  std::vector<Effect> effects;
  std::vector<CompiledOperator> operators;
  std::vector<CompiledMethod> methods;
  std::vector<CompiledAxiom> axioms;
  BySymbol<uint32_t> operator_of;                // name -> operator
  BySymbol<std::vector<uint32_t>> methods_of;   // definition order
  BySymbol<std::vector<uint32_t>> axioms_of;    // definition order
  uint32_t true_seq = 0;  // the empty goal sequence
  bool reductions_bind_task_variables = false;  // Domain::reductions_bind_task_variables
};

// The arrays that grow while a search runs: the problem's task templates with their terms and
// Lisp forms, and the prover's temporary terms. Each search holds its own continuation of the
// compiled domain's arrays (an Overlay), so that the domain is read-only after compilation and
// one domain can be shared by any number of planners.
struct SearchArrays {
  explicit SearchArrays(const CompiledDomain& d) : terms(d.terms), task_templates(d.task_templates), forms(d.forms) {}
  // Drops what the last problem added, keeping the capacity.
  void restore() {
    terms.clear_own();
    task_templates.clear_own();
    forms.clear_own();
  }
  Overlay<Term> terms;
  Overlay<TaskTemplate> task_templates;
  Overlay<FormInfo> forms;  // indexed by evaluator handle (handles only grow, so a problem's are past the domain's)
};

}  // namespace sc::shop::engine
