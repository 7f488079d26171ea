// `shopchimp chimp DOMAIN PROBLEM`: plan with the CHIMP hierarchical hybrid planner.
// Prints "Solution found" and the actions in earliest-start order with their flexible time
// windows [[est, lst], [eet, let]] (ms), or "Could not find a plan" (exit code 1).
#include <fmt/format.h>


#include "chimp/check/plan_check.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "cli/chimp_options.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "plan/dot_tree.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/json_writer.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"

namespace sc::cli {
namespace {

struct ChimpArgs {
  std::string domain;
  std::string problem;
  ChimpSearchArgs search;
  bool trace = false;
  bool check = false;
  bool stats = false;
  std::string format = "text";
  std::string gantt;
  std::string tree;
  std::string insert_task;
  std::string insert_problem;
  SearchLimits limits;
};

void print_actions(const plan::Plan& plan) {
  for (const plan::Action& a : plan.actions) {
    const plan::TimeWindow& t = *a.time;
    fmt::print("{} [[{}, {}], [{}, {}]]\n", plan::action_text(a), t.earliest_start, t.latest_start, t.earliest_end,
               t.latest_end);
  }
}

void print_stats(std::FILE* out, const chimp::search::Planner& planner, const chimp::search::PlanCounts& counts,
                 double seconds) {
  const auto& s = planner.search().stats();
  const auto& net = planner.network();
  const auto& stn = net.temporal().stats();
  const auto& sym = net.symbolic().stats();
  fmt::print(out, "Planning time: {:.3f} ms\n", seconds * 1000.0);
  fmt::print(out, "#Ops: {}\n#Compound Tasks: {}\n#Unified Tasks: {}\n#Fluents: {}\n", counts.operators,
             counts.compound_tasks, counts.unified, counts.fluents);
  fmt::print(out, "#Causal constraints: {}\n#Temporal constraints: {}\n#Symbolic constraints: {}\n", counts.causal_links,
             net.posted_relations().size(), net.counters().symbolic_constraints);
  fmt::print(out, "#Meta-variables: {}\n#Meta-values: {}\n#Backtracks: {}\n#Dead ends: {}\n#Rejected values: {}\n",
             s.meta_variables, s.meta_values, s.backtracks, s.dead_ends, s.inconsistent);
  fmt::print(out, "#Skipped values (rejected above): {}\n", s.refuted_skipped);
  fmt::print(out, "#Backjumps: {} ({} values not tried), complete reruns: {}\n", s.backjumps, s.values_jumped,
             s.complete_reruns);
  fmt::print(out, "#Restarts: {}\n", s.restarts);
  fmt::print(out, "#Failed nodes: {} (first run {})\n", s.failed_nodes, s.first_run_failed_nodes);
  if (s.serial_runs != 0) fmt::print(out, "#Serial goal runs: {} ({} without a plan in their order)\n", s.serial_runs, s.serial_runs_exhausted);
  fmt::print(out, "Temporal propagation: {} edge propagations, {} bound updates, {} refused, {} rollbacks\n",
             stn.propagations, stn.bound_updates, stn.failures, stn.rollbacks);
  fmt::print(out, "Symbolic propagation: {} revisions, {} word updates, {} refused\n", sym.revisions, sym.word_updates,
             sym.failures);
  for (size_t i = 0; i < s.conflicts_per_constraint.size(); ++i) {
    if (s.conflicts_per_constraint[i] > 0) {
      fmt::print(out, "Conflicts of {}: {}\n", planner.search().constraints()[i]->name(), s.conflicts_per_constraint[i]);
    }
  }
}

void run_chimp(const ChimpArgs& args) {
  chimp::Domain domain = chimp::load_domain(args.domain);
  chimp::Problem problem = chimp::load_problem(args.problem, domain);
  chimp::search::PlannerOptions options = planner_options(args.search);
  options.trace = args.trace;
  options.limits = args.limits;

  chimp::search::Planner planner(domain, problem, options);
  bool found = planner.plan();
  double seconds = planner.last_plan_seconds();
  std::FILE* info = args.format == "json" ? stderr : stdout;
  std::optional<chimp::Problem> extra;
  if (!args.insert_problem.empty()) extra = chimp::load_problem(args.insert_problem, domain);
  if (found && (!args.insert_task.empty() || extra)) {
    auto before = chimp::search::count_plan(planner.network());
    if (!args.insert_task.empty()) planner.insert_task(args.insert_task);
    if (extra) planner.insert_problem(*extra);
    found = planner.plan();
    auto after = chimp::search::count_plan(planner.network());
    fmt::print(info, "Inserted {}: {} in {:.3f} ms, {} new actions, {} new compound tasks, {} unified tasks\n",
               args.insert_task.empty() ? args.insert_problem : args.insert_task, found ? "merged" : "not merged", planner.last_plan_seconds() * 1000.0,
               after.operators - before.operators, after.compound_tasks - before.compound_tasks,
               after.unified - before.unified);
    seconds += planner.last_plan_seconds();
  }
  if (!found) {
    fmt::print(info, "Could not find a plan\n");
    exit_code = kNoPlan;
    return;
  }
  bool precedences = args.format == "json" || !args.gantt.empty();
  plan::Plan plan = chimp::search::export_plan(planner, precedences);
  plan.problem = args.problem;
  plan.time_unit = "ms";
  auto counts = chimp::search::count_plan(planner.network());
  if (args.format == "json") {
    fmt::print("{}", plan::plan_json(plan));
  } else {
    fmt::print("Solution found\n");
    print_actions(plan);
  }
  if (args.stats) print_stats(info, planner, counts, seconds);
  if (!args.gantt.empty()) write_file(args.gantt, plan::gantt_svg(plan, args.problem));
  if (!args.tree.empty()) write_file(args.tree, plan::decomposition_dot(plan));
  exit_code = kPlanFound;
  if (args.check) {
    chimp::check::CheckReport report = chimp::check::check_plan(planner);
    for (const std::string& note : report.notes) fmt::print(stderr, "check: note: {}\n", note);
    for (const std::string& p : report.problems) fmt::print(stderr, "check: {}\n", p);
    fmt::print(info, "Check: {} ({} time points, {} temporal constraints, {} preconditions, {} tasks)\n",
               report.ok() ? "passed" : "FAILED", report.temporal_points, report.temporal_constraints,
               report.preconditions_checked, report.tasks_checked);
    if (!report.ok()) exit_code = kCheckFailed;
  }
}

}  // namespace

void add_chimp_command(CLI::App& app) {
  auto args = std::make_shared<ChimpArgs>();
  CLI::App* cmd = app.add_subcommand("chimp", "Plan with CHIMP (hierarchical hybrid meta-CSP planning)");
  cmd->add_option("DOMAIN", args->domain, "CHIMP domain file (.ddl)")->required()->check(CLI::ExistingFile);
  cmd->add_option("PROBLEM", args->problem, "CHIMP problem file (.pdl)")->required()->check(CLI::ExistingFile);
  add_chimp_search_options(*cmd, args->search);
  cmd->add_flag("--check", args->check, "Re-verify the plan independently");
  cmd->add_flag("--stats", args->stats, "Print search and network statistics");
  cmd->add_flag("--trace", args->trace, "Print every meta-value the search tries to stderr");
  add_format_option(*cmd, args->format, {"text", "json"});
  cmd->add_option("--gantt", args->gantt, "Write the earliest-start schedule as SVG");
  cmd->add_option("--tree", args->tree, "Write the decomposition tree as DOT");
  cmd->add_option("--insert-task", args->insert_task, "After planning, add this goal task, e.g. \"move_object(a b)\", and merge it");
  cmd->add_option("--insert-problem", args->insert_problem,
                  "After planning, add this problem's tasks and constraints to the running network and merge them");
  add_limit_options(*cmd, args->limits, "for the search");
  cmd->callback([args] { run_chimp(*args); });
}

}  // namespace sc::cli
