// shopchimp validate DOMAIN PROBLEM PLAN [--problem NAME] [--domain NAME] [--load FILE]...
//                   [--time-limit S] [--memory-limit MB]
// Replays a plan (one ground operator per line, optionally followed by its cost, ';' comment
// lines; or the list find-plans returns) from the problem's initial state and reports the
// first operator that cannot be applied, with the reason. Exit: 0 valid, 1 invalid, 2 bad input,
// 3 a limit stopped the replay (a precondition's helper code that does not finish).
#include <fmt/format.h>

#include <memory>

#include "cli/commands.hpp"
#include "cli/shop_session.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "shop/engine/planner.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"

namespace sc::cli {
namespace {

struct ValidateOptions {
  std::string domain_file;
  std::string problem_file;
  std::string plan_file;
  std::vector<std::string> helpers;
  std::string problem;
  std::string domain;
  SearchLimits limits;
};

bool is_action(lisp::Value v) { return v.is_cons() && lisp::car(v).is_symbol() && !lisp::car(v).is_nil(); }

// The ground actions of a plan file: action forms in order, numbers (costs) skipped; a form
// that is a list of plans (find-plans output) contributes its first plan.
std::vector<lisp::Value> read_plan_actions(const std::string& path) {
  std::vector<lisp::Value> actions;
  for (const auto& form : parsers::read_lisp_file(path)) {
    lisp::Value v = form.value;
    if (v.is_number()) continue;
    if (is_action(v)) {
      actions.push_back(v);
      continue;
    }
    if (v.is_cons() && lisp::car(v).is_list()) {
      lisp::Value plan = lisp::car(v);
      if (is_action(plan)) plan = v;  // a single plan written as a list (a1 c1 a2 c2 ...)
      for (lisp::Value item : lisp::ListRange(plan)) {
        if (item.is_number()) continue;
        if (!is_action(item)) throw Error(fmt::format("expected a ground operator but found {}", lisp::print(item)), lisp::loc_of(plan));
        actions.push_back(item);
      }
      continue;
    }
    if (v.is_nil()) continue;
    throw Error(fmt::format("expected a ground operator such as (!PICK-UP A) but found {}", lisp::print(v)), form.loc);
  }
  return actions;
}

int run(const ValidateOptions& o) {
  auto session = std::make_unique<ShopSession>();
  std::vector<std::string> files{o.domain_file};
  files.insert(files.end(), o.helpers.begin(), o.helpers.end());
  files.push_back(o.problem_file);
  session->load(files);
  auto problems = session->select(o.problem);
  if (problems.size() != 1)
    throw Error(fmt::format("{} defines {} problems: choose one with --problem", o.problem_file, problems.size()));
  const shop::Problem& problem = *problems[0];
  const shop::Domain& domain = session->domain_for(problem, o.domain);
  const auto actions = read_plan_actions(o.plan_file);
  shop::Planner planner(domain, session->interpreter);
  const shop::ReplayResult r = planner.replay(problem, actions, o.limits);
  if (!r.ok) {
    fmt::print("invalid: step {} {}: {}\n", r.failed_step + 1,
               r.failed_step < actions.size() ? lisp::print(actions[r.failed_step]) : std::string("?"), r.reason);
    return kNoPlan;
  }
  fmt::print("valid: {} steps, cost {}\n", actions.size(), lisp::print(r.total_cost));
  return kPlanFound;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto opts = std::make_shared<ValidateOptions>();
  auto* cmd = app.add_subcommand("validate", "Replay a SHOP plan and report the first operator that cannot be applied");
  cmd->add_option("domain", opts->domain_file, "domain file")->required();
  cmd->add_option("problem", opts->problem_file, "problem file")->required();
  cmd->add_option("plan", opts->plan_file, "plan file: one ground operator per line (optionally followed by its cost)")->required();
  cmd->add_option("--load", opts->helpers, "helper Lisp files loaded after the domain");
  cmd->add_option("--problem", opts->problem, "problem name when the file defines several");
  cmd->add_option("--domain", opts->domain, "domain name (default: the problem's, else the last defined)");
  cmd->add_option("--time-limit", opts->limits.time_seconds, "seconds (0 = none)")->check(kLimitValue);
  cmd->add_option("--memory-limit", opts->limits.memory_mb, "resident megabytes (0 = none)")->check(kLimitValue);
  cmd->callback([opts] { exit_code = run(*opts); });
}

}  // namespace sc::cli
