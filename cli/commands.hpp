#pragma once
// Each subcommand lives in cli/<name>_command.cpp and registers itself on the app.
// A registered callback returns the process exit code through `sc::cli::exit_code`.
#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace sc::cli {

// Exit codes shared by all subcommands (README lists them): a plan; no plan exists; bad
// input, usage or output that could not be written; a time, node or memory limit stopped the
// search; chimp --check found the plan it printed wrong; an internal error (a bug).
enum ExitCode : int { kPlanFound = 0, kNoPlan = 1, kBadInput = 2, kLimitReached = 3, kCheckFailed = 4, kInternalError = 5 };

// The code a subcommand's callback sets; main returns it.
inline int exit_code = kPlanFound;

// --time-limit, --node-limit, --memory-limit: a finite number >= 0 (0 = the default). NaN,
// infinities and negative numbers are usage errors, not "no limit".
inline const CLI::Validator kLimitValue(
    [](std::string& text) -> std::string {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || value < 0)
        return "expected a finite number >= 0 but found '" + text + "'";
      return {};
    },
    "NUMBER>=0");

// An option naming a file to write: the empty string is a usage error.
inline const CLI::Validator kNonEmptyPath(
    [](std::string& text) -> std::string { return text.empty() ? "expected a file path but found ''" : std::string{}; },
    "PATH");

void add_parallelize_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_chimp_command(CLI::App& app);
void add_shop_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_translate_command(CLI::App& app);
void add_generate_command(CLI::App& app);

}  // namespace sc::cli
