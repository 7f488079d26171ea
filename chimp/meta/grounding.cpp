#include "chimp/meta/grounding.hpp"

#include <fmt/format.h>

namespace sc::chimp::meta {
namespace {

class AssignResolver : public search::Resolver {
 public:
  AssignResolver(network::FluentId action, VarId var, SymbolId value) : action_(action), var_(var), value_(value) {}
  bool apply(network::Network& net) const override { return net.restrict_to(var_, {&value_, 1}); }
  std::string describe(const network::Network& net) const override {
    return fmt::format("{}#{} argument := {}", net.show(action_), action_, net.symbols().name(value_));
  }
  [[nodiscard]] std::optional<std::vector<int32_t>> key() const override {
    return std::vector<int32_t>{static_cast<int32_t>(var_), static_cast<int32_t>(value_)};
  }
  [[nodiscard]] std::vector<network::FluentId> subjects() const override { return {action_}; }

 private:
  network::FluentId action_;
  VarId var_;
  SymbolId value_;
};

}  // namespace

std::optional<search::Resolvers> GroundingMetaConstraint::conflict(network::Network& net) {
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<network::FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (f.kind != network::FluentKind::Primitive || f.planned_by != network::PlannedBy::Schema) continue;
    for (VarId v : f.args) {
      if (net.value(v)) continue;
      search::Resolvers out;
      for (SymbolId s : net.symbolic().values(v)) out.push_back(std::make_unique<AssignResolver>(id, v, s));
      return out;
    }
  }
  return std::nullopt;
}

}  // namespace sc::chimp::meta
