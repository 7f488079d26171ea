// shopchimp parallelize PLAN --resources MAP [--durations FILE] [--plan N]
//                      [--format text|json] [--gantt FILE.svg]
// The resource post-pass of thesis §3.4.4 on a SHOP plan file: orders only the actions that
// share a resource and reports the earliest-start schedule and its makespan.
#include <fmt/format.h>

#include <memory>
#include <set>

#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/json.hpp"
#include "plan/json_writer.hpp"
#include "plan/plan_reader.hpp"
#include "plan/plan_text.hpp"
#include "plan/postpass.hpp"
#include "plan/resource_map.hpp"
#include "plan/schedule.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {

namespace {

struct ParallelizeOptions {
  std::string plan;
  std::string resources;
  std::string durations;
  std::string format = "text";
  std::string gantt;
  size_t which = 1;
};

std::string speedup(const plan::PostpassResult& result) {
  if (result.makespan == 0) return "-";
  return fmt::format("{:.2f}", static_cast<double>(result.serial_makespan) /
                                   static_cast<double>(result.makespan));
}

std::string text_report(const plan::PostpassResult& result, const plan::ResourceMap& map) {
  const plan::Plan& plan = result.plan;
  std::string out = fmt::format(
      "actions: {}\nserial makespan: {}\nparallel makespan: {}\nspeed-up: {}\nmax parallelism: {}\n",
      plan.actions.size(), result.serial_makespan, result.makespan, speedup(result),
      plan::max_parallelism(plan));
  std::set<std::string> unmapped;
  for (const auto& action : plan.actions)
    if (!map.knows(action)) unmapped.insert(action.name);
  if (!unmapped.empty()) {
    out += "not in the resource map (assumed parallel to everything):";
    for (const auto& name : unmapped) out += " " + name;
    out += "\n";
  }
  out += "schedule (earliest start, earliest end, action, resources):\n";
  for (const auto& action : plan.actions) {
    std::string resources;
    for (const auto& r : action.resources) resources += (resources.empty() ? "" : ",") + r;
    out += fmt::format("  {:>6} {:>6}  {}  {}\n", action.time->earliest_start, action.time->earliest_end,
                       plan::action_text(action), resources.empty() ? "-" : resources);
  }
  out += "precedences (transitive reduction, by plan position):\n";
  for (const auto& [from, to] : plan.precedences) out += fmt::format("  {} -> {}\n", from, to);
  return out;
}

std::string json_report(const plan::PostpassResult& result) {
  std::string nested;
  for (char c : plan::plan_json(result.plan)) {
    nested += c;
    if (c == '\n') nested += "  ";
  }
  while (!nested.empty() && (nested.back() == ' ' || nested.back() == '\n')) nested.pop_back();
  return fmt::format("{{\n  \"serial_makespan\": {},\n  \"makespan\": {},\n  \"plan\": {}\n}}\n",
                     result.serial_makespan, result.makespan, nested);
}

void run(const ParallelizeOptions& options) {
  plan::ResourceMap map = plan::ResourceMap::load(options.resources);
  if (!options.durations.empty()) map.load_durations(options.durations);
  plan::Plan serial = plan::load_shop_plan(options.plan, options.which);
  plan::PostpassResult result = plan::parallelize(serial, map);
  if (!options.gantt.empty()) {
    // The serial plan with the same resources and durations, for the picture above it.
    plan::Plan serial_timed = result.plan;
    serial_timed.planner = "shop";
    plan::schedule_serially(serial_timed, [&](const plan::Action& a) { return map.duration_of(a); });
    write_file(options.gantt, plan::gantt_comparison_svg({&serial_timed, &result.plan}, options.plan));
  }
  fmt::print("{}", options.format == "json" ? json_report(result) : text_report(result, map));
  exit_code = kPlanFound;
}

}  // namespace

void add_parallelize_command(CLI::App& app) {
  auto options = std::make_shared<ParallelizeOptions>();
  CLI::App* command = app.add_subcommand(
      "parallelize",
      "Parallelise a totally ordered SHOP plan by shared resources (thesis 3.4.4) and print its "
      "earliest-start schedule");
  command->add_option("PLAN", options->plan, "SHOP plan file (oracle .plan or shopchimp output)")
      ->required();
  command
      ->add_option("--resources", options->resources,
                   "resource map: lines 'operator resource1,resource2 [duration]', '-' for none, "
                   "'$N' = argument N, '#' comments")
      ->required();
  command->add_option("--durations", options->durations,
                      "durations file: lines 'operator duration' (override the map)");
  command->add_option("--plan", options->which, "which plan of a file holding several (from 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--format", options->format, "output format")
      ->check(CLI::IsMember({"text", "json"}));
  command->add_option("--gantt", options->gantt,
                      "write an SVG Gantt chart of the serial and the parallel schedule");
  command->callback([options] { run(*options); });
}

}  // namespace sc::cli
