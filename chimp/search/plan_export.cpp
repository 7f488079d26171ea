#include "chimp/search/plan_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "chimp/search/state_timelines.hpp"

namespace sc::chimp::search {

using network::FluentId;
using network::Network;

PlanCounts count_plan(const Network& net) {
  PlanCounts c;
  c.fluents = net.fluent_count();
  c.causal_links = net.links().size();
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    const network::Fluent& f = net.fluent(static_cast<FluentId>(i));
    if (f.planned_by == network::PlannedBy::Unification) ++c.unified;
    if (f.kind == network::FluentKind::Primitive && f.planned_by == network::PlannedBy::Schema) ++c.operators;
    if (f.kind == network::FluentKind::Compound) ++c.compound_tasks;
  }
  return c;
}

std::vector<FluentId> plan_actions(const Network& net) {
  std::vector<FluentId> actions;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (f.kind == network::FluentKind::Primitive && f.planned_by == network::PlannedBy::Schema) actions.push_back(id);
  }
  std::stable_sort(actions.begin(), actions.end(), [&](FluentId a, FluentId b) { return net.est(a) < net.est(b); });
  return actions;
}

plan::Plan export_plan(const Planner& planner, bool with_precedences) {
  const Network& net = planner.network();
  const Domain& domain = planner.domain();
  plan::Plan out;
  out.planner = "chimp";
  std::vector<FluentId> actions = plan_actions(net);
  std::vector<int> action_of(net.fluent_count(), -1);
  std::vector<int> node_of(net.fluent_count(), -1);
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    if (net.fluent(static_cast<FluentId>(i)).is_task()) {
      node_of[i] = static_cast<int>(out.tree.size());
      out.tree.emplace_back();
    }
  }
  for (size_t k = 0; k < actions.size(); ++k) {
    FluentId id = actions[k];
    const network::Fluent& f = net.fluent(id);
    action_of[static_cast<size_t>(id)] = static_cast<int>(k);
    plan::Action a;
    a.name = net.symbols().name(f.predicate);
    for (VarId v : f.args) a.args.push_back(net.show(v));
    a.time = plan::TimeWindow{net.est(id), net.lst(id), net.eet(id), net.let(id)};
    std::set<std::string> resources;
    for (const network::Usage& u : net.usages()) {
      if (u.fluent == id && net.usage_applies(u)) resources.insert(net.symbols().name(domain.resources[u.resource].name));
    }
    a.resources.assign(resources.begin(), resources.end());
    a.task = node_of[static_cast<size_t>(id)];
    out.actions.push_back(std::move(a));
  }
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    if (node_of[i] < 0) continue;
    const network::Fluent& f = net.fluent(static_cast<FluentId>(i));
    plan::TaskNode& node = out.tree[static_cast<size_t>(node_of[i])];
    node.name = net.symbols().name(f.predicate);
    for (VarId v : f.args) node.args.push_back(net.show(v));
    if (f.kind == network::FluentKind::Compound) {
      switch (f.planned_by) {
        case network::PlannedBy::Schema: node.method = fmt::format("method {}", f.schema + 1); break;
        case network::PlannedBy::Unification: node.method = "unified"; break;
        case network::PlannedBy::RoutePlanning: node.method = "route"; break;
        case network::PlannedBy::Nothing: node.method = "unplanned"; break;
      }
    }
    node.parent = f.parent == network::kNoFluent ? -1 : node_of[static_cast<size_t>(f.parent)];
    for (FluentId c : f.children) node.children.push_back(node_of[static_cast<size_t>(c)]);
    node.action = action_of[i];
  }
  out.timelines = export_timelines(net, domain, action_of);
  if (with_precedences) {
    const Stn& stn = net.temporal();
    // a must end before b starts iff the network implies end(a) - start(b) <= 0: one
    // shortest-path run from each start answers that for every a (pairwise queries made a
    // plan of 300 actions take seconds).
    std::vector<std::vector<bool>> before(actions.size(), std::vector<bool>(actions.size(), false));
    for (size_t b = 0; b < actions.size(); ++b) {
      const std::vector<Time> from_start = stn.max_distances_from(net.fluent(actions[b]).start);
      for (size_t a = 0; a < actions.size(); ++a) before[a][b] = a != b && from_start[net.fluent(actions[a]).end] <= 0;
    }
    for (size_t a = 0; a < actions.size(); ++a)
      for (size_t b = 0; b < actions.size(); ++b)
        if (before[a][b]) out.precedences.emplace_back(static_cast<int>(a), static_cast<int>(b));
  }
  return out;
}

}  // namespace sc::chimp::search
