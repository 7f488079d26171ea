#pragma once
// Resource-based parallelisation of a totally ordered plan (thesis §3.4.4, DIGEST §4).
// Two actions that share a resource (all capacity 1) are ordered as in the plan; all other
// pairs may overlap. The result carries the transitive reduction of that order as its
// precedences and the earliest-start schedule (with latest times from the backward pass at
// the same makespan) as its time windows.
#include <cstdint>

#include "plan/plan.hpp"
#include "plan/resource_map.hpp"

namespace sc::plan {

struct PostpassResult {
  Plan plan;                    // planner "shop+postpass"
  int64_t serial_makespan = 0;  // sum of the durations: the plan executed one by one
  int64_t makespan = 0;         // of the earliest-start schedule
};

// `serial` must be totally ordered in action order (its own times and precedences are
// ignored). Actions get the resources the map assigns them.
PostpassResult parallelize(const Plan& serial, const ResourceMap& resources);

}  // namespace sc::plan
