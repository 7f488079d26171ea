#pragma once
// Meta-CSP backtracking (thesis Alg. 4.1 with its correction: when a recursive call fails,
// the remaining meta-values are still tried). Each step asks the meta-constraints, in their
// configured order, for a conflict; the first one found is branched on. A branch is undone
// by rolling the network back to the checkpoint taken before the resolver was applied.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "chimp/search/meta_constraint.hpp"
#include "support/limits.hpp"

namespace sc::chimp::search {

struct SearchStats {
  uint64_t meta_variables = 0;  // conflicts branched on
  uint64_t meta_values = 0;     // resolvers tried
  uint64_t dead_ends = 0;       // conflicts without any resolver
  uint64_t inconsistent = 0;    // resolvers rejected by propagation
  uint64_t backtracks = 0;      // resolvers retracted after a failed subtree
  std::vector<uint64_t> conflicts_per_constraint;  // parallel to the meta-constraint list
};

class MetaSearch {
 public:
  MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits);
  // Searches from the network's current state. On success the network holds the solution
  // (no rollback), so it can be extended and solved again (online task insertion).
  // Throws LimitReached when a limit is hit.
  bool solve(network::Network& net);
  [[nodiscard]] const SearchStats& stats() const { return stats_; }
  // Writes one line per meta-value tried (search depth, meta-constraint, rank, what it does).
  void trace_to(std::FILE* out) { trace_ = out; }
  [[nodiscard]] const std::vector<std::unique_ptr<MetaConstraint>>& constraints() const { return constraints_; }
  [[nodiscard]] const LimitGuard& guard() const { return guard_; }

 private:
  bool backtrack(network::Network& net);

  std::vector<std::unique_ptr<MetaConstraint>> constraints_;
  LimitGuard guard_;
  SearchStats stats_;
  size_t depth_ = 0;
  std::FILE* trace_ = nullptr;
};

}  // namespace sc::chimp::search
