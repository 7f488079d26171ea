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
// is found when the task is created, not after planning every task ordered before it. A
// ready compound task that no task may supply is a dead end when it has no value at all (its
// values are not tried: methods rarely all fail, and trying them at every conflict costs).
//
// Fixed tasks first: a ready task that no unplanned task may still supply (the forward
// check's test) is planned, in every plan below this node, by one of the values it has now
// (its values only get fewer). So the meta-variable may be that task alone: for any plan
// below the node, applying its value of that task first leads to the same network (the
// values only add constraints, and each later value is still offered: its fluents exist
// and, in a sub-network of the plan's, are still active). This is the classic "most
// constrained variable first": without guess-ordering every goal is ready at once and the
// meta-variable offers every ready task's values, so a failing subtree of one goal was
// retried under every choice of arm posture or torso of another; branching on the task
// that has nowhere else to get its values from fails such a subtree once. The rule applies
// only when the best-ranked value belongs to such a task, so the value tried first at every
// node is the one tried without it; the alternatives left out are other tasks' values, which
// the complete argument above shows are not needed. (Taking the fixed task with the
// best-ranked value of its own even when another task's value ranks first cuts more, but on
// the oracle's test_m_rendezvous_meet it found a plan of 2 operators where Java finds 1.)
//
// In every mode, when a ready task has no meta-value at this node, the look-ahead of
// htn_lookahead.hpp asks whether any extension of the network could still plan each
// unplanned task; if one can never be planned the meta-variable is a dead end. The test only
// cuts subtrees without a solution, so the first plan found is the same as without it.
#include <optional>

#include "chimp/heuristics/value_ordering.hpp"
#include "chimp/meta/htn_schema.hpp"
#include "chimp/meta/htn_supply.hpp"
#include "chimp/meta/htn_symmetry.hpp"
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
  bool fixed_task_first = true;  // with the forward check: branch on a task that can gain no value
  // Offer only the first of values that differ in an interchangeable support (htn_symmetry.hpp);
  // never changes the first plan. Off with route planning (it creates fluents of its own).
  bool merge_supports = true;
  // The forward check probes a task that can gain no value when at most this many of its
  // values apply: if each of them starves another task, the node is a dead end (1: only a
  // task with a single value, as before 2026-12-18; 0: no probing).
  size_t probe_limit = 4;
  // Leave out of the values a precondition support that the network already ends too early
  // for the precondition (SupportEnds below): only values that would be rejected go.
  bool drop_ended_supports = true;
};

// Supports that ended too early. A schema's own temporal network (schema_network: the
// relations an expansion posts) implies, for each precondition k, a least value of
// t(end of k) - t(start of the task): 0 for CHIMP's default relation and for Meets, more for a
// precondition that must last through the task. A state fluent whose end the network keeps
// below that, relative to the task's start, cannot support k: posting the expansion would
// make the network inconsistent, so every value holding it would be rejected when tried. In a
// translated domain these are the bulk of the values: an arm's posture is read by several
// preconditions of one operator, every earlier posture fluent of the arm may still be
// "active" by its loose bounds, and the product of them gave a thousand values per task of
// which one applied (race-g8-s1 strict, `ASSUME_BOTHARMS_MANIPULATION_POSE`: 4 582, one
// consistent). Dropping them removes only values that fail: the value tried first at each node
// stays the same, and so does the search's first plan unless a dropped value ranked first
// and the fixed-task rule then narrows the node to a fixed task's values, or a task left with
// no value is now seen stuck (the look-ahead and forward check may cut the node at once, so
// failed-node counts, and with them restarts, can only drop). Both only reorder or cut
// subtrees after a failure; on the oracle and campaign problems measured the plans are the
// same (docs/evaluation/chimp-search-speed.md).
class SupportEnds {
 public:
  SupportEnds(const CompiledDomain& domain, Time horizon);
  // -kInf when the schema implies nothing (or never applies).
  [[nodiscard]] Time least_end_offset(uint32_t schema, size_t k) const {
    return k < least_[schema].size() ? least_[schema][k] : -kInf;
  }

 private:
  std::vector<std::vector<Time>> least_;  // per schema, per precondition
};

class HtnMetaConstraint : public search::MetaConstraint {
 public:
  HtnMetaConstraint(const CompiledDomain& domain, HtnOptions options) : domain_(domain), options_(std::move(options)) {}
  [[nodiscard]] std::string_view name() const override { return "HTN"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;
  // Restarts: values the ordering ranks equal are then ordered by a hash of the seed and the
  // value's key instead of generation order (search.hpp).
  // A serial run (serial_run > 0) first orders the top-level tasks (search.hpp).
  void restart(uint64_t tie_seed, uint64_t serial_run) override {
    tie_seed_ = tie_seed;
    serial_run_ = serial_run;
    last_stuck_.clear();
  }

  // The tasks of the meta-variable (unplanned, all ordering predecessors planned).
  static std::vector<network::FluentId> ready_tasks(const network::Network& net);

 private:
  [[nodiscard]] bool some_task_is_unplannable(network::Network& net, std::span<const network::FluentId> ready) const;
  // Some unplanned task can never be planned in any extension (HtnLookahead).
  [[nodiscard]] bool some_task_is_hopeless(const network::Network& net) const;
  // Some unplanned task none of whose meta-values applies now can gain no new one (TaskSupply).
  // With `probe_forced`, a task left with at most probe_limit such values is probed: when
  // applying each of them starves another task, the node is a dead end.
  // The tasks found unable to gain a value are added to `fixed` (when given).
  [[nodiscard]] bool some_task_is_starved(network::Network& net, bool probe_forced,
                                          std::vector<network::FluentId>* fixed);

  const CompiledDomain& domain_;
  HtnOptions options_;
  std::vector<network::FluentId> last_stuck_;  // ready tasks without meta-values last time
  uint64_t tie_seed_ = 0;                       // 0: ties keep generation order
  uint64_t serial_run_ = 0;                     // k > 0: the k-th serial run, which orders the goals
  std::optional<TaskSupply> supply_;             // built at the first conflict (needs the horizon)
  std::optional<SupportSymmetry> symmetry_;      // likewise, with merge_supports
  [[nodiscard]] const SupportSymmetry* symmetry() const { return symmetry_ ? &*symmetry_ : nullptr; }
  std::optional<SupportEnds> ends_;              // likewise, with drop_ended_supports
  [[nodiscard]] const SupportEnds* support_ends() const { return ends_ ? &*ends_ : nullptr; }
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
