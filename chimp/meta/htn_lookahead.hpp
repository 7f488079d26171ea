#pragma once
// Look-ahead for ready tasks that have no HTN meta-value now (no schema finds supporting
// fluents, no unification). Such a task is not a dead end by itself: a later expansion of
// another task may add the fluent it waits for (the tasks of one goal may interleave with
// another's). But when no extension of the network can ever give it a meta-value, every
// search below this node fails, and without this test the search learns that only after
// planning every other task in every way (thesis §5.3 has no such test).
//
// The test is a delete-relaxed reachability over the hierarchy, an over-approximation of
// every fluent and task any extension can create:
//   - Every unplanned task is expanded by each of its schemas whose head fits its current
//     argument domains and whose preconditions each find some support: an existing state
//     fluent (for an existing task: one active in its window, as the HTN meta-values use;
//     for a future task: any existing one) or a fluent found reachable so far. Variable
//     domains are narrowed by the head and by the union of the supports' domains.
//   - Operators contribute their effects (with the narrowed domains), methods their
//     subtasks, which are expanded the same way; this is repeated until no new fluent is
//     found (least fixpoint, so nothing is supported only by itself).
// Time is ignored and domains are unions, so everything a real extension can create is
// covered; windows only shrink and domains only narrow below this node, so what is
// unsupported here stays unsupported. A ready task is hopeless when its own expansion
// never fires in that fixpoint and (with unification) no other task of its name with
// overlapping arguments exists or is reachable.
#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include "chimp/meta/htn_schema.hpp"
#include "chimp/network/network.hpp"

namespace sc::chimp::meta {

class HtnLookahead {
 public:
  // `planned_elsewhere`: task names another meta-constraint may plan (route planning).
  HtnLookahead(const network::Network& net, const CompiledDomain& domain, bool unification,
               std::span<const SymbolId> planned_elsewhere);

  // False if the unplanned task can never be planned in any extension of the network.
  [[nodiscard]] bool may_be_planned(network::FluentId task) const;

 private:
  // A symbol set in increasing order; nullopt = any symbol.
  using Values = std::optional<std::vector<SymbolId>>;
  struct Pattern {
    SymbolId predicate;
    std::vector<Values> args;
    auto operator<=>(const Pattern&) const = default;
  };

  void run_fixpoint();
  // Expands a task pattern; `root` is the existing task it stands for (kNoFluent if future).
  // Returns whether some schema fired.
  bool expand(const Pattern& task, network::FluentId root);
  bool supported(const CompiledSchema& schema, const CompiledElement& pre, std::vector<Values>& vars,
                 network::FluentId root) const;
  [[nodiscard]] Values values_of(VarId var) const;
  [[nodiscard]] Pattern pattern_of(network::FluentId fluent) const;

  const network::Network& net_;
  const CompiledDomain& domain_;
  bool unification_;
  std::vector<SymbolId> planned_elsewhere_;
  std::set<Pattern> atoms_;                  // reachable state fluents
  std::map<SymbolId, std::vector<const Pattern*>> atoms_by_predicate_;
  std::set<Pattern> future_tasks_;           // subtasks some expansion may create
  std::set<Pattern> expanded_;               // per round: future task patterns done
  std::vector<Pattern> pending_;             // future task patterns still to expand
  // Existing state fluents by predicate, with their current argument domains.
  std::map<SymbolId, std::vector<std::pair<network::FluentId, Pattern>>> state_by_predicate_;
  std::set<network::FluentId> fired_;        // existing tasks some schema of which fired
  bool added_ = false;
  bool gave_up_ = false;                     // too large to analyse: assume anything may happen
};

}  // namespace sc::chimp::meta
