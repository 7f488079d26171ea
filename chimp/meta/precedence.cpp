#include "chimp/meta/precedence.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace sc::chimp::meta {

bool PrecedenceResolver::apply(network::Network& net) const {
  return net.relate(Relation::BeforeOrMeets, {}, first_, second_);
}

std::string PrecedenceResolver::describe(const network::Network& net) const {
  return fmt::format("{}#{} before {}#{}", net.show(first_), first_, net.show(second_), second_);
}

bool is_open_state(const network::Network& net, network::FluentId f) {
  const network::Fluent& fluent = net.fluent(f);
  return fluent.kind == network::FluentKind::State && fluent.closed_by == network::kNoFluent;
}

namespace {

// A task some part of whose decomposition is still unplanned: its earliest end is only a
// lower bound of what its subtasks will need.
bool unfinished(const network::Network& net, network::FluentId f) {
  const network::Fluent& fluent = net.fluent(f);
  if (!fluent.is_task()) return false;
  if (!fluent.planned()) return true;
  return std::any_of(fluent.children.begin(), fluent.children.end(),
                     [&](network::FluentId c) { return unfinished(net, c); });
}

}  // namespace

search::Resolvers rank_precedences(const network::Network& net, std::span<const OrderedPair> pairs,
                                   bool skip_open_first) {
  struct Ranked {
    OrderedPair pair;
    bool unfinished_first;
    Time slack;
  };
  std::vector<Ranked> ranked;
  for (const OrderedPair& pair : pairs) {
    for (OrderedPair ordering : {pair, OrderedPair{pair.second, pair.first}}) {
      if (skip_open_first && is_open_state(net, ordering.first)) continue;
      Time slack = net.lst(ordering.second) - net.eet(ordering.first);
      if (slack < 0) continue;  // cannot hold: propagation would refuse it anyway
      ranked.push_back({ordering, unfinished(net, ordering.first) && !unfinished(net, ordering.second), slack});
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const Ranked& a, const Ranked& b) {
    if (a.unfinished_first != b.unfinished_first) return b.unfinished_first;
    return a.slack > b.slack;
  });
  search::Resolvers out;
  out.reserve(ranked.size());
  for (const Ranked& r : ranked) out.push_back(std::make_unique<PrecedenceResolver>(r.pair.first, r.pair.second));
  return out;
}

}  // namespace sc::chimp::meta
