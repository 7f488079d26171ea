#pragma once
// Which unplanned tasks can still supply a task: the test behind the HTN forward check.
//
// A task T is planned by one of its schemas, whose preconditions bind state fluents, or (with
// unification) by matching a planned task of its name. Fluents and tasks that do not exist
// yet can only come from expanding an unplanned task U (no other meta-constraint creates
// fluents, except route planning, for which the check is off). If the domain keeps
// everything an expansion creates inside its task (every subtask and effect starts no
// earlier than its task) and every precondition starts no later than its task, then a U
// that the temporal network forces to start after T can never supply T: whatever it creates
// starts after T, too late for a precondition of T and for a task to unify with T (Equals).
//
// With unification an unplanned task of T's own name is a possible supplier as well, whatever
// its expansions create: once it is planned, T may unify with it.
//
// Planning order matters too: a U that becomes ready only after T is planned (T precedes it,
// transitively, in the ordering links, as guess-ordering and method orderings make it)
// expands after T has chosen its meta-value, so it cannot supply T either.
//
// So when no unplanned task that may start (and be expanded) before T can (by the names its expansions can
// ever create, a static closure over the domain) create a fluent of a predicate T's schemas
// read, or a task of T's name, T's meta-values in every extension of the network are among
// today's: the active fluents only lose members (windows shrink, closed fluents stay
// closed), and a value that fails now fails later (the network only tightens). If none of
// today's values applies, the node is a dead end. Without this test the search finds that
// out only when T becomes ready, after planning every task before it in every way.
#include <vector>

#include "chimp/meta/htn_schema.hpp"
#include "chimp/network/network.hpp"

namespace sc::chimp::meta {

class TaskSupply {
 public:
  TaskSupply(const CompiledDomain& domain, bool unification, Time horizon);

  // The domain meets the conditions above (checked per schema on its own temporal network).
  [[nodiscard]] bool sound() const { return sound_; }

  // True if some unplanned task other than `task` may be expanded and start before it and
  // can create a fluent or task that `task` may read or unify with.
  [[nodiscard]] bool may_gain_support(const network::Network& net, network::FluentId task,
                                      std::span<const network::FluentId> unplanned) const;

 private:
  [[nodiscard]] bool supplies(SymbolId producer, SymbolId consumer) const;

  bool sound_ = true;
  // Per task name: the predicates and task names its expansions can ever create (sorted).
  std::vector<std::vector<SymbolId>> creates_;
  // Per task name: the predicates its schemas read, plus its own name with unification.
  std::vector<std::vector<SymbolId>> reads_;
};

}  // namespace sc::chimp::meta
