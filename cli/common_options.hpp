#pragma once
// Options every planning subcommand shares, registered in one place so that their names,
// checks and help read the same everywhere: the search limits and the output format.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "support/limits.hpp"

namespace sc::cli {

// --time-limit SECONDS, --node-limit NODES, --memory-limit MB into `limits`, each a finite
// number >= 0 (0 = none; for memory: half the machine's memory). `scope` says what one limit
// covers, e.g. "per search" or "per pipeline and problem", for the help text. Work that
// counts no nodes (a translation) leaves --node-limit out.
void add_limit_options(CLI::App& command, SearchLimits& limits, const std::string& scope, bool with_nodes = true);

// --format, one of `formats` (the first is the default the caller initialised `format`
// with); `what` explains the formats in the help text, e.g. "json: one document".
void add_format_option(CLI::App& command, std::string& format, const std::vector<std::string>& formats,
                       const std::string& what = "");

}  // namespace sc::cli
