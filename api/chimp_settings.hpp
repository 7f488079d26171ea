#pragma once
// CHIMP's search configuration from the options the library API and the `chimp` and
// `compare` flags fill (shopchimp::ChimpOptions): thesis configuration flags, value
// ordering, meta-constraint order, horizon, move-duration table.
#include <string>

#include "chimp/search/planner.hpp"
#include "shopchimp/options.hpp"

namespace sc::api {

// The planner options asked for (limits and trace left at their defaults). sc::Error for a
// horizon out of range, an unreadable move-duration table or an unknown heuristic.
chimp::search::PlannerOptions planner_options(const shopchimp::ChimpOptions& options);

// The options given, as the flags would be typed ("--guess-ordering --horizon 600000"), or
// "defaults": what a campaign records in its settings and report.
std::string describe(const shopchimp::ChimpOptions& options);

}  // namespace sc::api
