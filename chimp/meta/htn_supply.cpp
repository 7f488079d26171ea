#include "chimp/meta/htn_supply.hpp"

#include <algorithm>

namespace sc::chimp::meta {
namespace {

void add_sorted(std::vector<SymbolId>& set, SymbolId s) {
  auto it = std::lower_bound(set.begin(), set.end(), s);
  if (it == set.end() || *it != s) set.insert(it, s);
}

bool intersects(const std::vector<SymbolId>& a, const std::vector<SymbolId>& b) {
  return std::any_of(a.begin(), a.end(), [&](SymbolId s) { return std::binary_search(b.begin(), b.end(), s); });
}

// On the schema's own temporal network (its explicit relations plus the defaults the
// expansion posts): every output starts no earlier than the task and every precondition no
// later. A schema whose relations contradict each other never applies and passes.
bool keeps_inside(const CompiledSchema& schema, Time horizon) {
  const SchemaNetwork n = schema_network(schema, horizon);
  if (!n.consistent) return true;
  for (Interval p : n.preconditions) {
    if (!n.stn.distance_at_most(n.task.start, p.start, 0)) return false;
  }
  for (Interval o : n.outputs) {
    if (!n.stn.distance_at_most(o.start, n.task.start, 0)) return false;
  }
  return true;
}

// Marks every task that can become ready only after `task` is planned: its successors in
// planning order (ordering links), transitively.
std::vector<bool> successors_closure(const network::Network& net, network::FluentId task) {
  std::vector<bool> seen(net.fluent_count(), false);
  std::vector<network::FluentId> stack{task};
  while (!stack.empty()) {
    network::FluentId f = stack.back();
    stack.pop_back();
    for (network::FluentId s : net.fluent(f).successors) {
      if (!seen[static_cast<size_t>(s)]) {
        seen[static_cast<size_t>(s)] = true;
        stack.push_back(s);
      }
    }
  }
  return seen;
}

}  // namespace

TaskSupply::TaskSupply(const CompiledDomain& domain, bool unification, Time horizon) {
  size_t symbols = domain.domain->symbols->size();
  creates_.assign(symbols, {});
  reads_.assign(symbols, {});
  for (const CompiledSchema& schema : domain.schemas) {
    sound_ = sound_ && keeps_inside(schema, horizon);
    for (const CompiledElement& e : schema.outputs) add_sorted(creates_[schema.task], e.predicate);
    for (const CompiledElement& p : schema.preconditions) add_sorted(reads_[schema.task], p.predicate);
    if (unification) add_sorted(reads_[schema.task], schema.task);
  }
  // Close `creates_` under subtasks (least fixpoint; the sets only grow and are bounded).
  for (bool changed = true; changed;) {
    changed = false;
    for (auto& set : creates_) {
      for (size_t i = 0; i < set.size(); ++i) {
        SymbolId sub = set[i];
        for (SymbolId s : std::vector<SymbolId>(creates_[sub])) {
          if (!std::binary_search(set.begin(), set.end(), s)) {
            add_sorted(set, s);
            changed = true;
          }
        }
      }
    }
  }
}

bool TaskSupply::supplies(SymbolId producer, SymbolId consumer) const {
  if (producer >= creates_.size() || consumer >= reads_.size()) return false;
  return intersects(creates_[producer], reads_[consumer]);
}

bool TaskSupply::may_gain_support(const network::Network& net, network::FluentId task,
                                  std::span<const network::FluentId> unplanned) const {
  const network::Fluent& t = net.fluent(task);
  std::vector<bool> planned_after;  // the task's successors in planning order, transitively
  for (network::FluentId u : unplanned) {
    if (u == task) continue;
    const network::Fluent& producer = net.fluent(u);
    // With unification an unplanned task of the same name supplies the task once it is
    // planned itself (a unification target), whatever its expansions create.
    bool later_target = producer.predicate == t.predicate && t.predicate < reads_.size() &&
                        std::binary_search(reads_[t.predicate].begin(), reads_[t.predicate].end(), t.predicate);
    if (!later_target && !supplies(producer.predicate, t.predicate)) continue;
    if (planned_after.empty()) planned_after = successors_closure(net, task);
    // Unless u is expanded only after the task is planned, or the network forces u to start
    // at least 1 ms after the task.
    if (planned_after[static_cast<size_t>(u)]) continue;
    if (!net.temporal().distance_at_most(producer.start, t.start, -1)) return true;
  }
  return false;
}

}  // namespace sc::chimp::meta
