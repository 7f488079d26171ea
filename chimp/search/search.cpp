#include "chimp/search/search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace sc::chimp::search {

MetaSearch::MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits,
                       bool remember_refutations, bool backjump)
    : constraints_(std::move(constraints)), guard_(limits), remember_refutations_(remember_refutations),
      backjump_(backjump) {
  stats_.conflicts_per_constraint.assign(constraints_.size(), 0);
}

bool MetaSearch::solve(network::Network& net) {
  if (!net.consistent()) return false;
  // Propagation and the meta-constraints' loops check the limits too: a single node can
  // propagate a whole network or weigh thousands of candidates.
  net.set_poll([this] { guard_.poll(); });
  struct Restore {
    network::Network& net;
    bool& backjump;
    bool was;
    ~Restore() {
      net.set_poll(nullptr);
      net.set_explain(false);
      backjump = was;
    }
  } restore{net, backjump_, backjump_};
  net.set_explain(backjump_);
  const uint64_t jumps = stats_.backjumps;
  Levels conflict;
  if (backtrack(net, conflict)) return true;
  if (stats_.backjumps == jumps) return false;  // nothing left out: "no plan" is proven
  // Every node rolled back: the network is where it started. The rerun leaves nothing out.
  ++stats_.complete_reruns;
  backjump_ = false;
  net.set_explain(false);
  return backtrack(net, conflict);
}

void MetaSearch::merge(Levels& into, const Levels& more) {
  if (more.empty()) return;
  Levels out;
  out.reserve(into.size() + more.size());
  std::set_union(into.begin(), into.end(), more.begin(), more.end(), std::back_inserter(out));
  into.swap(out);
}

