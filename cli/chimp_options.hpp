#pragma once
// The CHIMP search options (thesis configuration flags: unification, guess-ordering, route
// planning, move durations, value ordering, meta-constraint order, horizon, look-ahead),
// registered alike on `chimp` and on `compare`, whose CHIMP pipelines plan with them.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>

#include "chimp/search/planner.hpp"

namespace sc::cli {

struct ChimpSearchArgs {
  bool unification = false;
  bool guess_ordering = false;
  bool route_planning = false;
  bool no_lookahead = false;
  std::string move_durations;
  std::string heuristic;
  std::string meta_order;
  int64_t horizon = 3'600'000;
};

void add_chimp_search_options(CLI::App& command, ChimpSearchArgs& args);

// The planner options the flags ask for (limits and trace left at their defaults). sc::Error
// for a horizon out of range, an unreadable move-duration table or an unknown heuristic.
chimp::search::PlannerOptions planner_options(const ChimpSearchArgs& args);

// The flags given, as they would be typed ("--guess-ordering --horizon 600000"), or
// "defaults": what a campaign records in its settings and report.
std::string describe(const ChimpSearchArgs& args);

}  // namespace sc::cli
