#pragma once
// Printing SHOP planning results: the default text (comment lines, then one ground operator
// per line as SHOP prints it), what SHOP3's find-plans returns (--format lisp), and the
// conversion to the shared plan model for the JSON and IPC writers.
#include <string>

#include "plan/plan.hpp"
#include "shop/engine/planner.hpp"

namespace sc::cli {

// One found plan in the shared model, with its decomposition tree when recorded.
plan::Plan to_plan_model(const shop::FoundPlan& found, const std::string& problem);

// "; problem P\n; plan 1 of 2: length 4, cost 4.0\n(!PICK-UP A)\n..."
std::string text_plans(const std::string& problem, const shop::PlanResult& result, bool tree);
// SHOP3's find-plans value: a list of plans, each (action cost action cost ...).
std::string lisp_plans(const shop::PlanResult& result);
// The indented decomposition tree of a plan.
std::string text_tree(const shop::FoundPlan& found);

}  // namespace sc::cli
