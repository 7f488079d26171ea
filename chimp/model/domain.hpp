#pragma once
// The CHIMP planning domain (thesis Def. 5.6): operators, methods, resources and state
// variables, built from a .ddl file by chimp/model/build_domain.hpp. All names are interned
// in one SymbolTable shared with the problems loaded for this domain.
//
// Schema conventions (operators and methods alike):
// - Variables (`?x`) are numbered per schema in order of first appearance: head, then
//   preconditions, effects, subtasks (each in file order), then variables that occur only
//   in restrictions, VarDifferent or IC. `Schema::variables` holds their names (no '?').
// - Local elements are referred to by ElementRef: the head ("task"), a precondition (Pre),
//   a positive effect (Add) or a subtask (Sub), each by index into its vector.
// - Argument positions (StateVariable, Param filters) are 1-based: position 1 is the first
//   argument of the fluent, as in the repository's convention where 0 names the predicate.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chimp/model/relation.hpp"
#include "chimp/model/symbols.hpp"
#include "support/source.hpp"

namespace sc::chimp {

// An argument of a schema fluent: a schema variable (index into Schema::variables) or a
// constant (SymbolId). Integer arguments may also be integer literals.
struct Term {
  enum class Kind : uint8_t { Variable, Constant, Integer };
  Kind kind = Kind::Constant;
  uint32_t id = 0;    // variable index or SymbolId
  int64_t value = 0;  // Integer only
  [[nodiscard]] bool is_variable() const { return kind == Kind::Variable; }
  friend bool operator==(const Term&, const Term&) = default;
};

// Predicate(args...)(integer args...) in a schema.
struct SchemaFluent {
  SymbolId predicate = 0;
  std::vector<Term> args;
  std::vector<Term> integer_args;  // empty unless the domain uses MaxIntegerArgs
  SourceLoc loc;
};

// A labelled element: (Pre p1 On(?o ?a)), (Add e1 ...), (Sub s1 ...).
struct LocalFluent {
  SymbolId label = 0;
  SchemaFluent fluent;
  SourceLoc loc;
};

struct ElementRef {
  enum class Kind : uint8_t { Task, Precondition, Effect, Subtask };
  Kind kind = Kind::Task;
  uint32_t index = 0;  // 0 for Task
  friend bool operator==(const ElementRef&, const ElementRef&) = default;
};

// (Constraint Rel[lo,hi]...(from,to)); unary relations have to == from.
struct TemporalConstraint {
  Relation relation = Relation::Before;
  std::vector<Bounds> bounds;  // as written; empty = the relation's defaults
  ElementRef from;
  ElementRef to;
  SourceLoc loc;
};

// Values / NotValues: the variable's domain is restricted to (or excludes) constants.
// Type / NotType: the same, with the instances of problem types (resolved per problem).
struct ValueRestriction {
  enum class Kind : uint8_t { Values, NotValues, Type, NotType };
  Kind kind = Kind::Values;
  uint32_t variable = 0;
  std::vector<SymbolId> symbols;  // constants, or type names for Type/NotType
  SourceLoc loc;
  [[nodiscard]] bool negated() const { return kind == Kind::NotValues || kind == Kind::NotType; }
  [[nodiscard]] bool by_type() const { return kind == Kind::Type || kind == Kind::NotType; }
};

// (VarDifferent ?a ?b)
struct VarDifferent {
  uint32_t first = 0;
  uint32_t second = 0;
  SourceLoc loc;
};

// (Ordering s1 s2): s1 must be planned before s2 (planning order only). Indices into
// Schema::subtasks (domain) or Problem::tasks (problem).
struct Ordering {
  uint32_t first = 0;
  uint32_t second = 0;
  SourceLoc loc;
};

// (Param i c): applies only if argument i (1-based) of the fluent is the constant c.
struct ParamFilter {
  uint32_t position = 1;
  SymbolId value = 0;
  SourceLoc loc;
};

using ResourceId = uint32_t;  // index into Domain::resources

// (ResourceUsage r k) or (ResourceUsage (Usage r k) (Param i c)*) on a schema.
struct ResourceUsage {
  ResourceId resource = 0;
  int64_t amount = 0;
  std::vector<ParamFilter> params;  // all must hold for the usage to apply
  SourceLoc loc;
};

// (IC ?x op rhs) or (IC ?x op ?y arith rhs): integer constraint on integer variables.
struct IntegerConstraint {
  Term left;
  std::string relation;            // = != < > <= >=
  std::optional<Term> middle;      // the ?y of the second form
  std::string arithmetic;          // + - * / or a relation; empty in the first form
  Term right;
  SourceLoc loc;
};

// An operator (Def. 5.8) or a method (Def. 5.9).
struct Schema {
  bool is_operator = false;
  int64_t weight = 0;         // see weight_given
  bool weight_given = false;  // false: no number after :operator/:method (weight 0)
  SchemaFluent head;          // head.predicate is the task name
  std::vector<std::string> variables;
  std::vector<LocalFluent> preconditions;
  std::vector<LocalFluent> effects;            // operators only (Add)
  std::vector<uint32_t> negative_effects;      // operators only (Del): precondition indices
  std::vector<LocalFluent> subtasks;           // methods only (Sub)
  std::vector<Ordering> orderings;             // methods only
  std::vector<TemporalConstraint> temporal;
  std::vector<ValueRestriction> restrictions;
  std::vector<VarDifferent> differences;
  std::vector<ResourceUsage> resource_usages;  // only usages of declared resources
  std::vector<IntegerConstraint> integer_constraints;
  SourceLoc loc;

