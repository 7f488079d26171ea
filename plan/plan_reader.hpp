#pragma once
// Reads a totally ordered SHOP plan from text. Accepted layouts (';' starts a comment, so
// the oracle's ";;" header lines are skipped):
//   - SHOP3 oracle .plan files: one "(OP ARGS...) COST" per line;
//   - shopchimp's plan output: one "(!OP ARGS...)" per line;
//   - a printed SHOP plan list "((!OP A) 1.0 (!OP B) 1.0)" or "((!OP A) (!OP B))";
//   - "NIL" or "()" for the empty plan.
// Each action may be followed by a numeric cost. The result has planner "shop", no times and
// no precedences (schedule it with plan/schedule.hpp or plan/postpass.hpp).
#include <cstdint>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

// Reads a file registered in SourceManager::global(); sc::Error at the offending datum.
Plan read_shop_plan(uint32_t file);
// Loads and reads a file; sc::Error if it cannot be read.
Plan load_shop_plan(const std::string& path);

}  // namespace sc::plan
