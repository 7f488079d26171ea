#include "chimp/search/search.hpp"

#include <fmt/format.h>

namespace sc::chimp::search {

MetaSearch::MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits,
                       bool remember_refutations)
    : constraints_(std::move(constraints)), guard_(limits), remember_refutations_(remember_refutations) {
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

bool MetaSearch::refuted_above(const Resolver& resolver, std::optional<std::vector<int32_t>>& key) const {
  key.reset();
  if (!remember_refutations_) return false;
  key = resolver.key();
  if (!key) return false;
  if (refuted_.contains(*key)) return true;
  for (size_t i = 0; i < resolver.part_count(); ++i) {
    if (refuted_.contains(resolver.part_key(i))) return true;
  }
  return false;
}

void MetaSearch::learn_refutation(network::Network& net, const Resolver& resolver, std::vector<int32_t> key,
                                  std::vector<std::vector<int32_t>>& learned) {
  auto remember = [&](std::vector<int32_t> k) {
    if (refuted_[k]++ == 0) ++stats_.refutations_learned;
    learned.push_back(std::move(k));
  };
  remember(std::move(key));
  for (size_t i = 0; i < resolver.part_count(); ++i) {
    guard_.poll();
    network::Checkpoint mark = net.checkpoint();
    bool rejected = !(resolver.apply_part(net, i) && net.consistent());
    net.rollback(mark);
    if (rejected) remember(resolver.part_key(i));
  }
}

bool MetaSearch::backtrack(network::Network& net) {
  guard_.check();
  // The resolvers this node rejects, forgotten when it returns (also by a limit's exception).
  struct Learned {
    std::map<std::vector<int32_t>, uint32_t>& memo;
    std::vector<std::vector<int32_t>> keys;
    ~Learned() {
      for (const auto& k : keys) {
        auto it = memo.find(k);
        if (--it->second == 0) memo.erase(it);
      }
    }
  } learned{refuted_, {}};
  for (size_t i = 0; i < constraints_.size(); ++i) {
    guard_.poll();  // finding a conflict can take as long as a propagation
    std::optional<Resolvers> resolvers = constraints_[i]->conflict(net);
    if (!resolvers) continue;
    ++stats_.meta_variables;
    ++stats_.conflicts_per_constraint[i];
    if (resolvers->empty()) ++stats_.dead_ends;
    size_t index = 0;
    std::optional<std::vector<int32_t>> key;
    for (const auto& resolver : *resolvers) {
      ++index;
      if (refuted_above(*resolver, key)) {
        ++stats_.refuted_skipped;
        continue;
      }
      ++stats_.meta_values;
      if (trace_ != nullptr) {
        fmt::print(trace_, "{:>4} {} {}/{} {}\n", depth_, constraints_[i]->name(), index, resolvers->size(),
                   resolver->describe(net));
      }
      guard_.poll();  // a node can try many resolvers, each propagating the whole network
      network::Checkpoint mark = net.checkpoint();
      bool accepted = resolver->apply(net) && net.consistent();
      if (accepted) {
        ++depth_;
        bool found = backtrack(net);
        --depth_;
        if (found) return true;
        ++stats_.backtracks;
      } else {
        ++stats_.inconsistent;
      }
      net.rollback(mark);
      if (key && !accepted) learn_refutation(net, *resolver, std::move(*key), learned.keys);
      guard_.poll();  // a failed subtree may unwind many levels before the next poll
    }
    return false;
  }
  return true;  // no meta-constraint reports a conflict: the network is a plan
}

}  // namespace sc::chimp::search
