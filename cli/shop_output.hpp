#pragma once
// Printing SHOP planning results: the default text (comment lines, then one ground operator
// per line as SHOP prints it) and what SHOP3's find-plans returns (--format lisp). The
// conversion to the shared plan model is api/shop_plan_model.hpp.
#include <string>

#include "api/shop_plan_model.hpp"
#include "shop/engine/planner.hpp"

namespace sc::cli {

// compare_pipelines.cpp names it from here.
using api::to_plan_model;

// "; problem P\n; plan 1 of 2: length 4, cost 4.0\n(!PICK-UP A)\n..."
std::string text_plans(const std::string& problem, const shop::PlanResult& result, bool tree);
// SHOP3's find-plans value: a list of plans, each (action cost action cost ...).
std::string lisp_plans(const shop::PlanResult& result);
// The indented decomposition tree of a plan.
std::string text_tree(const shop::FoundPlan& found);

}  // namespace sc::cli
