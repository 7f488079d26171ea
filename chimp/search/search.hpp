#pragma once
// Meta-CSP backtracking (thesis Alg. 4.1 with its correction: when a recursive call fails,
// the remaining meta-values are still tried). Each step asks the meta-constraints, in their
// configured order, for a conflict; the first one found is branched on. A branch is undone
// by rolling the network back to the checkpoint taken before the resolver was applied.
//
// Refutation memo (nogoods of single meta-values): a meta-value that the network rejects at
// a node (apply() fails or propagation finds the network inconsistent) is rejected at every
// node below it too, so it is not tried again there. That holds because
//   - a node below holds every fluent and constraint of the node above (the search only
//     adds; rollbacks below never go back past the node's own checkpoint),
//   - a resolver with a key posts the same constraints whatever the network (key() contract),
//   - both propagations are monotone: the STN is exact, and the symbolic network's fixpoint
//     (arc consistency for =, value removal for !=) only loses values when constraints are
//     added, so a domain wiped out above is wiped out below.
// When a resolver is rejected, its parts (Resolver::part_count: for an HTN expansion, the task
// with one precondition fluent at a time) are tried alone; a rejected part is remembered as
// well, and rejects below every resolver that has it: a method whose task cannot lie within
// one robot position is not retried with each new combination of arm postures.
// Only meta-values that would have failed at once are skipped, so the tree of consistent
// nodes, its order and the first plan found are the same as without the memo; what drops is
// the meta-values tried (and their propagations). The memo entries of a node are forgotten
// when it returns. This is what the CHIMP search repeats most without guess-ordering: a task
// that waits for a supporter offers its refuted meta-values again at every node below.
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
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
  uint64_t refuted_skipped = 0;  // resolvers not tried: rejected already at an ancestor
  uint64_t refutations_learned = 0;  // keys of rejected resolvers and parts remembered
  std::vector<uint64_t> conflicts_per_constraint;  // parallel to the meta-constraint list
};

class MetaSearch {
 public:
  // `remember_refutations`: the refutation memo above (off only to measure what it saves).
  MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits,
             bool remember_refutations = true);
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
  // True if the resolver was rejected at a node on the current path; `key` gets its key.
  bool refuted_above(const Resolver& resolver, std::optional<std::vector<int32_t>>& key) const;
  // Remembers the rejected resolver and those of its parts the network rejects too, adding
  // their keys to `learned` (the node's, forgotten when it returns).
  void learn_refutation(network::Network& net, const Resolver& resolver, std::vector<int32_t> key,
                        std::vector<std::vector<int32_t>>& learned);

  std::vector<std::unique_ptr<MetaConstraint>> constraints_;
  LimitGuard guard_;
  SearchStats stats_;
  bool remember_refutations_;
  // Keys of the resolvers rejected at the nodes on the current path, with how many of those
  // nodes rejected each.
  std::map<std::vector<int32_t>, uint32_t> refuted_;
  size_t depth_ = 0;
  std::FILE* trace_ = nullptr;
};

}  // namespace sc::chimp::search
