#pragma once
// The CHIMP search options (thesis configuration flags: unification, guess-ordering, route
// planning, move durations, value ordering, meta-constraint order, horizon, look-ahead),
// registered alike on `chimp` and on `compare`, whose CHIMP pipelines plan with them.
#include <CLI/CLI.hpp>

#include "api/chimp_settings.hpp"

namespace sc::cli {

// The flags fill the library API's options; planner_options() and describe() are the API's.
using ChimpSearchArgs = shopchimp::ChimpOptions;
using api::describe;
using api::planner_options;

void add_chimp_search_options(CLI::App& command, ChimpSearchArgs& args);

}  // namespace sc::cli
