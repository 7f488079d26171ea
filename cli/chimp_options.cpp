#include "cli/chimp_options.hpp"

#include <fmt/format.h>

#include "chimp/meta/move_duration.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {

namespace {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = std::min(text.find(',', pos), text.size());
    if (comma > pos) out.push_back(text.substr(pos, comma - pos));
    pos = comma + 1;
  }
  return out;
}

constexpr int64_t kDefaultHorizon = ChimpSearchArgs{}.horizon;

}  // namespace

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
                     "CHIMP meta-constraint order, default statevars,resources,guess,moveduration,routes,htn");
  command.add_option("--horizon", args.horizon, "CHIMP temporal horizon in ms (default 3600000)");
  command.add_flag("--no-lookahead", args.no_lookahead,
                   "CHIMP: search without the HTN look-ahead (same plan, for measuring what it saves)");
}

chimp::search::PlannerOptions planner_options(const ChimpSearchArgs& args) {
  chimp::search::PlannerOptions options;
  options.htn_unification = args.unification;
  options.guess_ordering = args.guess_ordering;
  options.route_planning = args.route_planning;
  options.lookahead = !args.no_lookahead;
  if (!args.move_durations.empty()) options.move_durations = chimp::meta::MoveDurationTable::load(args.move_durations);
  if (!args.heuristic.empty()) options.ordering = chimp::heuristics::ValueOrdering::parse(args.heuristic);
  if (!args.meta_order.empty()) options.order = split_list(args.meta_order);
  if (args.horizon <= 0 || args.horizon > chimp::kMaxHorizon)
    throw Error(fmt::format("--horizon: expected a positive number of ms, found {}", args.horizon));
  options.horizon = args.horizon;
  return options;
}

std::string describe(const ChimpSearchArgs& args) {
  std::string out;
  auto add = [&](const std::string& text) { out += (out.empty() ? "" : " ") + text; };
  if (args.unification) add("--htn-unification");
  if (args.guess_ordering) add("--guess-ordering");
  if (args.route_planning) add("--route-planning");
  if (!args.move_durations.empty()) add("--move-durations " + args.move_durations);
  if (!args.heuristic.empty()) add("--heuristic " + args.heuristic);
  if (!args.meta_order.empty()) add("--meta-order " + args.meta_order);
  if (args.horizon != kDefaultHorizon) add(fmt::format("--horizon {}", args.horizon));
  if (args.no_lookahead) add("--no-lookahead");
  return out.empty() ? "defaults" : out;
}

}  // namespace sc::cli
