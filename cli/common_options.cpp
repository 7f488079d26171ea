#include "cli/common_options.hpp"

#include <fmt/format.h>

#include "cli/commands.hpp"

namespace sc::cli {

void add_limit_options(CLI::App& command, SearchLimits& limits, const std::string& scope, bool with_nodes) {
  command.add_option("--time-limit", limits.time_seconds, fmt::format("seconds {} (0 = none)", scope))
      ->check(kLimitValue);
  if (with_nodes)
    command.add_option("--node-limit", limits.nodes, fmt::format("search nodes {} (0 = none)", scope))
        ->check(kLimitValue);
  command.add_option("--memory-limit", limits.memory_mb,
                     fmt::format("resident megabytes {} (0 = half the machine's memory)", scope))
      ->check(kLimitValue);
}

void add_format_option(CLI::App& command, std::string& format, const std::vector<std::string>& formats,
                       const std::string& what) {
  std::string names;
  for (const std::string& f : formats) names += (names.empty() ? "" : " | ") + f;
  command.add_option("--format", format, what.empty() ? names : names + " (" + what + ")")
      ->check(CLI::IsMember(formats));
}

}  // namespace sc::cli
