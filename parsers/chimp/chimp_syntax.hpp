#pragma once
// Source-located syntax of CHIMP domain (.ddl) and problem (.pdl) files, exactly as written:
// names are not resolved and nothing is checked beyond the grammar. chimp/model turns this
// into the planning model. Every element carries the SourceLoc of its first character
// (the opening parenthesis for list elements).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc::parsers::chimp {

// A name, keyword argument or label: On, !move_base, p1, task, INF-free constant.
struct Name {
  std::string text;
  SourceLoc loc;
};

struct Number {
  int64_t value = 0;
  SourceLoc loc;
};

// An argument: a variable (?x, text without the '?'), a constant name or an integer.
struct Term {
  enum class Kind : uint8_t { Variable, Constant, Integer };
  Kind kind = Kind::Constant;
  std::string text;
  int64_t value = 0;
  SourceLoc loc;
};

// Predicate(args...) with an optional integer argument list: P(?a b)(?i 3).
struct Atom {
  Name predicate;
  std::vector<Term> args;
  std::optional<std::vector<Term>> integer_args;
  SourceLoc loc;
};

struct Bound {
  int64_t value = 0;
  bool infinite = false;  // INF
  SourceLoc loc;
};

struct BoundPair {
  Bound lo;
  Bound hi;
  SourceLoc loc;
};

// (Constraint Name[lo,hi]...(a) | (a,b))
struct Constraint {
  Name relation;
  std::vector<BoundPair> bounds;
  std::vector<Name> args;  // one or two labels ("task" for the head)
  SourceLoc loc;
};

// (Pre id atom), (Add id atom), (Sub id atom); problem (Fluent id atom), (Task id atom).
struct Labeled {
  Name label;
  Atom atom;
  SourceLoc loc;
};

struct Del {
  Name label;
  SourceLoc loc;
};

struct Ordering {
  Name first;
  Name second;
  SourceLoc loc;
};

// (Values ?v c...), (NotValues ...), (Type ?v T...), (NotType ...)
struct Restriction {
  enum class Kind : uint8_t { Values, NotValues, Type, NotType };
  Kind kind = Kind::Values;
  Term variable;
  std::vector<Name> symbols;
  SourceLoc loc;
};

struct VarDifferent {
  Term first;
  Term second;
  SourceLoc loc;
};

struct Param {
  Number position;
  Name value;
  SourceLoc loc;
};

// (ResourceUsage r k) or (ResourceUsage (Usage r k) (Param i c)*)
struct ResourceUsage {
  Name resource;
  Number amount;
  std::vector<Param> params;
  SourceLoc loc;
};

// (FluentResourceUsage (Usage r k) (Fluent P) (Param i c)*)
struct FluentResourceUsage {
  Name resource;
  Number amount;
  Name predicate;
  std::vector<Param> params;
  SourceLoc loc;
};

// (IC ?x op rhs) or (IC ?x op ?y arith rhs)
struct IntegerConstraint {
  Term left;
  std::string relation;
  std::optional<Term> middle;
  std::string arithmetic;
  Term right;
  SourceLoc loc;
};

struct Head {
  Atom atom;
  SourceLoc loc;
};

// (:operator [w] ...) or (:method [w] ...). Elements are grouped by kind, each group in
// file order. `heads` holds every Head element so that a missing or repeated Head can be
// reported by the model with a location.
struct Schema {
  bool is_operator = false;
  std::optional<Number> weight;
  std::vector<Head> heads;
  std::vector<Labeled> preconditions;
  std::vector<Labeled> effects;
  std::vector<Del> deletions;
  std::vector<Labeled> subtasks;
  std::vector<Ordering> orderings;
  std::vector<Constraint> constraints;
  std::vector<Restriction> restrictions;
  std::vector<VarDifferent> differences;
  std::vector<ResourceUsage> resource_usages;
  std::vector<IntegerConstraint> integer_constraints;
  SourceLoc loc;
};

struct Resource {
  Name name;
  Number capacity;
  SourceLoc loc;
};

struct StateVariable {
  Name predicate;
  Number position;
  std::vector<Name> values;
  SourceLoc loc;
};

// Single-valued declarations keep every occurrence so the model can report repeats.
struct DomainFile {
  uint32_t file = 0;
  std::vector<Name> names;          // (HybridHTNDomain N)
  std::vector<Number> max_args;     // (MaxArgs k)
  std::vector<Number> max_integer_args;
  std::vector<Name> predicate_symbols;  // all (PredicateSymbols ...) lists concatenated
  std::vector<Resource> resources;
  std::vector<StateVariable> state_variables;
  std::vector<FluentResourceUsage> fluent_resource_usages;
  std::vector<Schema> schemas;  // operators and methods in file order
  SourceLoc loc;
};

struct Instances {
  Name type;
  std::vector<Name> objects;
  SourceLoc loc;
};

struct ProblemFile {
  uint32_t file = 0;
  std::vector<Name> argument_symbols;
  std::vector<Instances> instances;
  std::vector<Labeled> fluents;
  std::vector<Labeled> tasks;
  std::vector<Constraint> constraints;
  std::vector<Ordering> orderings;
  SourceLoc loc;  // the (Problem form
};

// Parse a file registered with SourceManager::global(); throw sc::Error
// "expected X but found Y" at the offending position.
[[nodiscard]] DomainFile parse_domain(uint32_t file);
[[nodiscard]] ProblemFile parse_problem(uint32_t file);

}  // namespace sc::parsers::chimp
