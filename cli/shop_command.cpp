// shopchimp shop FILE... [--problem NAME] [--domain NAME] [--which MODE] [--optimize-cost]
//                [--time-limit S] [--node-limit N] [--memory-limit MB] [--tree]
//                [--format text|lisp|json|ipc] [--stats]
// Loads the files in order as Lisp's `load` would and plans the named problem, or every
// problem defined, with SHOP3's semantics. Exit: 0 plan found, 1 no plan, 2 bad input,
// 3 a limit stopped the search.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "cli/commands.hpp"
#include "cli/shop_output.hpp"
#include "cli/shop_session.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/json_writer.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {
namespace {

struct ShopOptions {
  std::vector<std::string> files;
  std::string problem;
  std::string domain;
  std::string which = "first";
  bool optimize_cost = false;
  double time_limit = 0;
  uint64_t node_limit = 0;
  uint64_t memory_limit = 0;
  bool tree = false;
  std::string format = "text";
  bool stats = false;
};

std::string render(const ShopOptions& o, const std::string& name, const shop::PlanResult& result) {
  if (o.format == "lisp") return lisp_plans(result);
  if (o.format == "text") return text_plans(name, result, o.tree);
  std::string out;
  for (const auto& found : result.plans) {
    plan::Plan p = to_plan_model(found, name);
    out += o.format == "json" ? plan::plan_json(p) : plan::ipc_plan(p);
    if (!out.empty() && out.back() != '\n') out += '\n';
  }
  if (result.plans.empty()) out += o.format == "json" ? "null\n" : fmt::format("; problem {}: no plan\n", name);
  return out;
}

int run(const ShopOptions& o) {
  auto which = shop::PlanOptions::parse_which(o.which);
  if (!which) throw Error(fmt::format("--which: expected first, all, shallowest, all-shallowest, id-first or id-all but found '{}'", o.which));
  shop::PlanOptions options;
  options.which = *which;
  options.optimize_cost = o.optimize_cost;
  options.limits.time_seconds = o.time_limit;
  options.limits.nodes = o.node_limit;
  options.limits.memory_mb = o.memory_limit;
  options.record_tree = o.tree || o.format == "json" || o.format == "ipc";

  auto session = std::make_unique<ShopSession>();
  session->load(o.files);
  int code = kPlanFound;
  for (const shop::Problem* problem : session->select(o.problem)) {
    const std::string name = lisp::SymbolTable::global().name(problem->name);
    const shop::Domain& domain = session->domain_for(*problem, o.domain);
    shop::Planner planner(domain, session->interpreter);
    shop::PlanResult result;
    try {
      result = planner.plan(*problem, options);
    } catch (const LimitReached& e) {
      fmt::print(stderr, "problem {}: search stopped: {}\n", name, e.what());
      code = std::max(code, static_cast<int>(kLimitReached));
      continue;
    }
    fmt::print("{}", render(o, name, result));
    if (o.stats)
      fmt::print("; stats {}: plans {}, expansions {}, inferences {}, {:.6f} s\n", name, result.plans.size(),
                 result.stats.expansions, result.stats.inferences, result.stats.seconds);
    if (result.plans.empty() && code == kPlanFound) code = kNoPlan;
  }
  std::fflush(stdout);
  return code;
}

}  // namespace

void add_shop_command(CLI::App& app) {
  auto opts = std::make_shared<ShopOptions>();
  auto* cmd = app.add_subcommand("shop", "Plan SHOP2/SHOP3 problems (files loaded in order: domain, helpers, problems)");
  cmd->add_option("files", opts->files, "Lisp files defining the domain, helper functions and problems")->required();
  cmd->add_option("--problem", opts->problem, "problem to plan, read like a Lisp symbol (default: every problem in order)");
  cmd->add_option("--domain", opts->domain, "domain to use (as find-plans :domain; default: the problem's, else the last defined)");
  cmd->add_option("--which", opts->which, "first | all | shallowest | all-shallowest | id-first | id-all")->capture_default_str();
  cmd->add_flag("--optimize-cost", opts->optimize_cost, "branch and bound on plan cost");
  cmd->add_option("--time-limit", opts->time_limit, "seconds (0 = none)");
  cmd->add_option("--node-limit", opts->node_limit, "search nodes (0 = none)");
  cmd->add_option("--memory-limit", opts->memory_limit, "resident megabytes (0 = none)");
  cmd->add_flag("--tree", opts->tree, "print the decomposition tree");
  cmd->add_option("--format", opts->format, "text | lisp | json | ipc")
      ->check(CLI::IsMember({"text", "lisp", "json", "ipc"}))
      ->capture_default_str();
  cmd->add_flag("--stats", opts->stats, "print search statistics");
  cmd->callback([opts] { exit_code = run(*opts); });
}

}  // namespace sc::cli
