#pragma once
// Each subcommand lives in cli/<name>_command.cpp and registers itself on the app.
// A registered callback returns the process exit code through `sc::cli::exit_code`.
#include <CLI/CLI.hpp>

namespace sc::cli {

// Exit codes shared by all subcommands.
enum ExitCode : int { kPlanFound = 0, kNoPlan = 1, kBadInput = 2, kLimitReached = 3 };

// The code a subcommand's callback sets; main returns it.
inline int exit_code = kPlanFound;

void add_parallelize_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_chimp_command(CLI::App& app);
void add_shop_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_translate_command(CLI::App& app);
void add_generate_command(CLI::App& app);

}  // namespace sc::cli
