#pragma once
// HDDL 1.0 (the IPC 2020 hierarchical track's language) as syntax: names keep the spelling
// they were written in and every element its location. The reader has checked the shape of
// every construct; names are resolved (declared types, predicates, tasks) here too, so later
// stages can rely on them. Comparisons of names are case-insensitive, as in PDDL.
#include <optional>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc::parsers::hddl {

struct Name {
  std::string text;  // as written
  SourceLoc loc;
  [[nodiscard]] bool is_variable() const { return !text.empty() && text[0] == '?'; }
};

// A name and its type (the type is "object" when the typed list gives none).
struct Typed {
  Name name;
  Name type;
};

// Precondition and goal formulas.
struct Formula {
  enum class Kind { True, Atom, Equal, And, Or, Not, Imply, Forall, Exists };
  Kind kind = Kind::True;
  Name predicate;                // Atom
  std::vector<Name> args;        // Atom, Equal (two terms)
  std::vector<Typed> variables;  // Forall, Exists
  std::vector<Formula> children; // And/Or (any number), Not (1), Imply (2), Forall/Exists (1)
  SourceLoc loc;
};

// Action effects: literals, conjunctions, universally quantified and conditional effects.
struct Effect {
  enum Kind { Add, Delete, And, Forall, When };
  Kind kind = And;
  Name predicate;                // Add, Delete
  std::vector<Name> args;        // Add, Delete
  std::vector<Typed> variables;  // Forall
  Formula condition;             // When
  std::vector<Effect> children;  // And (any number), Forall / When (1)
  SourceLoc loc;
};

// A task occurrence: (id (name args)) or (name args) in a task network.
struct TaskCall {
  Name id;  // empty text when the network gives none
  Name name;
  std::vector<Name> args;
  SourceLoc loc;
};

struct TypeDecl {
  Name name;
  Name parent;  // "object" for top-level types
};

struct Signature {  // predicates and abstract tasks
  Name name;
  std::vector<Typed> parameters;
  SourceLoc loc;
};

struct Method {
  Name name;
  std::vector<Typed> parameters;
  TaskCall task;
  Formula precondition;
  // The subtasks in their one total order: :ordered-subtasks as written, :subtasks sorted by
  // :ordering (the reader rejects orderings that leave two subtasks unordered or form a cycle).
  std::vector<TaskCall> subtasks;
  SourceLoc loc;
};

struct Action {
  Name name;
  std::vector<Typed> parameters;
  Formula precondition;
  Effect effect;
  SourceLoc loc;
};

struct Domain {
  Name name;
  std::vector<Name> requirements;
  std::vector<TypeDecl> types;     // declaration order
  std::vector<Typed> constants;
  std::vector<Signature> predicates;
  std::vector<Signature> tasks;
  std::vector<Method> methods;     // declaration order
  std::vector<Action> actions;
  SourceLoc loc;
};

struct Problem {
  Name name;
  Name domain;
  std::vector<Typed> objects;
  std::vector<Typed> htn_parameters;  // variables of the initial task network
  std::vector<TaskCall> htn;          // in their total order
  bool has_htn = false;
  std::vector<Formula> init;          // ground atoms
  std::optional<Formula> goal;
  SourceLoc loc;
};

}  // namespace sc::parsers::hddl
