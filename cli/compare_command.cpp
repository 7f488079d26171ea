// shopchimp compare [--shop-domain FILE... --shop-problem FILE --resources MAP
//                    [--durations FILE] [--problem NAME] [--shop-ms-per-unit N]]
//                   [--chimp-domain DDL --chimp-problem PDL] [--format text|markdown|json]
//                   [--gantt FILE.svg] [--time-limit S]
// Side by side on one problem: SHOP's totally ordered plan (scheduled serially with the
// resource map's durations), the same plan after the resource post-pass, and CHIMP's plan.
// Prints plan length, makespan, lanes, maximal parallelism and cost of each, and with
// --gantt draws them stacked on one time axis. The SHOP plans' time unit is the map's
// (--shop-ms-per-unit converts it to CHIMP's ms; the table names the units).
#include <fmt/format.h>

#include <memory>

#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "cli/commands.hpp"
#include "cli/output_file.hpp"
#include "cli/shop_output.hpp"
#include "cli/shop_session.hpp"
#include "plan/compare.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/postpass.hpp"
#include "plan/resource_map.hpp"
#include "plan/schedule.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> shop_domain;  // domain and helper files, loaded in order
  std::string shop_problem;
  std::string problem;
  std::string resources;
  std::string durations;
  std::string shop_time_unit;
  int64_t shop_ms_per_unit = 0;
  std::string chimp_domain;
  std::string chimp_problem;
  std::string format = "text";
  std::string gantt;
  double time_limit = 0;
};

// The first SHOP plan of the problem, or nullopt when SHOP finds none.
std::optional<plan::Plan> shop_plan(const CompareOptions& o) {
  auto session = std::make_unique<ShopSession>();
  std::vector<std::string> files = o.shop_domain;
  files.push_back(o.shop_problem);
  session->load(files);
  auto problems = session->select(o.problem);
  if (problems.empty()) throw Error("the SHOP files define no problem");
  if (problems.size() > 1 && o.problem.empty())
    throw Error(fmt::format("the SHOP files define {} problems: choose one with --problem", problems.size()));
  const shop::Problem& problem = *problems.front();
  shop::Planner planner(session->domain_for(problem, ""), session->interpreter);
  shop::PlanOptions options;
  options.record_tree = true;
  options.limits.time_seconds = o.time_limit;
  shop::PlanResult result = planner.plan(problem, options);
  if (result.plans.empty()) return std::nullopt;
  return to_plan_model(result.plans.front(), lisp::SymbolTable::global().name(problem.name));
}

std::optional<plan::Plan> chimp_plan(const CompareOptions& o) {
  chimp::Domain domain = chimp::load_domain(o.chimp_domain);
  chimp::Problem problem = chimp::load_problem(o.chimp_problem, domain);
  chimp::search::PlannerOptions options;
  options.limits.time_seconds = o.time_limit;
  chimp::search::Planner planner(domain, problem, options);
  if (!planner.plan()) return std::nullopt;
  plan::Plan plan = chimp::search::export_plan(planner, true);
  if (plan.time_unit.empty()) plan.time_unit = "ms";
  return plan;
}

void run(const CompareOptions& o) {
  bool with_shop = !o.shop_domain.empty() || !o.shop_problem.empty();
  bool with_chimp = !o.chimp_domain.empty() || !o.chimp_problem.empty();
  if (!with_shop && !with_chimp)
    throw Error("nothing to compare: give --shop-domain/--shop-problem and/or --chimp-domain/--chimp-problem");
  if (with_shop && (o.shop_domain.empty() || o.shop_problem.empty()))
    throw Error("SHOP needs both --shop-domain and --shop-problem");
  if (with_shop && o.resources.empty())
    throw Error("SHOP needs --resources (the post-pass's operator -> resources map)");
  if (with_chimp && (o.chimp_domain.empty() || o.chimp_problem.empty()))
    throw Error("CHIMP needs both --chimp-domain and --chimp-problem");

  std::vector<plan::Plan> plans;
  std::vector<std::string> missing;
  if (with_shop) {
    plan::ResourceMap map = plan::ResourceMap::load(o.resources);
    if (!o.durations.empty()) map.load_durations(o.durations);
    if (auto serial = shop_plan(o)) {
      plan::PostpassResult parallel = plan::parallelize(*serial, map);
      parallel.plan.time_unit = o.shop_time_unit;
      plan::Plan serial_timed = parallel.plan;  // same resources, one action at a time
      serial_timed.planner = "shop";
      plan::schedule_serially(serial_timed, [&](const plan::Action& a) { return map.duration_of(a); });
      if (o.shop_ms_per_unit > 0) {
        plan::scale_times(serial_timed, o.shop_ms_per_unit, "ms");
        plan::scale_times(parallel.plan, o.shop_ms_per_unit, "ms");
      }
      plans.push_back(std::move(serial_timed));
      plans.push_back(std::move(parallel.plan));
    } else {
      missing.emplace_back("shop");
    }
  }
  if (with_chimp) {
    if (auto plan = chimp_plan(o))
      plans.push_back(std::move(*plan));
    else
      missing.emplace_back("chimp");
  }

  std::vector<plan::PlanSummary> rows;
  for (const auto& plan : plans) rows.push_back(plan::summarize(plan));
  if (o.format == "json")
    fmt::print("{}", plan::comparison_json(rows));
  else
    fmt::print("{}", o.format == "markdown" ? plan::comparison_markdown(rows) : plan::comparison_text(rows));
  for (const auto& planner : missing) fmt::print(stderr, "{}: no plan found\n", planner);
  if (!o.gantt.empty()) {
    std::vector<const plan::Plan*> pictured;
    for (const auto& plan : plans) pictured.push_back(&plan);
    write_file(o.gantt, plan::gantt_comparison_svg(pictured, plans.empty() ? "" : plans.front().problem));
  }
  exit_code = missing.empty() ? kPlanFound : kNoPlan;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "Compare SHOP's serial plan, its resource post-pass and CHIMP's plan of one problem");
  command->add_option("--shop-domain", o->shop_domain, "SHOP domain file(s), then helper files, loaded in order");
  command->add_option("--shop-problem", o->shop_problem, "SHOP problem file, loaded after the domain");
  command->add_option("--problem", o->problem, "SHOP problem to plan (needed when the files define several)");
  command->add_option("--resources", o->resources, "post-pass resource map (see `parallelize --help`)");
  command->add_option("--durations", o->durations, "durations file overriding the map's");
  command->add_option("--shop-time-unit", o->shop_time_unit, "label of the map's duration unit, e.g. s");
  command->add_option("--shop-ms-per-unit", o->shop_ms_per_unit,
                      "convert the map's durations to ms (e.g. 1000 for seconds) for one axis with CHIMP")
      ->check(CLI::PositiveNumber);
  command->add_option("--chimp-domain", o->chimp_domain, "CHIMP domain (.ddl)");
  command->add_option("--chimp-problem", o->chimp_problem, "CHIMP problem (.pdl)");
  command->add_option("--format", o->format, "text | markdown | json")
      ->check(CLI::IsMember({"text", "markdown", "json"}));
  command->add_option("--gantt", o->gantt, "write the plans' Gantt charts, stacked, to this SVG file");
  command->add_option("--time-limit", o->time_limit, "seconds per planner (0 = none)")->check(kLimitValue);
  command->callback([o] { run(*o); });
}

}  // namespace sc::cli
