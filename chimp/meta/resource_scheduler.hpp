#pragma once
// Reusable-resource scheduling (thesis §5.2.2, after Cesta et al.): on the earliest-start
// schedule, find a peak of fluents whose summed usage exceeds the capacity and resolve it by
// posting a precedence between two of its members. Usages come from operators, methods
// (attached to the task when the method is applied, Param-filtered on the task's arguments)
// and FluentResourceUsage declarations (attached to matching state fluents).
//
// Peaks are collected by sampling as in the original: activities sorted by earliest start;
// from each one, the others whose earliest-start interval keeps a strict common intersection
// are added until the usage exceeds the capacity. A state fluent nobody closes occupies the
// resource up to the horizon, as does any activity whose latest end is the horizon.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

struct Activity {
  network::FluentId fluent;
  Time start;  // earliest start
  Time end;    // earliest end, or the horizon for open-ended activities
  int64_t usage;
};

// True when the network forces the first fluent to end no later than the second starts.
using OrderedTest = std::function<bool(network::FluentId, network::FluentId)>;

// The first over-using peak, in sampling order; empty if the profile stays within capacity.
// A single activity above capacity is a peak of one (unresolvable). Zero-length activities
// count at their instant; with `ordered`, two activities ordered either way are never put in
// one peak (so a peak always has a resolver that changes the network).
std::vector<network::FluentId> first_peak(std::vector<Activity> activities, int64_t capacity,
                                          const OrderedTest& ordered = {});

class ResourceScheduler : public search::MetaConstraint {
 public:
  ResourceScheduler(std::string name, ResourceId resource, int64_t capacity)
      : name_(std::move(name)), resource_(resource), capacity_(capacity) {}
  [[nodiscard]] std::string_view name() const override { return name_; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;

 private:
  std::string name_;
  ResourceId resource_;
  int64_t capacity_;
};

}  // namespace sc::chimp::meta
