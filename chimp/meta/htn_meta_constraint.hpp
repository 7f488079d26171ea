#pragma once
// HTN decomposition meta-constraint (thesis Def. 5.10, Alg. 5.1). Its single meta-variable
// holds every unplanned task whose ordering predecessors are all planned; its meta-values,
// over all of those tasks, are
//   - applications of an operator or method whose head matches the task, one per combination
//     of active state fluents supporting its preconditions (active: may start before the task's
//     latest start and may still hold at its earliest start; a deleted precondition must not
//     be closed already), dropping combinations whose variable domains become empty;
//   - with unification on, a `matches` with an already planned task of the same name, the same
//     argument domains and compatible time bounds.
// They are ranked by the configured value ordering (stable: task creation order, then
// unifications, then schemas in file order, then precondition fluents in creation order).
//
// Without unification every task must end up planned by one of its own schemas, and the
// network only tightens, so the meta-variable is reported as a dead end (no values) when some
// unplanned task, ready or not, can never be planned: none of its schemas' task constraints
// fits its window, or it reads only static predicates (no operator adds them, so its
// applications only ever shrink) and none of its applications is consistent. Such a ready
// task keeps only the applications after which no task is in that state. This is what the
// original lacks: it would go on planning every other goal before noticing.
//
// In every mode, an unplanned primitive task (ready or not) which no unplanned task that may
// be expanded and start before it can supply (htn_supply.hpp) has no meta-values but
// today's: if none of them applies the node is a dead end; if exactly one does, every plan
// below uses it, so the node is a dead end too when applying it starves another task. That
// is found when the task is created, not after planning every task ordered before it.
//
// In every mode, when a ready task has no meta-value at this node, the look-ahead of
// htn_lookahead.hpp asks whether any extension of the network could still plan each
// unplanned task; if one can never be planned the meta-variable is a dead end. The test only
// cuts subtrees without a solution, so the first plan found is the same as without it.
#include <optional>

#include "chimp/heuristics/value_ordering.hpp"
#include "chimp/meta/htn_schema.hpp"
#include "chimp/meta/htn_supply.hpp"
#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

struct HtnOptions {
  bool unification = false;
  heuristics::ValueOrdering ordering;
  // Task names another meta-constraint may plan (route planning's navigate); the
  // look-ahead never declares such a task hopeless.
  std::vector<SymbolId> planned_elsewhere;
  bool lookahead = true;
  bool forward_check = true;  // htn_supply.hpp
};

class HtnMetaConstraint : public search::MetaConstraint {
 public:
  HtnMetaConstraint(const CompiledDomain& domain, HtnOptions options) : domain_(domain), options_(std::move(options)) {}
  [[nodiscard]] std::string_view name() const override { return "HTN"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;

  // The tasks of the meta-variable (unplanned, all ordering predecessors planned).
  static std::vector<network::FluentId> ready_tasks(const network::Network& net);

 private:
  [[nodiscard]] bool some_task_is_unplannable(network::Network& net, std::span<const network::FluentId> ready) const;
  // Some unplanned task can never be planned in any extension (HtnLookahead).
  [[nodiscard]] bool some_task_is_hopeless(const network::Network& net) const;
  // Some unplanned task none of whose meta-values applies now can gain no new one (TaskSupply).
  // With `probe_forced`, a task left with exactly one such value is probed: applying it must
  // not starve another task.
  [[nodiscard]] bool some_task_is_starved(network::Network& net, bool probe_forced);

  const CompiledDomain& domain_;
  HtnOptions options_;
  std::vector<network::FluentId> last_stuck_;  // ready tasks without meta-values last time
  std::optional<TaskSupply> supply_;             // built at the first conflict (needs the horizon)
};

// Applies schema `schema` to `task` with the given precondition fluents (one per
// precondition, in order): bindings, links, new fluents, constraints, usages.
bool expand_task(network::Network& net, const CompiledDomain& domain, const CompiledSchema& schema,
                 network::FluentId task, std::span<const network::FluentId> preconditions);

// The part of expand_task that concerns only the task and precondition `only` (only the task
// when `only` is past the last precondition): a relaxation of it (htn_expansion.cpp).
bool expand_task_part(network::Network& net, const CompiledDomain& domain, const CompiledSchema& schema,
                      network::FluentId task, std::span<const network::FluentId> preconditions, size_t only);

// Posts on a newly created task what every one of its schemas implies (its duration bounds);
// false if that is inconsistent.
bool constrain_new_task(network::Network& net, const CompiledDomain& domain, network::FluentId task);

// Unifies `task` with the planned task `target` (matches: equal intervals and arguments).
bool unify_task(network::Network& net, network::FluentId task, network::FluentId target);

}  // namespace sc::chimp::meta
