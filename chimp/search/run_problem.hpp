#pragma once
// One planning run from files, for tests, benchmarks and tools: load, plan, optionally
// insert a task and plan again, verify, and report the numbers the oracle records.
#include <optional>
#include <string>

#include "chimp/check/plan_check.hpp"
#include "chimp/search/planner.hpp"

namespace sc::chimp::search {

struct RunResult {
  bool found = false;
  bool limit_reached = false;  // a search limit stopped the run (found is false)
  size_t operators = 0;
  size_t compound_tasks = 0;
  size_t unified = 0;
  size_t fluents = 0;
  Time makespan = 0;  // largest earliest end over the actions (0 without actions)
  double seconds = 0;  // planning only (plus the insertion run)
  double insertion_seconds = 0;
  size_t operators_before_insertion = 0;
  size_t compound_tasks_before_insertion = 0;
  uint64_t meta_variables = 0;
  uint64_t meta_values = 0;
  uint64_t backtracks = 0;
  bool checked = false;
  check::CheckReport check;
};

// The configurations of the oracle's results.tsv: "cli" (defaults, horizon 3600000),
// "test" (unification, move-duration table, horizon 600000) and "evaldwr" (route
// planning, guess-ordering, deepest/fewestsubs/newest, horizon 600000).
PlannerOptions oracle_options(const std::string& config, const std::string& move_duration_table);

// Throws sc::Error for bad input; a search stopped by a limit returns with limit_reached.
// Online insertion after the first plan: a task "name(args)" or a problem file whose tasks
// and constraints are added to the solved network (both may be given).
struct Insertion {
  std::optional<std::string> task;
  std::optional<std::string> problem_path;
  [[nodiscard]] bool any() const { return task || problem_path; }
};

RunResult run_problem(const std::string& domain_path, const std::string& problem_path, PlannerOptions options,
                      bool check, const Insertion& insertion = {});

}  // namespace sc::chimp::search
