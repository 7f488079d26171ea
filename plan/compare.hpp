#pragma once
// Side-by-side numbers of several plans of one problem (serial SHOP, post-passed SHOP,
// CHIMP, ...), as an aligned text table, a Markdown table or JSON. All numbers refer to the
// earliest-start schedule; plans without time windows count as serial with unit durations.
#include <cstdint>
#include <string>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan {

struct PlanSummary {
  std::string planner;
  size_t actions = 0;          // plan length
  int64_t makespan = 0;
  std::string time_unit;       // "" = abstract units
  size_t lanes = 0;            // resources / state variables used, +1 for "unassigned"
  size_t max_parallelism = 0;  // most actions running at one instant
  std::string total_cost;      // plan's own, else the sum of action costs; "" if none
};

PlanSummary summarize(const Plan& plan);

std::string comparison_text(const std::vector<PlanSummary>& rows);
std::string comparison_markdown(const std::vector<PlanSummary>& rows);
std::string comparison_json(const std::vector<PlanSummary>& rows);

}  // namespace sc::plan
