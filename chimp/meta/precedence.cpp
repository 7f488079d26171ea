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

search::Resolvers rank_precedences(const network::Network& net, std::span<const OrderedPair> pairs,
                                   bool skip_open_first) {
  struct Ranked {
    OrderedPair pair;
    Time slack;
  };
  std::vector<Ranked> ranked;
  for (const OrderedPair& pair : pairs) {
    for (OrderedPair ordering : {pair, OrderedPair{pair.second, pair.first}}) {
      if (skip_open_first && is_open_state(net, ordering.first)) continue;
      Time slack = net.lst(ordering.second) - net.eet(ordering.first);
      if (slack < 0) continue;  // cannot hold: propagation would refuse it anyway
      ranked.push_back({ordering, slack});
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Ranked& a, const Ranked& b) { return a.slack > b.slack; });
  search::Resolvers out;
  out.reserve(ranked.size());
  for (const Ranked& r : ranked) out.push_back(std::make_unique<PrecedenceResolver>(r.pair.first, r.pair.second));
  return out;
}

}  // namespace sc::chimp::meta
