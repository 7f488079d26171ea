#pragma once
// Parallelisation of a totally ordered plan (thesis §3.4.4; docs/postpass.md, "Resource-only").
//
// Resource edges: a resource of capacity k is k unit slots; an action that uses amount a
// takes a slots and is ordered after the previous user of each (the slots whose previous
// user ends earliest in the schedule built so far, ties to the lower slot). Each slot is a
// chain, so no instant has more than k units in use; with capacity 1 this is the thesis's
// rule "two actions sharing a resource keep their plan order".
//
// Both post-passes order by those resource edges; the causal one also keeps `required`
// edges (plan/causal_order.hpp). The result carries the transitive reduction of the order
// as its precedences and the earliest-start schedule with each action's minimum duration
// (latest times from the backward pass at the same makespan) as its time windows. Times are
// checked: a sum beyond INT64_MAX is an sc::Error, never a wrong makespan.
#include <cstdint>
#include <string>

#include "plan/execution_model.hpp"
#include "plan/partial_order.hpp"
#include "plan/plan.hpp"

namespace sc::plan {

struct PostpassResult {
  Plan plan;                    // planner "shop+postpass" or "shop+causal"
  int64_t serial_makespan = 0;  // sum of the minimum durations: the plan executed one by one
  int64_t makespan = 0;         // of the earliest-start schedule
};

// `serial` must be totally ordered in action order (its own times and precedences are
// ignored). Resource-only: the thesis's baseline, generalised to capacities.
PostpassResult parallelize(const Plan& serial, const ExecutionModel& model);
// Resource edges plus `required` (edges i < j that must be kept), named `planner`.
PostpassResult parallelize(const Plan& serial, const ExecutionModel& model, const Edges& required,
                           const std::string& planner);

}  // namespace sc::plan
