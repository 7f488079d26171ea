#pragma once
// The meta-CSP vocabulary (thesis Def. 4.1): a meta-constraint looks at the shared fluent
// network, reports one conflict (meta-variable) at a time and offers resolvers (meta-values)
// for it, already ranked by its own value-ordering heuristic. A resolver adds fluents and
// constraints to the network; the search undoes it with a checkpoint rollback.
#include <cstdint>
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
  // What the resolver adds, as a value: two resolvers with equal keys post the same
  // constraints on the same fluents. Only resolvers whose apply() posts a fixed set of
  // constraints, whatever the network's state, may have one (search.hpp's refutation memo
  // relies on it); nullopt = never remembered.
  [[nodiscard]] virtual std::optional<std::vector<int32_t>> key() const { return std::nullopt; }
  // Relaxations of a resolver with a key, each keyed like key(): part i posts only
  // constraints the whole resolver posts as well (or weaker ones), so a network that rejects
  // part i rejects every resolver that has that part, whatever its other parts. The search
  // tries them when the whole is rejected, to learn which part is to blame.
  [[nodiscard]] virtual size_t part_count() const { return 0; }
  [[nodiscard]] virtual std::vector<int32_t> part_key(size_t /*i*/) const { return {}; }
  virtual bool apply_part(network::Network& /*net*/, size_t /*i*/) const { return true; }
  // The fluents the resolver is about (an expansion: its task and precondition fluents). The
  // decisions that created them join the conflict set of a node where it fails
  // (search.hpp's backjumping): without them the resolver would not have been offered.
  [[nodiscard]] virtual std::vector<network::FluentId> subjects() const { return {}; }
};

using Resolvers = std::vector<std::unique_ptr<Resolver>>;

class MetaConstraint {
 public:
  virtual ~MetaConstraint() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  // The first conflict's resolvers, best first; nullopt when this meta-constraint has no
  // conflict. An empty vector is a conflict that cannot be resolved (a dead end).
  virtual std::optional<Resolvers> conflict(network::Network& net) = 0;
  // The search starts again from the root (search.hpp's restarts; the network is rolled back
  // to where the search began). State kept across backtracking is to be forgotten, and a
  // nonzero `tie_seed` asks for a different, seed-determined order among values the
  // heuristic ranks equal (0: the configured order, as in the first run). A nonzero
  // `serial_run` (the k-th serial run) asks for the top-level tasks to be planned one after
  // another (HTN: planning-order links, creation order in the first serial run and a
  // k-determined order after); such a run's "no plan" proves nothing.
  virtual void restart(uint64_t /*tie_seed*/, uint64_t /*serial_run*/) {}
};

}  // namespace sc::chimp::search
