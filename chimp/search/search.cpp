#include "chimp/search/search.hpp"

#include <fmt/format.h>

namespace sc::chimp::search {

MetaSearch::MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits)
    : constraints_(std::move(constraints)), guard_(limits) {
  stats_.conflicts_per_constraint.assign(constraints_.size(), 0);
}

bool MetaSearch::solve(network::Network& net) {
  if (!net.consistent()) return false;
  // Propagation and the meta-constraints' loops check the limits too: a single node can
  // propagate a whole network or weigh thousands of candidates.
  net.set_poll([this] { guard_.poll(); });
  struct Unpoll {
    network::Network& net;
    ~Unpoll() { net.set_poll(nullptr); }
  } unpoll{net};
  return backtrack(net);
}

bool MetaSearch::backtrack(network::Network& net) {
  guard_.check();
  for (size_t i = 0; i < constraints_.size(); ++i) {
    guard_.poll();  // finding a conflict can take as long as a propagation
    std::optional<Resolvers> resolvers = constraints_[i]->conflict(net);
    if (!resolvers) continue;
    ++stats_.meta_variables;
    ++stats_.conflicts_per_constraint[i];
    if (resolvers->empty()) ++stats_.dead_ends;
    size_t index = 0;
    for (const auto& resolver : *resolvers) {
      ++stats_.meta_values;
      if (trace_ != nullptr) {
        fmt::print(trace_, "{:>4} {} {}/{} {}\n", depth_, constraints_[i]->name(), ++index, resolvers->size(),
                   resolver->describe(net));
      }
      guard_.poll();  // a node can try many resolvers, each propagating the whole network
      network::Checkpoint mark = net.checkpoint();
      if (resolver->apply(net) && net.consistent()) {
        ++depth_;
        bool found = backtrack(net);
        --depth_;
        if (found) return true;
        ++stats_.backtracks;
      } else {
        ++stats_.inconsistent;
      }
      net.rollback(mark);
      guard_.poll();  // a failed subtree may unwind many levels before the next poll
    }
    return false;
  }
  return true;  // no meta-constraint reports a conflict: the network is a plan
}

}  // namespace sc::chimp::search
