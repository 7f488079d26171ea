#pragma once
// DWR route planning (thesis §6.1.2): an unplanned `navigate(robot from to)` task whose
// ordering predecessors are planned is expanded with a shortest path over the ground
// `connected(a b)` state fluents into a chain of `!move(robot a b)` subtasks, each Before the
// next; the last one inherits the navigate task's ordering successors. Paths count hops;
// among equally short paths the one found first in fluent creation order wins, so the
// expansion is deterministic. No path: no meta-value.
#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class RoutePlanningMetaConstraint : public search::MetaConstraint {
 public:
  RoutePlanningMetaConstraint(SymbolId navigate, SymbolId connected, SymbolId move)
      : navigate_(navigate), connected_(connected), move_(move) {}
  [[nodiscard]] std::string_view name() const override { return "RoutePlanning"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;

  // Shortest hop path from `from` to `to` over ground connected fluents; nullopt if none.
  static std::optional<std::vector<std::pair<SymbolId, SymbolId>>> route(const network::Network& net,
                                                                         SymbolId connected, SymbolId from,
                                                                         SymbolId to);

 private:
  SymbolId navigate_;
  SymbolId connected_;
  SymbolId move_;
};

}  // namespace sc::chimp::meta
