#include "chimp/search/search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

namespace sc::chimp::search {

namespace {

// Thrown through the search when a run exceeds its budget; caught by solve().
struct RestartDue {};

// The Luby sequence 1 1 2 1 1 2 4 1 1 2 1 1 2 4 8 ... (i from 1).
uint64_t luby(uint64_t i) {
  for (;;) {
    uint64_t k = 1;
    while ((uint64_t{1} << k) - 1 < i) ++k;
    if (i == (uint64_t{1} << k) - 1) return uint64_t{1} << (k - 1);
    i -= (uint64_t{1} << (k - 1)) - 1;
  }
}

}  // namespace

MetaSearch::MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits,
                       bool remember_refutations, bool backjump, uint64_t restart_unit, bool serial_runs,
                       uint64_t first_run_budget)
    : constraints_(std::move(constraints)), guard_(limits), remember_refutations_(remember_refutations),
      backjump_(backjump), restart_unit_(restart_unit), serial_runs_(serial_runs),
      first_run_budget_(std::max(first_run_budget, restart_unit)) {
  stats_.conflicts_per_constraint.assign(constraints_.size(), 0);
}

void MetaSearch::count_failure() {
  ++stats_.failed_nodes;
  if (run_ == 0) ++stats_.first_run_failed_nodes;
  if (run_budget_ != 0 && ++run_failures_ > run_budget_) throw RestartDue{};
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
  run_ = 0;
  if (restart_unit_ == 0) return solve_once(net);
  const network::Checkpoint start = net.checkpoint();
  bool serial = false;  // this run plans the goals one after another (serial_runs_)
  for (uint64_t run = 0;; ++run) {
    // The k-th serial run gets k units (its goal order matters more than its budget).
    // The first run is the configured search; it may have more room than the unit.
    run_budget_ = run == 0 ? first_run_budget_ : restart_unit_ * (serial ? stats_.serial_runs : luby(run + 1));
    run_failures_ = 0;
    run_ = run;
    try {
      bool found = solve_once(net);
      if (found || !serial) {
        run_budget_ = 0;
        return found;  // a plan, or "no plan" from an unrestricted run within its budget
      }
      ++stats_.serial_runs_exhausted;  // no plan in this goal order: proves nothing
    } catch (const RestartDue&) {
    }
    // Every node below the root is abandoned: back to where this search began.
    net.rollback(start);
    net.set_explain(false);
    depth_ = 0;
    backjump_ = restore.was;
    ++stats_.restarts;
    // Every fourth run (runs 3, 7, 11, ...) is serial.
    serial = serial_runs_ && (run + 1) % 4 == 3;
    if (serial) ++stats_.serial_runs;
    for (auto& constraint : constraints_) constraint->restart(run + 1, serial ? stats_.serial_runs : 0);
  }
}

bool MetaSearch::solve_once(network::Network& net) {
  const uint64_t jumps = stats_.backjumps;
  Levels conflict;
  if (backtrack(net, conflict)) return true;
  if (stats_.backjumps == jumps) return false;  // nothing left out: "no plan" is proven
  // Every node rolled back: the network is where it started. The rerun leaves nothing out.
  ++stats_.complete_reruns;
  const bool jumping = backjump_;
  backjump_ = false;
  bool found = backtrack(net, conflict);
  backjump_ = jumping;
  return found;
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

MetaSearch::Levels MetaSearch::explain_rejection(network::Network& net, const Resolver& resolver) {
  guard_.poll();
  network::Checkpoint mark = net.checkpoint();
  constraint_marks_.push_back(mark.temporal.constraints);
  fluent_marks_.push_back(mark.fluents);
  net.set_explain(true);
  struct Undo {
    MetaSearch& search;
    network::Network& net;
    network::Checkpoint& mark;
    ~Undo() {
      net.set_explain(false);
      net.rollback(mark);
      search.constraint_marks_.pop_back();
      search.fluent_marks_.pop_back();
    }
  } undo{*this, net, mark};
  bool accepted = resolver.apply(net) && net.consistent();
  Levels why = rejection_levels(net);
  if (accepted) {  // cannot happen (propagation is monotone); every decision above is true
    why.clear();
    for (uint32_t level = 1; level <= depth_; ++level) why.push_back(level);
  }
  return why;
}

bool MetaSearch::backtrack(network::Network& net, Levels& conflict) {
  guard_.check();
  conflict.clear();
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
    // Values rejected (or skipped by the memo) here: explained only if the node fails, by
    // applying them again with the STN's explanations on, so nodes that succeed pay nothing.
    std::vector<const Resolver*> rejected;
    for (const auto& resolver : *resolvers) {
      ++index;
      if (backjump_) add_subject_levels(*resolver, conflict);
      if (refuted_above(*resolver, key)) {
        ++stats_.refuted_skipped;
        if (backjump_) rejected.push_back(resolver.get());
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
          count_failure();
          return false;
        }
      } else {
        ++stats_.inconsistent;
        if (backjump_) rejected.push_back(resolver.get());
      }
      if (backjump_ && accepted) merge(conflict, without_own(why));
      net.rollback(mark);
      if (key && !accepted) learn_refutation(net, *resolver, std::move(*key), learned.keys);
      guard_.poll();  // a failed subtree may unwind many levels before the next poll
    }
    for (const Resolver* r : rejected) merge(conflict, without_own(explain_rejection(net, *r)));
    count_failure();
    return false;
  }
  return true;  // no meta-constraint reports a conflict: the network is a plan
}

}  // namespace sc::chimp::search
