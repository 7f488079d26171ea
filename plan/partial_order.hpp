#pragma once
// Partial orders over the actions of a totally ordered plan: every edge (i, j) has i < j,
// so index order is a topological order. Used by the post-passes and by their checks.
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan {

using Edges = std::vector<std::pair<int, int>>;

// Transitive closure as one bit row per action.
class Reachability {
 public:
  // Throws std::invalid_argument when an edge does not run forward (i < j < n).
  Reachability(size_t n, const Edges& edges);
  // Does i come before j in every linearisation (i != j)?
  [[nodiscard]] bool before(int i, int j) const {
    return ((rows_[static_cast<size_t>(i) * words_ + (static_cast<size_t>(j) >> 6)] >> (j & 63)) & 1U) != 0;
  }
  [[nodiscard]] size_t size() const { return n_; }

 private:
  size_t n_, words_;
  std::vector<uint64_t> rows_;
};

// The fewest edges with the same closure, sorted.
Edges transitive_reduction(size_t n, const Edges& edges);
// Edges of `of` (any edge set) that `order` does not imply.
size_t count_not_implied(const Edges& of, const Reachability& order);
// A linearisation drawn by choosing uniformly among the ready actions at each position.
std::vector<int> random_linearisation(size_t n, const Edges& edges, std::mt19937_64& rng);
// Calls visit(order) for every linearisation, stopping early when it returns false.
// Returns the number visited. Exponential: for small plans (tests, checks up to ~10 actions).
size_t for_each_linearisation(size_t n, const Edges& edges, const std::function<bool(const std::vector<int>&)>& visit);

}  // namespace sc::plan
