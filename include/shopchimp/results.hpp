#pragma once
// What the library API's calls return besides exceptions.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "shopchimp/diagnostics.hpp"
#include "shopchimp/plan.hpp"

namespace shopchimp {

struct ShopPlans {
  std::vector<Plan> plans;  // empty: no plan exists
  uint64_t expansions = 0;  // search nodes (SHOP3's *expansions*)
  uint64_t inferences = 0;  // prover calls
  double seconds = 0;       // search time
};

struct ChimpResult {
  bool found = false;
  Plan plan;  // when found: actions in earliest-start order with their time windows (ms)
  double seconds = 0;
  // With the check asked for: what the independent re-verification found wrong (empty = passed).
  std::vector<std::string> check_problems;
};

// A SHOP2 problem as CHIMP files, and what the translation approximated or dropped.
struct Translation {
  std::string domain_text;   // .ddl
  std::string problem_text;  // .pdl
  bool exact = false;        // every CHIMP plan of it is a plan of the SHOP2 domain
  std::vector<Diagnostic> warnings;  // each approximation at its SHOP form
  std::string summary;               // the one-screen summary `shopchimp translate` prints
};

struct Postpass {
  Plan plan;                    // partially ordered, with earliest-start time windows
  int64_t serial_makespan = 0;  // the plan executed one action after the other
  int64_t makespan = 0;         // of the earliest-start schedule
};

// The verdict on one order of a plan's actions.
struct OrderVerdict {
  size_t order = 0;  // 0: the earliest-start order; k: the k-th random order drawn
  bool valid = false;
  std::string summary;               // "a decomposition of the problem's tasks, 4 steps, cost 4.0" or why not
  std::vector<std::string> details;  // why no search path went further
  uint64_t nodes = 0;                // search nodes of the check (replay: 0)
};

struct Validation {
  bool valid = false;               // in every order checked
  size_t orders_considered = 0;     // the earliest-start order and the random ones drawn
  std::vector<OrderVerdict> checked;  // each distinct order once, in the order drawn
};

}  // namespace shopchimp
