#pragma once
// The meta-CSP vocabulary (thesis Def. 4.1): a meta-constraint looks at the shared fluent
// network, reports one conflict (meta-variable) at a time and offers resolvers (meta-values)
// for it, already ranked by its own value-ordering heuristic. A resolver adds fluents and
// constraints to the network; the search undoes it with a checkpoint rollback.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "chimp/network/network.hpp"

namespace sc::chimp::search {

class Resolver {
 public:
  virtual ~Resolver() = default;
  // Adds the resolver's fluents and constraints; false when the network became inconsistent
  // (the caller rolls back in both cases when the branch is abandoned).
  virtual bool apply(network::Network& net) const = 0;
  // One line for search traces (MetaSearch::trace_to).
  [[nodiscard]] virtual std::string describe(const network::Network& /*net*/) const { return {}; }
};

using Resolvers = std::vector<std::unique_ptr<Resolver>>;

class MetaConstraint {
 public:
  virtual ~MetaConstraint() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // The first conflict's resolvers, best first; nullopt when this meta-constraint has no
  // conflict. An empty vector is a conflict that cannot be resolved (a dead end).
  virtual std::optional<Resolvers> conflict(network::Network& net) = 0;
};

}  // namespace sc::chimp::search
