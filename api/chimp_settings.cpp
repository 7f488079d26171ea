#include "api/chimp_settings.hpp"

#include <fmt/format.h>

#include "chimp/meta/move_duration.hpp"
#include "support/diagnostic.hpp"

namespace sc::api {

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

constexpr int64_t kDefaultHorizon = shopchimp::ChimpOptions{}.horizon;

}  // namespace

chimp::search::PlannerOptions planner_options(const shopchimp::ChimpOptions& args) {
  chimp::search::PlannerOptions options;
  options.htn_unification = args.unification;
  options.guess_ordering = args.guess_ordering;
  options.route_planning = args.route_planning;
  options.lookahead = !args.no_lookahead;
  options.forward_check = !args.no_forward_check;
  options.refutation_memo = !args.no_refutation_memo;
  options.merge_supports = !args.no_merge_supports;
  options.probe_limit = args.probe_limit;
  options.drop_ended_supports = !args.keep_ended_supports;
  options.backjump = args.backjump;
  options.restart_unit = args.restarts;
  options.serial_goal_runs = !args.no_serial_restarts;
  options.first_run_budget = args.first_run_budget;
  if (!args.move_durations.empty()) options.move_durations = chimp::meta::MoveDurationTable::load(args.move_durations);
  if (!args.heuristic.empty()) options.ordering = chimp::heuristics::ValueOrdering::parse(args.heuristic);
  if (!args.meta_order.empty()) options.order = split_list(args.meta_order);
  if (args.horizon <= 0 || args.horizon > chimp::kMaxHorizon)
    throw Error(fmt::format("--horizon: expected a positive number of ms, found {}", args.horizon));
  options.horizon = args.horizon;
  return options;
}

std::string describe(const shopchimp::ChimpOptions& args) {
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
  if (args.no_forward_check) add("--no-forward-check");
  if (args.no_refutation_memo) add("--no-refutation-memo");
  if (args.no_merge_supports) add("--no-merge-supports");
  if (args.probe_limit != shopchimp::ChimpOptions{}.probe_limit) add(fmt::format("--probe-limit {}", args.probe_limit));
  if (args.keep_ended_supports) add("--keep-ended-supports");
  if (args.backjump) add("--backjump");
  if (args.restarts != shopchimp::ChimpOptions{}.restarts) add(fmt::format("--restarts {}", args.restarts));
  if (args.no_serial_restarts) add("--no-serial-restarts");
  if (args.first_run_budget != shopchimp::ChimpOptions{}.first_run_budget)
    add(fmt::format("--first-run-budget {}", args.first_run_budget));
  return out.empty() ? "defaults" : out;
}

}  // namespace sc::api
