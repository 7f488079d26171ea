#pragma once
// Reads plans written as JSON by plan/json_writer.hpp ("format": "shopchimp-plan-1"), i.e.
// `shopchimp shop --format json` and `shopchimp chimp --format json`: the planner, problem,
// time unit, total cost, the actions (name, args, cost, time window, resources) and the
// precedences. The tree and the timelines are not read (the verifier does not need them).
// A report object with the plan under "plan" (`parallelize --format json`) is read too.
// A file may hold several plans one after the other (shop --which all); `which` selects one.
#include <cstddef>
#include <cstdint>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

// A file registered in SourceManager::global(); sc::Error at the offending value.
Plan read_json_plan(uint32_t file, size_t which = 1);

}  // namespace sc::plan
