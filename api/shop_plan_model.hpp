#pragma once
// A plan the SHOP engine found, in the one plan model (printed actions, costs and the
// decomposition tree when recorded): what the JSON and IPC writers, the post-passes, the
// comparison and the library API take.
#include <string>

#include "plan/plan.hpp"
#include "shop/engine/planner.hpp"

namespace sc::api {

plan::Plan to_plan_model(const shop::FoundPlan& found, const std::string& problem);

}  // namespace sc::api
