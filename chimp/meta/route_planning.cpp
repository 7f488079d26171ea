#include "chimp/meta/route_planning.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <map>

namespace sc::chimp::meta {
namespace {

using network::FluentId;

class RouteResolver : public search::Resolver {
 public:
  RouteResolver(FluentId task, SymbolId move, std::vector<std::pair<SymbolId, SymbolId>> path)
      : task_(task), move_(move), path_(std::move(path)) {}
  bool apply(network::Network& net) const override {
    net.set_planned(task_, network::PlannedBy::RoutePlanning, -1);
    VarId robot = net.fluent(task_).args[0];
    std::vector<FluentId> successors = net.fluent(task_).successors;
    FluentId previous = network::kNoFluent;
    for (auto [a, b] : path_) {
      FluentId step = net.add_fluent(network::FluentKind::Primitive, move_, {robot, net.constant(a), net.constant(b)});
      net.add_dc(task_, step);
      if (!net.relate(Relation::DuringOrEqualsOrStartsOrFinishes, {}, step, task_)) return false;
      if (previous != network::kNoFluent) {
        net.add_ordering(previous, step);
        if (!net.relate(Relation::Before, {}, previous, step)) return false;
      }
      previous = step;
    }
    if (previous != network::kNoFluent) {
      for (FluentId succ : successors) net.add_ordering(previous, succ);
    }
    return true;
  }
  std::string describe(const network::Network& net) const override {
    return fmt::format("{}#{} by a route of {} moves", net.show(task_), task_, path_.size());
  }

 private:
  FluentId task_;
  SymbolId move_;
  std::vector<std::pair<SymbolId, SymbolId>> path_;
};

}  // namespace

std::optional<std::vector<std::pair<SymbolId, SymbolId>>> RoutePlanningMetaConstraint::route(
    const network::Network& net, SymbolId connected, SymbolId from, SymbolId to) {
  std::map<SymbolId, std::vector<SymbolId>> edges;  // adjacency in fluent creation order
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    const network::Fluent& f = net.fluent(static_cast<FluentId>(i));
    if (f.kind != network::FluentKind::State || f.predicate != connected || f.args.size() < 2) continue;
    auto a = net.value(f.args[0]);
    auto b = net.value(f.args[1]);
    if (a && b) edges[*a].push_back(*b);
  }
  std::map<SymbolId, SymbolId> parent;
  std::deque<SymbolId> queue{from};
  parent[from] = from;
  while (!queue.empty()) {
    SymbolId at = queue.front();
    queue.pop_front();
    if (at == to) break;
    for (SymbolId next : edges[at]) {
      if (parent.emplace(next, at).second) queue.push_back(next);
    }
  }
  if (!parent.count(to)) return std::nullopt;
  std::vector<std::pair<SymbolId, SymbolId>> path;
  for (SymbolId at = to; at != from; at = parent[at]) path.emplace_back(parent[at], at);
  std::reverse(path.begin(), path.end());
  return path;
}

std::optional<search::Resolvers> RoutePlanningMetaConstraint::conflict(network::Network& net) {
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (f.predicate != navigate_ || !f.is_task() || f.planned() || f.args.size() < 3) continue;
    if (!std::all_of(f.predecessors.begin(), f.predecessors.end(),
                     [&](FluentId p) { return net.fluent(p).planned(); })) {
      continue;
    }
    search::Resolvers out;
    auto from = net.value(f.args[1]);
    auto to = net.value(f.args[2]);
    if (from && to) {
      if (auto path = route(net, connected_, *from, *to)) {
        out.push_back(std::make_unique<RouteResolver>(id, move_, std::move(*path)));
      }
    }
    return out;
  }
  return std::nullopt;
}

}  // namespace sc::chimp::meta
