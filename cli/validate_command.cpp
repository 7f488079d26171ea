// shopchimp validate DOMAIN PROBLEM PLAN [--problem NAME] [--domain NAME] [--load FILE]...
//                   [--steps-only] [--orders N] [--seed S] [--plan K] [--stats] [--no-hint]
//                   [--time-limit S] [--node-limit N] [--memory-limit MB]
// Checks a plan against a SHOP2 domain and problem (docs/validate.md). By default the plan
// must be a decomposition of the problem's tasks: SHOP's search, guided by the plan's steps.
// --steps-only only replays the steps from the initial state. The plan may be in any format
// shopchimp writes (text, Lisp, JSON, IPC), CHIMP JSON plans included; a partially ordered
// plan is checked in earliest-start order and, with --orders N, in N random orders
// consistent with its precedences and time windows.
// Exit: 0 valid (in every order checked), 1 invalid, 2 bad input, 3 a limit stopped the check.
#include <fmt/format.h>

#include <memory>

#include "api/plan_validation.hpp"
#include "api/shop_session.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/hddl_input.hpp"
#include "plan/plan_file.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {
namespace {

struct ValidateOptions {
  std::string domain_file;
  std::string problem_file;
  std::string plan_file;
  std::vector<std::string> helpers;
  std::string problem;
  std::string domain;
  size_t which = 1;
  bool stats = false;
  bool no_hint = false;
  shopchimp::ValidateOptions check;
};

void print_verdict(const std::string& label, const shopchimp::OrderVerdict& v) {
  fmt::print("{}{}: {}\n", label, v.valid ? "valid" : "invalid", v.summary);
  for (const auto& d : v.details) fmt::print("  {}\n", d);
}

int run(const ValidateOptions& o) {
  if (auto hddl = hddl_files({o.domain_file, o.problem_file})) return validate_hddl(*hddl, o.plan_file, o.check.steps_only, o.check.limits);
  auto session = std::make_unique<api::ShopSession>();
  std::vector<std::string> files{o.domain_file};
  files.insert(files.end(), o.helpers.begin(), o.helpers.end());
  files.push_back(o.problem_file);
  session->load(files, o.check.limits);  // a helper file holding (loop) stops at the limit too
  auto problems = session->select(o.problem);
  if (problems.size() != 1)
    throw Error(fmt::format("{} defines {} problems: choose one with --problem", o.problem_file, problems.size()));
  const shop::Problem& problem = *problems[0];
  const shop::Domain& domain = session->domain_for(problem, o.domain);

  shopchimp::ValidateOptions check = o.check;
  check.tree_hint = !o.no_hint;
  plan::PlanFormat format = plan::PlanFormat::Shop;
  plan::Plan plan = plan::load_plan_file(o.plan_file, o.which, &format);
  const shopchimp::Validation result =
      api::validate_plan(domain, problem, session->interpreter, std::move(plan), format, o.plan_file, check);
  size_t invalid = 0;
  uint64_t nodes = 0;
  for (const auto& v : result.checked) {
    if (!v.valid) ++invalid;
    nodes += v.nodes;
    if (result.orders_considered == 1) print_verdict("", v);
    else if (!v.valid || v.order == 0) print_verdict(v.order == 0 ? "earliest-start order: " : fmt::format("order {}: ", v.order), v);
  }
  if (result.orders_considered > 1) {
    fmt::print("{}: {} of {} distinct orders ({} drawn, seed {}) {}\n", invalid == 0 ? "valid" : "invalid",
               result.checked.size() - invalid, result.checked.size(), o.check.orders, o.check.seed,
               o.check.steps_only ? "replay" : "are decompositions of the problem's tasks");
  }
  if (o.stats) fmt::print("search nodes: {} in {} orders\n", nodes, result.checked.size());
  return result.valid ? kPlanFound : kNoPlan;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto opts = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand("validate", "Check that a plan is a decomposition of a SHOP2 problem (or, with --steps-only, that its steps replay)");
  cmd->add_option("domain", opts->domain_file, "SHOP2 domain file")->required();
  cmd->add_option("problem", opts->problem_file, "SHOP2 problem file")->required();
  cmd->add_option("plan", opts->plan_file, "plan file: text, Lisp, JSON (SHOP or CHIMP) or IPC")->required();
  cmd->add_option("--load", opts->helpers, "helper Lisp files loaded after the domain");
  cmd->add_option("--problem", opts->problem, "problem name when the file defines several");
  cmd->add_option("--domain", opts->domain, "domain name (default: the problem's, else the last defined)");
  cmd->add_flag("--steps-only", opts->check.steps_only, "only replay the steps from the initial state (no decomposition)");
  cmd->add_option("--orders", opts->check.orders, "also check N random orders consistent with the plan's precedences and time windows");
  cmd->add_option("--seed", opts->check.seed, "seed of the random orders (default 1)");
  cmd->add_flag("--no-hint", opts->no_hint,
                "do not let the plan's decomposition tree (CHIMP's) order the check's choices (same verdict, to measure)");
  cmd->add_flag("--stats", opts->stats, "print the decomposition check's search nodes (summed over the orders)");
  cmd->add_option("--plan", opts->which, "which plan of a file that holds several (from 1)");
  add_limit_options(*cmd, opts->check.limits, "per order checked");
  cmd->callback([opts] { exit_code = run(*opts); });
}

}  // namespace sc::cli
