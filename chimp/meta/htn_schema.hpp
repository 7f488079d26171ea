#pragma once
// Operators and methods compiled for one problem: variable restrictions resolved to symbol
// lists (Type/NotType through the problem's Instances), temporal constraints resolved to
// TemporalRelations and sorted by what they connect, so that generating and applying HTN
// meta-values does no name lookup and no validation.
#include <optional>
#include <vector>

#include "chimp/model/problem.hpp"
#include "chimp/temporal/allen.hpp"

namespace sc::chimp::meta {

// A temporal constraint between the task and one local element, or between two elements.
struct LocalRelation {
  TemporalRelation relation;
  ElementRef from;
  ElementRef to;
};

struct CompiledElement {
  SymbolId predicate = 0;
  std::vector<Term> args;
  bool deleted = false;                 // preconditions of operators: (Del id)
  bool has_explicit = false;            // some constraint links it to the task
  bool primitive = false;               // subtasks: names an operator
};

struct VariableRestriction {
  std::optional<std::vector<SymbolId>> allowed;  // sorted; nullopt = unrestricted
  std::vector<SymbolId> excluded;                // sorted
};

struct CompiledSchema {
  const Schema* source = nullptr;
  bool is_operator = false;
  int32_t index = 0;  // into Domain::operators or Domain::methods
  int64_t weight = 0;
  SymbolId task = 0;
  std::vector<Term> head;
  std::vector<VariableRestriction> variables;
  std::vector<CompiledElement> preconditions;
  std::vector<CompiledElement> outputs;  // effects (operators) or subtasks (methods)
  std::vector<LocalRelation> relations;  // every explicit temporal constraint
  std::vector<std::pair<uint32_t, uint32_t>> orderings;
  std::vector<std::pair<uint32_t, uint32_t>> differences;
  std::vector<ResourceUsage> usages;
};

struct CompiledDomain {
  const Domain* domain = nullptr;
  std::vector<CompiledSchema> schemas;                   // operators first, then methods
  std::vector<std::vector<uint32_t>> schemas_by_task;    // SymbolId -> schema indices
  // The symbols any variable may take: the problem's arguments plus the domain's constants.
  std::vector<SymbolId> universe;
  // SymbolId -> true when every schema of that task reads only predicates that no operator
  // adds. Such a task's applications can never gain a new supporting fluent, and the network
  // only tightens, so an application that fails now fails in every extension of the network.
  std::vector<bool> static_preconditions_by_task;

  // SymbolId -> the duration bounds every schema of that task implies (the loosest of their
  // own Duration constraints), when tighter than [0, INF]. Posted on a task as soon as it is
  // created, so that windows shrink before the task is planned.
  std::vector<std::optional<TemporalRelation>> implied_duration_by_task;

  [[nodiscard]] bool has_static_preconditions(SymbolId task) const {
    return task < static_preconditions_by_task.size() && static_preconditions_by_task[task];
  }

  [[nodiscard]] std::span<const uint32_t> schemas_for(SymbolId task) const {
    if (task >= schemas_by_task.size()) return {};
    return schemas_by_task[task];
  }
};

// A schema on a temporal network of its own: one interval for the task, each precondition
// and each output, with the default relations of docs/chimp-model.md §2 and the schema's
// explicit relations, as an expansion posts them. `consistent` is false when they contradict
// each other (the schema never applies).
struct SchemaNetwork {
  Stn stn;
  Interval task;
  std::vector<Interval> preconditions;
  std::vector<Interval> outputs;
  bool consistent = true;
};
[[nodiscard]] SchemaNetwork schema_network(const CompiledSchema& schema, Time horizon);

// Throws sc::Error (at the constraint) for bounds the relation does not accept.
CompiledDomain compile_domain(const Domain& domain, const Problem& problem);

}  // namespace sc::chimp::meta
