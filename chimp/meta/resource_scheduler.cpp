#include "chimp/meta/resource_scheduler.hpp"

#include <algorithm>
#include <map>

#include "chimp/meta/precedence.hpp"

namespace sc::chimp::meta {

std::vector<network::FluentId> first_peak(std::vector<Activity> activities, int64_t capacity,
                                          const OrderedTest& ordered) {
  for (const Activity& a : activities) {
    if (a.usage > capacity) return {a.fluent};
  }
  // A zero-length activity still holds the resource at its instant: it occupies [t, t + 1).
  for (Activity& a : activities) a.end = std::max(a.end, a.start + 1);
  std::stable_sort(activities.begin(), activities.end(),
                   [](const Activity& a, const Activity& b) { return a.start < b.start; });
  for (size_t i = 0; i < activities.size(); ++i) {
    std::vector<network::FluentId> peak{activities[i].fluent};
    int64_t used = activities[i].usage;
    Time lo = activities[i].start;
    Time hi = activities[i].end;
    for (size_t j = 0; j < activities.size(); ++j) {
      if (j == i) continue;
      Time new_lo = std::max(lo, activities[j].start);
      Time new_hi = std::min(hi, activities[j].end);
      if (new_lo >= new_hi) continue;
      if (ordered && std::any_of(peak.begin(), peak.end(), [&](network::FluentId m) {
            return ordered(m, activities[j].fluent) || ordered(activities[j].fluent, m);
          })) {
        continue;
      }
      peak.push_back(activities[j].fluent);
      used += activities[j].usage;
      if (used > capacity) return peak;
      lo = new_lo;
      hi = new_hi;
    }
  }
  return {};
}

std::optional<search::Resolvers> ResourceScheduler::conflict(network::Network& net) {
  std::map<network::FluentId, int64_t> usage_of;  // ordered: deterministic activity order
  for (uint32_t index : net.usages_of(resource_)) {
    net.tick();
    const network::Usage& usage = net.usages()[index];
    if (!net.usage_applies(usage)) continue;
    usage_of[usage.fluent] += usage.amount;
  }
  if (usage_of.size() < 2 && std::none_of(usage_of.begin(), usage_of.end(),
                                          [&](const auto& u) { return u.second > capacity_; })) {
    return std::nullopt;
  }
  std::vector<Activity> activities;
  activities.reserve(usage_of.size());
  for (const auto& [fluent, amount] : usage_of) {
    Time end = net.eet(fluent);
    if (is_open_state(net, fluent) || net.let(fluent) >= net.horizon()) end = net.horizon();
    activities.push_back({fluent, net.est(fluent), end, amount});
  }
  // Two activities the network already orders cannot overlap, whatever their sampled
  // intervals say (an activity whose latest end is the horizon is sampled up to it even
  // after it was ordered before another one).
  auto ordered = [&](network::FluentId a, network::FluentId b) {
    return net.temporal().distance_at_most(net.fluent(b).start, net.fluent(a).end, 0);
  };
  std::vector<network::FluentId> peak = first_peak(std::move(activities), capacity_, ordered);
  if (peak.empty()) return std::nullopt;
  std::vector<OrderedPair> pairs;
  for (size_t i = 0; i < peak.size(); ++i) {
    for (size_t j = i + 1; j < peak.size(); ++j) pairs.push_back({peak[i], peak[j]});
  }
  return rank_precedences(net, pairs, /*skip_open_first=*/true);
}

}  // namespace sc::chimp::meta
