#pragma once
// A plan as JSON, one action / tree node / precedence / timeline segment per line so that diffs stay readable.
// Layout (keys always present, always in this order):
//   {"format": "shopchimp-plan-1", "planner", "problem", "time_unit",
//    "total_cost" (string as printed, or null), "makespan" (earliest-start, or null when the
//    actions have no times), "actions": [{"id", "name", "args", "cost" (string or null),
//    "time" ({earliest_start, latest_start, earliest_end, latest_end} or null),
//    "resources", "task" (tree index or null)}], "precedences": [[from, to]],
//    "tree": [{"id", "name", "args", "method" (null for primitives), "parent" (or null),
//    "children", "action" (or null)}],
//    "timelines" (only in plans that have state-variable timelines, i.e. CHIMP plans):
//    [{"name", "segments": [{"value", "earliest_start", "earliest_end",
//    "opened_by", "closed_by" (action ids, or null for the initial state / still holding)}]}]}
// Same plan, same bytes.
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

// Throws sc::Error (via check_plan) if the plan is inconsistent.
std::string plan_json(const Plan& plan);

}  // namespace sc::plan
