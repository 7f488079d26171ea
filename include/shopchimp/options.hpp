#pragma once
// Options of the library API's planning calls. The CHIMP options are the `chimp` program's
// search flags (the program fills this same struct from them).
#include <cstddef>
#include <cstdint>
#include <string>

#include "shopchimp/diagnostics.hpp"

namespace shopchimp {

// Which plans a SHOP search returns (SHOP3's find-plans :which).
enum class Which { First, All, Shallowest, AllShallowest, IdFirst, IdAll };

struct ShopOptions {
  Which which = Which::First;
  bool optimize_cost = false;  // branch and bound on plan cost (:optimize-cost t)
  bool record_tree = true;     // give every plan its decomposition tree
  Limits limits;
  std::string domain;  // the domain to use (find-plans :domain); empty = the problem's, else the last defined
};

struct ChimpOptions {
  bool unification = false;       // unify tasks with already planned ones
  bool guess_ordering = false;    // guess an order of the top-level tasks
  bool route_planning = false;    // expand navigate tasks by shortest paths (DWR)
  bool no_lookahead = false;      // search without the HTN look-ahead (same plan)
  bool no_forward_check = false;  // search without the HTN forward check (same plan)
  bool no_refutation_memo = false;  // retry meta-values rejected at an ancestor (same plan)
  bool no_merge_supports = false;   // offer values that differ only in an interchangeable support (same plan)
  uint32_t probe_limit = 4;         // forward check: probe a fixed task with up to this many values (0 = never)
  bool keep_ended_supports = false;  // offer values whose support the network already ends too early (rejected when tried)
  bool backjump = false;          // conflict-directed backjumping instead of chronological backtracking
  uint64_t restarts = 16;         // restart unit: runs get unit x Luby(i) failed nodes (0 = no restarts)
  bool no_serial_restarts = false;  // restart runs only break ties differently (no serial goal runs)
  uint64_t first_run_budget = 256;  // with restarts: failed nodes of the first run, if more than the unit
  std::string move_durations;     // path of a table of minimal !move_base durations (TSV)
  std::string heuristic;          // value ordering, e.g. "unify,deepest,weight,newest"; empty = default
  std::string meta_order;         // meta-constraint order, comma-separated; empty = default
  int64_t horizon = 3'600'000;    // temporal horizon in ms
};

struct ValidateOptions {
  bool steps_only = false;  // only replay the steps from the initial state (no decomposition)
  size_t orders = 0;        // also check this many random orders consistent with the plan's precedences
  uint64_t seed = 1;        // of those random orders
  Limits limits;            // per order checked
  // Let the plan's decomposition tree (CHIMP's) order the check's choices; the verdict is
  // the same without it, which only takes longer (docs/validate.md).
  bool tree_hint = true;
};

}  // namespace shopchimp
