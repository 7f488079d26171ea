// shopchimp parallelize PLAN --model MODEL [--causal] [--shop FILE... [--problem NAME]]
//                      [--samples N] [--seed S] [--plan N] [--format text|json] [--gantt FILE.svg]
// Post-passes a totally ordered SHOP plan into a partial order and reports the
// earliest-start schedule and its makespan under the execution model (docs/postpass.md):
//   resource-only (the thesis's baseline): orders only actions that would overuse a resource;
//   --causal: also keeps every causal dependency of the plan under the SHOP domain.
// With the SHOP files, the report replays the result in SHOP: its earliest-start order and
// N random linearisations; the resource-only report also counts the causal dependencies it
// dropped.
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "api/shop_session.hpp"
#include "lisp/value.hpp"
#include "plan/execution_model.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/json.hpp"
#include "plan/json_writer.hpp"
#include "plan/plan_reader.hpp"
#include "plan/plan_text.hpp"
#include "plan/postpass.hpp"
#include "plan/schedule.hpp"
#include "shop/causal/order_check.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"

namespace sc::cli {

namespace {

struct ParallelizeOptions {
  std::string plan;
  std::string model;
  bool causal = false;
  std::vector<std::string> shop;  // domain, helpers and problem, loaded in order
  std::string problem;
  size_t samples = 1000;
  uint64_t seed = 1;
  std::string format = "text";
  std::string gantt;
  size_t which = 1;
  SearchLimits limits;
};

// What the replay checks found (only with the SHOP files).
struct Checked {
  shop::OrderCheck order;
  size_t causal_dependencies = 0;  // reduced causal edges
  size_t dropped = 0;              // of those, not implied by the reported order
  std::vector<std::string> bookkeeping;
  plan::CausalOrder causal;  // the causal dependencies alone, with their reasons
};

std::string speedup(const plan::PostpassResult& result) {
  if (result.makespan == 0) return "-";
  return fmt::format("{:.2f}", static_cast<double>(result.serial_makespan) / static_cast<double>(result.makespan));
}

std::string text_report(const plan::PostpassResult& result, const std::optional<Checked>& checked) {
  const plan::Plan& plan = result.plan;
  const std::string& unit = plan.time_unit;
  std::string out = fmt::format(
      "mode: {}\nactions: {}\nserial makespan: {} {}\nparallel makespan: {} {}\nspeed-up: {}\nmax parallelism: {}\n",
      plan.planner == "shop+causal" ? "causal" : "resource-only", plan.actions.size(), result.serial_makespan, unit,
      result.makespan, unit, speedup(result), plan::max_parallelism(plan));
  if (checked) {
    const shop::OrderCheck& c = checked->order;
    out += fmt::format("bookkeeping predicates (not causal): {}\n",
                       checked->bookkeeping.empty() ? "-" : fmt::format("{}", fmt::join(checked->bookkeeping, " ")));
    out += fmt::format("causal dependencies (reduced): {}, not kept by this order: {}\n", checked->causal_dependencies,
                       checked->dropped);
    out += fmt::format("earliest-start order replays in SHOP: {}\n",
                       c.earliest_start_replays ? "yes" : "no (" + c.earliest_start_failure + ")");
    out += fmt::format("random linearisations failing SHOP replay: {} of {}\n", c.failing, c.samples);
    if (c.failing > 0) out += fmt::format("  first failure: {}\n", c.example_failure);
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
  if (checked && !checked->causal.edges.empty()) {
    out += "causal dependencies (by plan position, with an atom that orders them):\n";
    for (size_t k = 0; k < checked->causal.edges.size(); ++k)
      out += fmt::format("  {} -> {}  {}\n", checked->causal.edges[k].first, checked->causal.edges[k].second,
                         checked->causal.reasons[k]);
  }
  return out;
}

std::string json_report(const plan::PostpassResult& result, const std::optional<Checked>& checked) {
  std::string nested;
  for (char c : plan::plan_json(result.plan)) {
    nested += c;
    if (c == '\n') nested += "  ";
  }
  while (!nested.empty() && (nested.back() == ' ' || nested.back() == '\n')) nested.pop_back();
  std::string check = "null";
  if (checked) {
    const shop::OrderCheck& c = checked->order;
    check = fmt::format(
        "{{\"bookkeeping\": {}, \"causal_dependencies\": {}, \"dropped\": {}, \"earliest_start_replays\": {}, "
        "\"samples\": {}, \"failing\": {}}}",
        plan::json_string_array(checked->bookkeeping), checked->causal_dependencies, checked->dropped, c.earliest_start_replays ? "true" : "false", c.samples,
        c.failing);
  }
  return fmt::format(
      "{{\n  \"mode\": \"{}\",\n  \"serial_makespan\": {},\n  \"makespan\": {},\n  \"check\": {},\n  \"plan\": {}\n}}\n",
      result.plan.planner == "shop+causal" ? "causal" : "resource-only", result.serial_makespan, result.makespan, check,
      nested);
}

void run(const ParallelizeOptions& o) {
  if (o.causal && o.shop.empty())
    throw Error("--causal needs the SHOP domain and problem: give them with --shop DOMAIN [HELPERS...] PROBLEM");
  plan::ExecutionModel model = plan::ExecutionModel::load(o.model);
  plan::Plan serial = plan::load_shop_plan(o.plan, o.which);
  plan::PostpassResult result;
  std::optional<Checked> checked;
  if (o.shop.empty()) {
    result = plan::parallelize(serial, model);
  } else {
    auto session = std::make_unique<api::ShopSession>();
    session->load(o.shop);
    auto problems = session->select(o.problem);
    if (problems.size() != 1)
      throw Error(fmt::format("the SHOP files define {} problems: choose one with --problem", problems.size()));
    const shop::Domain& domain = session->domain_for(*problems[0], "");
    shop::PlanReplayer replayer(domain, *problems[0], session->interpreter, serial, o.limits);
    shop::CausalPostpass causal = shop::causal_postpass(replayer, domain, serial, model);
    result = o.causal ? causal.result : plan::parallelize(serial, model);
    checked.emplace();
    checked->order = shop::check_order(replayer, result.plan, o.samples, o.seed);
    checked->causal_dependencies = causal.order.edges.size();
    checked->dropped = plan::count_not_implied(causal.order.edges, plan::Reachability(serial.actions.size(), result.plan.precedences));
    checked->bookkeeping.assign(causal.bookkeeping.begin(), causal.bookkeeping.end());
    checked->causal = causal.order;
  }
  result.plan.problem = serial.problem;
  if (!o.gantt.empty()) {
    plan::Plan serial_timed = serial;
    (void)plan::schedule_serially(serial_timed, model);
    write_file(o.gantt, plan::gantt_comparison_svg({&serial_timed, &result.plan}, o.plan));
  }
  fmt::print("{}", o.format == "json" ? json_report(result, checked) : text_report(result, checked));
  exit_code = kPlanFound;
}

}  // namespace

void add_parallelize_command(CLI::App& app) {
  auto o = std::make_shared<ParallelizeOptions>();
  CLI::App* command = app.add_subcommand(
      "parallelize",
      "Parallelise a totally ordered SHOP plan under an execution model (resource-only as in thesis 3.4.4, or "
      "--causal) and print its earliest-start schedule");
  command->add_option("PLAN", o->plan, "SHOP plan file (oracle .plan or shopchimp output)")->required();
  command->add_option("--model", o->model, "execution model (docs/execution-model.md)")->required();
  command->add_flag("--causal", o->causal, "also keep every causal dependency of the plan (needs --shop)");
  command->add_option("--shop", o->shop,
                      "SHOP domain, helper and problem files, loaded in order: enables the replay checks");
  command->add_option("--problem", o->problem, "SHOP problem (needed when the files define several)");
  command->add_option("--samples", o->samples, "random linearisations replayed by the check (default 1000)");
  command->add_option("--seed", o->seed, "seed of the random linearisations (default 1)");
  command->add_option("--plan", o->which, "which plan of a file holding several (from 1)")->check(CLI::PositiveNumber);
  add_format_option(*command, o->format, {"text", "json"});
  add_limit_options(*command, o->limits, "per replay of the checks");
  command->add_option("--gantt", o->gantt, "write an SVG Gantt chart of the serial and the parallel schedule");
  command->callback([o] { run(*o); });
}

}  // namespace sc::cli
