// shopchimp validate DOMAIN PROBLEM PLAN [--problem NAME] [--domain NAME] [--load FILE]...
//                   [--steps-only] [--orders N] [--seed S] [--plan K]
//                   [--time-limit S] [--node-limit N] [--memory-limit MB]
// Checks a plan against a SHOP2 domain and problem (docs/validate.md). By default the plan
// must be a decomposition of the problem's tasks: SHOP's search, guided by the plan's steps.
// --steps-only only replays the steps from the initial state. The plan may be in any format
// shopchimp writes (text, Lisp, JSON, IPC), CHIMP JSON plans included; a partially ordered
// plan is checked in earliest-start order and, with --orders N, in N random orders
// consistent with its precedences and time windows.
// Exit: 0 valid (in every order checked), 1 invalid, 2 bad input, 3 a limit stopped the check.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/hddl_input.hpp"
#include "cli/plan_actions.hpp"
#include "cli/shop_session.hpp"
#include "lisp/printer.hpp"
#include "plan/linearize.hpp"
#include "plan/plan_file.hpp"
#include "shop/engine/planner.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"
#include "translators/plan_mapping.hpp"

namespace sc::cli {
namespace {

struct ValidateOptions {
  std::string domain_file;
  std::string problem_file;
  std::string plan_file;
  std::vector<std::string> helpers;
  std::string problem;
  std::string domain;
  bool steps_only = false;
  size_t orders = 0;
  uint64_t seed = 1;
  size_t which = 1;
  SearchLimits limits;
};

// The outcome of one order: empty when valid, else the message lines.
struct Verdict {
  bool ok = true;
  std::string summary;  // "decomposition of 12 steps, cost 12.0" or why not
  std::vector<std::string> details;
};

Verdict replay(shop::Planner& planner, const shop::Problem& problem, const std::vector<lisp::Value>& actions,
               const SearchLimits& limits) {
  const shop::ReplayResult r = planner.replay(problem, actions, limits);
  if (r.ok) return {true, fmt::format("{} steps, cost {}", actions.size(), lisp::print(r.total_cost)), {}};
  return {false, fmt::format("step {} {}: {}", r.failed_step + 1, lisp::print(actions[r.failed_step]), r.reason), {}};
}

Verdict decompose(shop::Planner& planner, const shop::Problem& problem, const std::vector<lisp::Value>& actions,
                  const SearchLimits& limits, bool internal_steps) {
  const shop::VerifyResult r = planner.verify(problem, actions, limits, internal_steps);
  if (r.ok) {
    return {true, fmt::format("a decomposition of the problem's tasks, {} steps, cost {}", actions.size(),
                              lisp::print(r.plan.total_cost)),
            {}};
  }
  Verdict v{false, "", r.reasons};
  v.summary = fmt::format("no decomposition of the problem's tasks yields this plan (the deepest search path "
                          "reproduced the first {} of its {} steps)",
                          r.matched, actions.size());
  return v;
}

void print_verdict(const std::string& label, const Verdict& v) {
  fmt::print("{}{}: {}\n", label, v.ok ? "valid" : "invalid", v.summary);
  for (const auto& d : v.details) fmt::print("  {}\n", d);
}

int run(const ValidateOptions& o) {
  if (auto hddl = hddl_files({o.domain_file, o.problem_file})) return validate_hddl(*hddl, o.plan_file, o.steps_only, o.limits);
  auto session = std::make_unique<ShopSession>();
  std::vector<std::string> files{o.domain_file};
  files.insert(files.end(), o.helpers.begin(), o.helpers.end());
  files.push_back(o.problem_file);
  session->load(files, o.limits);  // a helper file holding (loop) stops at the limit too
  auto problems = session->select(o.problem);
  if (problems.size() != 1)
    throw Error(fmt::format("{} defines {} problems: choose one with --problem", o.problem_file, problems.size()));
  const shop::Problem& problem = *problems[0];
  const shop::Domain& domain = session->domain_for(problem, o.domain);

  plan::PlanFormat format = plan::PlanFormat::Shop;
  plan::Plan plan = plan::load_plan_file(o.plan_file, o.which, &format);
  // A CHIMP plan of a translated domain: its negation-check helpers and the arguments the
  // translation appended to operator heads are not SHOP2's (translators/plan_mapping.hpp).
  if (plan.planner == "chimp") plan = translators::to_shop_plan(plan, domain);
  // The IPC format writes operator names without their '!' and leaves out SHOP's internal
  // !! operators (plan/ipc_writer.hpp).
  const bool internal_steps = format != plan::PlanFormat::Ipc;
  if (!internal_steps)
    for (auto& a : plan.actions) a.name = "!" + a.name;
  const std::vector<lisp::Value> listed = lisp_actions(plan, o.plan_file);
  // A plan without times or precedences is totally ordered as listed.
  const bool partial = !plan.precedences.empty() || (!plan.actions.empty() && plan.actions.front().time.has_value());
  if (!partial)
    for (size_t i = 1; i < plan.actions.size(); ++i) plan.precedences.emplace_back(static_cast<int>(i - 1), static_cast<int>(i));

  std::vector<std::vector<int>> orders{plan::earliest_start_order(plan)};
  for (auto& order : plan::random_linearisations(plan, o.orders, o.seed)) orders.push_back(std::move(order));

  shop::Planner planner(domain, session->interpreter);
  std::vector<std::vector<int>> checked;  // distinct orders, each checked once
  size_t invalid = 0;
  for (size_t k = 0; k < orders.size(); ++k) {
    if (std::find(checked.begin(), checked.end(), orders[k]) != checked.end()) continue;
    checked.push_back(orders[k]);
    std::vector<lisp::Value> actions;
    for (int i : orders[k]) actions.push_back(listed[static_cast<size_t>(i)]);
    const Verdict v = o.steps_only ? replay(planner, problem, actions, o.limits) : decompose(planner, problem, actions, o.limits, internal_steps);
    if (!v.ok) ++invalid;
    if (orders.size() == 1) print_verdict("", v);
    else if (!v.ok || k == 0) print_verdict(k == 0 ? "earliest-start order: " : fmt::format("order {}: ", k), v);
  }
  if (orders.size() > 1) {
    fmt::print("{}: {} of {} distinct orders ({} drawn, seed {}) {}\n", invalid == 0 ? "valid" : "invalid",
               checked.size() - invalid, checked.size(), o.orders, o.seed,
               o.steps_only ? "replay" : "are decompositions of the problem's tasks");
  }
  return invalid == 0 ? kPlanFound : kNoPlan;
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
  cmd->add_flag("--steps-only", opts->steps_only, "only replay the steps from the initial state (no decomposition)");
  cmd->add_option("--orders", opts->orders, "also check N random orders consistent with the plan's precedences and time windows");
  cmd->add_option("--seed", opts->seed, "seed of the random orders (default 1)");
  cmd->add_option("--plan", opts->which, "which plan of a file that holds several (from 1)");
  add_limit_options(*cmd, opts->limits, "per order checked");
  cmd->callback([opts] { exit_code = run(*opts); });
}

}  // namespace sc::cli
