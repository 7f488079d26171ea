#pragma once
// The causal dependencies of a totally ordered plan, from a trace of its replay (what each
// step's precondition proof looked up in the state, what it deleted and added; shop/causal
// records it with the SHOP engine). The order keeps, for every atom some step changes:
//   - all steps that change it (add, delete, protect, unprotect) in plan order;
//   - every step that looked it up (a lookup pattern matches the atom) after the last change
//     before it and before the first change after it.
// This covers producer -> consumer, consumer -> later deleter, deleter -> later re-adder and
// effects on the same atom, for positive and negated lookups and for failed proof branches.
// So in every linearisation each lookup sees the same atoms as in the plan, the proof finds
// the same first satisfier, and the step has the same effects: the linearisation replays.
// (docs/postpass.md gives the argument and its limits.)
//
// Bookkeeping predicates (e.g. the step counter CNT whose value only makes fresh names) are
// left out, so that they do not chain every step. One exception keeps replay exact: a step
// that creates a fresh symbol which a plan action names as an argument keeps its place among
// all steps that change a bookkeeping predicate it changes (its counter value, hence the
// name, stays the same).
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "plan/partial_order.hpp"

namespace sc::plan {

struct TracedAtom {
  std::string predicate;  // printed, e.g. "HASAREA"
  std::vector<std::string> args;
};

struct TracedPattern {
  std::string predicate;
  std::vector<std::optional<std::string>> args;  // nullopt: any value
  bool any_arity = false;                        // the whole predicate (a helper's state query)
};

struct TracedStep {
  std::vector<std::string> action_args;  // the plan action's arguments, printed
  std::vector<TracedPattern> reads;
  std::vector<TracedAtom> changes;  // deleted, added, protected or unprotected atoms
};

struct CausalTrace {
  std::vector<TracedAtom> initial;  // the problem's initial state
  std::vector<TracedStep> steps;
};

struct CausalOrder {
  Edges edges;                   // transitive reduction, i < j
  std::vector<int> pinned;       // steps kept in place among the bookkeeping changes
  size_t dependencies = 0;       // causal edges found before the reduction
  // Per reduced edge, one reason: the atom that orders it, printed "(P a b)", or
  // "counter" for a pinned step's place among the bookkeeping changes.
  std::vector<std::string> reasons;
};

// `bookkeeping`: predicate names as printed (upper-case for SHOP).
CausalOrder causal_order(const CausalTrace& trace, const std::set<std::string>& bookkeeping);

}  // namespace sc::plan
