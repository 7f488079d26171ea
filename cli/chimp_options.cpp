#include "cli/chimp_options.hpp"

namespace sc::cli {

void add_chimp_search_options(CLI::App& command, ChimpSearchArgs& args) {
  command.add_flag("--htn-unification", args.unification, "CHIMP: unify tasks with already planned ones");
  command.add_flag("--guess-ordering", args.guess_ordering, "CHIMP: guess an order of the top-level tasks");
  command.add_flag("--route-planning", args.route_planning, "CHIMP: expand navigate tasks by shortest paths (DWR)");
  command.add_option("--move-durations", args.move_durations, "CHIMP: table of minimal !move_base durations (TSV)")
      ->check(CLI::ExistingFile);
  command.add_option("--heuristic", args.heuristic,
                     "CHIMP value ordering, e.g. unify,deepest,weight,newest (also fewestsubs, earliest, oldest, "
                     "shallowest)");
  command.add_option("--meta-order", args.meta_order,
                     "CHIMP meta-constraint order, default statevars,resources,guess,moveduration,routes,htn,ground");
  command.add_option("--horizon", args.horizon, "CHIMP temporal horizon in ms (default 3600000)");
  command.add_flag("--no-lookahead", args.no_lookahead,
                   "CHIMP: search without the HTN look-ahead (same plan, for measuring what it saves)");
  command.add_flag("--no-forward-check", args.no_forward_check,
                   "CHIMP: search without the HTN forward check (same plan, for measuring what it saves)");
  command.add_flag("--no-refutation-memo", args.no_refutation_memo,
                   "CHIMP: retry meta-values already rejected above (same plan, for measuring what the memo saves)");
  command.add_flag("--no-merge-supports", args.no_merge_supports,
                   "CHIMP: also offer meta-values that differ only in an interchangeable precondition fluent (same "
                   "plan, for measuring what merging them saves)");
  command.add_option("--probe-limit", args.probe_limit,
                     "CHIMP forward check: a task that can gain no value is probed when at most this many of its "
                     "values apply (each must leave every other task a value; same plan; 0 = never)");
  command.add_flag("--keep-ended-supports", args.keep_ended_supports,
                   "CHIMP: also offer meta-values whose precondition fluent the network already ends before the task "
                   "may start (they are rejected when tried; for measuring what leaving them out saves)");
  command.add_flag("--backjump", args.backjump,
                   "CHIMP: jump back along conflict sets instead of backtracking chronologically (may change the "
                   "first plan; off by default: slower on the translated restaurant domain)");
  command.add_option("--restarts", args.restarts,
                     "CHIMP: restart the search from the root when a run has had its budget of failed nodes "
                     "(the first run --first-run-budget, then N times the Luby sequence), breaking ties among "
                     "equally ranked values differently each run; default 16, 0 = never restart")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1'000'000'000}));
  command.add_option("--first-run-budget", args.first_run_budget,
                     "CHIMP with restarts: the first run may have this many failed nodes before the first restart, "
                     "if more than the unit (default 256; a problem whose first run stays within it gets the plan "
                     "it gets without restarts)")
      ->check(CLI::Range(uint64_t{0}, uint64_t{1'000'000'000}));
  command.add_flag("--no-serial-restarts", args.no_serial_restarts,
                   "CHIMP with restarts: every run only breaks ties differently (by default every fourth run "
                   "plans the top-level tasks one after another, in another goal order each time)");
}

}  // namespace sc::cli