MetaSearch::Levels MetaSearch::rejection_levels(const network::Network& net) const {
  Levels out;
  const network::Network::Failure& failure = net.failure();
  if (net.consistent() || !failure.temporal) {  // not explained: every decision above
    for (uint32_t level = 1; level <= depth_; ++level) out.push_back(level);
    return out;
  }
  for (uint32_t c : failure.constraints) {
    auto level = static_cast<uint32_t>(
        std::upper_bound(constraint_marks_.begin(), constraint_marks_.end(), size_t{c}) - constraint_marks_.begin());
    if (level != 0 && level <= depth_) out.push_back(level);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void MetaSearch::add_subject_levels(const Resolver& resolver, Levels& into) const {
  Levels levels;
  for (network::FluentId f : resolver.subjects()) {
    auto level = static_cast<uint32_t>(
        std::upper_bound(fluent_marks_.begin(), fluent_marks_.end(), static_cast<size_t>(f)) - fluent_marks_.begin());
    if (level != 0 && level <= depth_) levels.push_back(level);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  merge(into, levels);
}

const MetaSearch::Refutation* MetaSearch::refuted_above(const Resolver& resolver,
                                                        std::optional<std::vector<int32_t>>& key) const {
  key.reset();
  if (!remember_refutations_) return nullptr;
  key = resolver.key();
  if (!key) return nullptr;
  if (auto it = refuted_.find(*key); it != refuted_.end()) return &it->second;
  for (size_t i = 0; i < resolver.part_count(); ++i) {
    if (auto it = refuted_.find(resolver.part_key(i)); it != refuted_.end()) return &it->second;
  }
  return nullptr;
}

void MetaSearch::learn_refutation(network::Network& net, const Resolver& resolver, std::vector<int32_t> key, Levels why,
                                  std::vector<std::vector<int32_t>>& learned) {
  auto remember = [&](std::vector<int32_t> k, Levels reason) {
    Refutation& r = refuted_[k];
    if (r.nodes++ == 0) {
      ++stats_.refutations_learned;
      r.why = std::move(reason);
    }
    learned.push_back(std::move(k));
  };
  remember(std::move(key), std::move(why));
  for (size_t i = 0; i < resolver.part_count(); ++i) {
    guard_.poll();
    network::Checkpoint mark = net.checkpoint();
    bool rejected = !(resolver.apply_part(net, i) && net.consistent());
    Levels reason = rejected && backjump_ ? rejection_levels(net) : Levels{};
    net.rollback(mark);
    if (rejected) remember(resolver.part_key(i), std::move(reason));
  }
}

bool MetaSearch::backtrack(network::Network& net, Levels& conflict) {
  guard_.check();
  conflict.clear();
  // The resolvers this node rejects, forgotten when it returns (also by a limit's exception).
  struct Learned {
    std::map<std::vector<int32_t>, Refutation>& memo;
    std::vector<std::vector<int32_t>> keys;
    ~Learned() {
      for (const auto& k : keys) {
        auto it = memo.find(k);
        if (--it->second.nodes == 0) memo.erase(it);
      }
    }
  } learned{refuted_, {}};
  const auto own = static_cast<uint32_t>(depth_ + 1);  // the level of this node's values
  auto without_own = [own](Levels levels) {
    if (!levels.empty() && levels.back() == own) levels.pop_back();
    return levels;
  };
  for (size_t i = 0; i < constraints_.size(); ++i) {
    guard_.poll();  // finding a conflict can take as long as a propagation
    std::optional<Resolvers> resolvers = constraints_[i]->conflict(net);
    if (!resolvers) continue;
    ++stats_.meta_variables;
    ++stats_.conflicts_per_constraint[i];
    if (resolvers->empty()) {
      ++stats_.dead_ends;
      // Why the meta-constraint found no value is not known: every decision above.
      for (uint32_t level = 1; level <= depth_; ++level) conflict.push_back(level);
    }
    size_t index = 0;
    std::optional<std::vector<int32_t>> key;
    for (const auto& resolver : *resolvers) {
      ++index;
      if (backjump_) add_subject_levels(*resolver, conflict);
      if (const Refutation* refutation = refuted_above(*resolver, key)) {
        ++stats_.refuted_skipped;
        if (backjump_) merge(conflict, refutation->why);
        continue;
      }
      ++stats_.meta_values;
      if (trace_ != nullptr) {
        fmt::print(trace_, "{:>4} {} {}/{} {}\n", depth_, constraints_[i]->name(), index, resolvers->size(),
                   resolver->describe(net));
      }
      guard_.poll();  // a node can try many resolvers, each propagating the whole network
      network::Checkpoint mark = net.checkpoint();
      constraint_marks_.push_back(mark.temporal.constraints);
      fluent_marks_.push_back(mark.fluents);
      struct PopMarks {
        MetaSearch& search;
        ~PopMarks() {
          search.constraint_marks_.pop_back();
          search.fluent_marks_.pop_back();
        }
      } pop_marks{*this};
      bool accepted = resolver->apply(net) && net.consistent();
      Levels why;
      if (accepted) {
        ++depth_;
        bool found = backtrack(net, why);
        --depth_;
        if (found) return true;
        ++stats_.backtracks;
        if (backjump_ && !std::binary_search(why.begin(), why.end(), own)) {
          // This node's choice took no part in the failure below: no other value here helps.
          ++stats_.backjumps;
          stats_.values_jumped += resolvers->size() - index;
          if (trace_ != nullptr) {
            fmt::print(trace_, "{:>4} jump to {}\n", depth_, why.empty() ? 0 : why.back());
          }
          net.rollback(mark);
          conflict = std::move(why);
          return false;
        }
      } else {
        ++stats_.inconsistent;
        if (backjump_) why = rejection_levels(net);
      }
      if (backjump_) merge(conflict, without_own(why));
      net.rollback(mark);
      if (key && !accepted) learn_refutation(net, *resolver, std::move(*key), without_own(why), learned.keys);
      guard_.poll();  // a failed subtree may unwind many levels before the next poll
    }
    return false;
  }
  return true;  // no meta-constraint reports a conflict: the network is a plan
}

}  // namespace sc::chimp::search
