#include "chimp/search/run_problem.hpp"

#include <algorithm>

#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"

namespace sc::chimp::search {

PlannerOptions oracle_options(const std::string& config, const std::string& move_duration_table) {
  PlannerOptions options;
  if (config == "test") {
    options.htn_unification = true;
    options.move_durations = meta::MoveDurationTable::load(move_duration_table);
    options.horizon = 600'000;
  } else if (config == "evaldwr") {
    options.route_planning = true;
    options.guess_ordering = true;
    options.ordering = heuristics::ValueOrdering(
        {heuristics::Criterion::Deepest, heuristics::Criterion::FewestSubs, heuristics::Criterion::Newest});
    options.horizon = 600'000;
  }
  return options;
}

RunResult run_problem(const std::string& domain_path, const std::string& problem_path, PlannerOptions options,
                      bool check, const Insertion& insertion) {
  Domain domain = load_domain(domain_path);
  Problem problem = load_problem(problem_path, domain);
  std::optional<Problem> extra;
  if (insertion.problem_path) extra = load_problem(*insertion.problem_path, domain);
  Planner planner(domain, problem, std::move(options));
  RunResult result;
  try {
    result.found = planner.plan();
    result.seconds = planner.last_plan_seconds();
    if (result.found && insertion.any()) {
      PlanCounts before = count_plan(planner.network());
      result.operators_before_insertion = before.operators;
      result.compound_tasks_before_insertion = before.compound_tasks;
      if (insertion.task) planner.insert_task(*insertion.task);
      if (extra) planner.insert_problem(*extra);
      result.found = planner.plan();
      result.insertion_seconds = planner.last_plan_seconds();
      result.seconds += result.insertion_seconds;
    }
  } catch (const LimitReached&) {
    result.limit_reached = true;
    result.seconds = planner.search().guard().elapsed_seconds();
  }
  const auto& stats = planner.search().stats();
  result.meta_variables = stats.meta_variables;
  result.meta_values = stats.meta_values;
  result.backtracks = stats.backtracks;
  if (!result.found) return result;
  PlanCounts counts = count_plan(planner.network());
  result.operators = counts.operators;
  result.compound_tasks = counts.compound_tasks;
  result.unified = counts.unified;
  result.fluents = counts.fluents;
  for (network::FluentId a : plan_actions(planner.network())) {
    result.makespan = std::max(result.makespan, planner.network().eet(a));
  }
  if (check) {
    result.checked = true;
    result.check = check::check_plan(planner);
  }
  return result;
}

}  // namespace sc::chimp::search
