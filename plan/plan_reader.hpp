#pragma once
// Reads a totally ordered SHOP plan from text. Accepted layouts (';' starts a comment, so
// the oracle's ";;" header lines are skipped):
//   - SHOP3 oracle .plan files: one "(OP ARGS...) COST" per line;
//   - shopchimp's plan output: one "(!OP ARGS...)" per line; when it holds several plans,
//     each after a "; plan K of N" comment line, `which` selects one;
//   - a printed SHOP plan list "((!OP A) 1.0 (!OP B) 1.0)" or "((!OP A) (!OP B))";
//   - a printed list of plans "(((!OP A) 1.0) NIL ...)", as find-plans returns it (`which`
//     selects one);
//   - "NIL" or "()" for the empty plan.
// Each action may be followed by a numeric cost. The result has planner "shop", no times and
// no precedences (schedule it with plan/schedule.hpp or plan/postpass.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

// Reads a file registered in SourceManager::global(); sc::Error at the offending datum.
// `which` counts from 1; asking for a plan the file does not hold is an sc::Error.
Plan read_shop_plan(uint32_t file, size_t which = 1);
// Loads and reads a file; sc::Error if it cannot be read.
Plan load_shop_plan(const std::string& path, size_t which = 1);

}  // namespace sc::plan
