#include "chimp/meta/guess_ordering.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace sc::chimp::meta {
namespace {

using network::FluentId;

class OrderFirstResolver : public search::Resolver {
 public:
  OrderFirstResolver(FluentId first, std::vector<FluentId> others) : first_(first), others_(std::move(others)) {}
  bool apply(network::Network& net) const override {
    for (FluentId other : others_) net.add_ordering(first_, other);
    return true;
  }
  std::string describe(const network::Network& net) const override {
    return fmt::format("{}#{} before the other top-level tasks", net.show(first_), first_);
  }

 private:
  FluentId first_;
  std::vector<FluentId> others_;
};

class NoOrderingResolver : public search::Resolver {
 public:
  bool apply(network::Network&) const override { return true; }
  std::string describe(const network::Network&) const override { return "no ordering"; }
};

}  // namespace

std::optional<search::Resolvers> GuessOrderingMetaConstraint::conflict(network::Network& net) {
  std::vector<FluentId> ready;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (!f.is_task() || f.planned() || f.parent != network::kNoFluent) continue;
    if (std::all_of(f.predecessors.begin(), f.predecessors.end(),
                    [&](FluentId p) { return net.fluent(p).planned(); })) {
      ready.push_back(id);
    }
  }
  if (ready.size() < 2 || !seen_.insert(ready).second) return std::nullopt;
  search::Resolvers out;
  for (FluentId first : ready) {
    std::vector<FluentId> others;
    for (FluentId o : ready) {
      if (o != first) others.push_back(o);
    }
    out.push_back(std::make_unique<OrderFirstResolver>(first, std::move(others)));
  }
  out.push_back(std::make_unique<NoOrderingResolver>());
  return out;
}

}  // namespace sc::chimp::meta
