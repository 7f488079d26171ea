#include "chimp/meta/state_variable_scheduler.hpp"

#include <algorithm>

#include "chimp/meta/precedence.hpp"

namespace sc::chimp::meta {

bool StateVariableScheduler::member(const network::Network& net, const network::Fluent& f) const {
  if (f.kind != network::FluentKind::State || f.predicate != predicate_) return false;
  if (position_ > f.args.size()) return value_is_padding_;
  std::optional<SymbolId> v = net.value(f.args[position_ - 1]);
  return v && *v == value_;
}

std::optional<search::Resolvers> StateVariableScheduler::conflict(network::Network& net) {
  std::vector<network::FluentId> members;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<network::FluentId>(i);
    if (member(net, net.fluent(id))) members.push_back(id);
  }
  for (size_t i = 0; i + 1 < members.size(); ++i) {
    network::FluentId a = members[i];
    for (size_t j = i + 1; j < members.size(); ++j) {
      net.tick();
      network::FluentId b = members[j];
      if (std::max(net.est(a), net.est(b)) >= std::min(net.eet(a), net.eet(b))) continue;
      if (net.can_unify(a, b)) continue;
      OrderedPair pair{a, b};
      return rank_precedences(net, {&pair, 1}, /*skip_open_first=*/false);
    }
  }
  return std::nullopt;
}

}  // namespace sc::chimp::meta