  [[nodiscard]] SymbolId name() const { return head.predicate; }
  // The local fluent an ElementRef names; nullptr for Task.
  [[nodiscard]] const LocalFluent* element(ElementRef ref) const;
  // True if some TemporalConstraint mentions `ref` (then no default relation applies).
  [[nodiscard]] bool has_explicit_constraint(ElementRef ref) const;
};

struct Resource {
  SymbolId name = 0;
  int64_t capacity = 0;
  SourceLoc loc;
};

// (StateVariable P i v1 ... vk): for each value v, the fluents P(...) whose argument i is v
// form one state variable (at most one such fluent holds at any time).
struct StateVariable {
  SymbolId predicate = 0;
  uint32_t position = 1;
  std::vector<SymbolId> values;
  SourceLoc loc;
};

// (FluentResourceUsage (Usage r k) (Fluent P) (Param i c)*): every state fluent P(...)
// matching all filters uses k units of r while it holds.
struct FluentResourceUsage {
  ResourceId resource = 0;
  int64_t amount = 0;
  SymbolId predicate = 0;
  std::vector<ParamFilter> params;
  SourceLoc loc;
};

// A non-fatal finding while building a domain or problem (also printed by load_*).
struct Warning {
  SourceLoc loc;
  std::string message;
};

class Domain {
 public:
  std::shared_ptr<SymbolTable> symbols = std::make_shared<SymbolTable>();
  SymbolId name = 0;
  uint32_t max_args = 0;
  uint32_t max_integer_args = 0;
  // The constant `n` that pads fluents shorter than MaxArgs (the repository's convention,
  // which makes `(StateVariable RobotAt 2 n)` group all RobotAt(?x) fluents).
  SymbolId padding = 0;
  std::vector<SymbolId> predicate_symbols;  // as declared, in file order
  std::vector<Resource> resources;
  std::vector<StateVariable> state_variables;
  std::vector<FluentResourceUsage> fluent_resource_usages;
  std::vector<Schema> operators;  // file order
  std::vector<Schema> methods;    // file order
  std::vector<Warning> warnings;
  SourceLoc loc;

  [[nodiscard]] const std::string& text(SymbolId id) const { return symbols->name(id); }
  [[nodiscard]] bool is_declared_predicate(SymbolId id) const;
  [[nodiscard]] std::optional<ResourceId> find_resource(SymbolId name) const;
  // Indices into operators / methods whose head has this task name, in file order.
  [[nodiscard]] const std::vector<uint32_t>& operators_for(SymbolId task) const;
  [[nodiscard]] const std::vector<uint32_t>& methods_for(SymbolId task) const;
  [[nodiscard]] bool is_operator_name(SymbolId task) const { return !operators_for(task).empty(); }

  // Rebuilds the lookup indices; build_domain calls it, call it again after editing.
  void index();

 private:
  std::vector<bool> declared_;
  std::vector<std::vector<uint32_t>> operators_by_task_;
  std::vector<std::vector<uint32_t>> methods_by_task_;
};

}  // namespace sc::chimp
