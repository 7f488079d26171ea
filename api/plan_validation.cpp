#include "api/plan_validation.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "api/plan_actions.hpp"
#include "lisp/printer.hpp"
#include "plan/linearize.hpp"
#include "shop/engine/planner.hpp"
#include "translators/plan_mapping.hpp"

namespace sc::api {
namespace {

using shopchimp::OrderVerdict;

OrderVerdict replay(shop::Planner& planner, const shop::Problem& problem, const std::vector<lisp::Value>& actions,
                    const SearchLimits& limits) {
  const shop::ReplayResult r = planner.replay(problem, actions, limits);
  if (r.ok) return {0, true, fmt::format("{} steps, cost {}", actions.size(), lisp::print(r.total_cost)), {}};
  return {0, false, fmt::format("step {} {}: {}", r.failed_step + 1, lisp::print(actions[r.failed_step]), r.reason), {}};
}

OrderVerdict decompose(shop::Planner& planner, const shop::Problem& problem, const std::vector<lisp::Value>& actions,
                       const SearchLimits& limits, bool internal_steps, const shop::NamedSymbols& named,
                       const shop::StepHints* hints) {
  const shop::VerifyResult r = planner.verify(problem, actions, limits, internal_steps, &named, hints);
  if (r.ok) {
    return {0, true,
            fmt::format("a decomposition of the problem's tasks, {} steps, cost {}", actions.size(),
                        lisp::print(r.plan.total_cost)),
            {}, r.stats.expansions};
  }
  return {0, false,
          fmt::format("no decomposition of the problem's tasks yields this plan (the deepest search path "
                      "reproduced the first {} of its {} steps)",
                      r.matched, actions.size()),
          r.reasons, r.stats.expansions};
}

}  // namespace

shopchimp::Validation validate_plan(const shop::Domain& domain, const shop::Problem& problem,
                                    lisp::Interpreter& interpreter, plan::Plan plan, plan::PlanFormat format,
                                    const std::string& plan_name, const shopchimp::ValidateOptions& options) {
  // A CHIMP plan of a translated domain: its negation-check helpers and the arguments the
  // translation appended to operator heads are not SHOP2's (translators/plan_mapping.hpp).
  if (plan.planner == "chimp") plan = translators::to_shop_plan(plan, domain);
  // The IPC format writes operator names without their '!' and leaves out SHOP's internal
  // !! operators (plan/ipc_writer.hpp).
  const bool internal_steps = format != plan::PlanFormat::Ipc;
  if (!internal_steps) {
    for (auto& a : plan.actions) a.name = "!" + a.name;
    for (auto& n : plan.tree)
      if (n.action >= 0) n.name = "!" + n.name;
  }
  const std::vector<lisp::Value> listed = lisp_actions(plan, plan_name);
  const shop::StepHints listed_hints = options.tree_hint ? step_hints(plan, plan_name) : shop::StepHints{};
  // A plan without times or precedences is totally ordered as listed.
  const bool partial = !plan.precedences.empty() || (!plan.actions.empty() && plan.actions.front().time.has_value());
  if (!partial)
    for (size_t i = 1; i < plan.actions.size(); ++i) plan.precedences.emplace_back(static_cast<int>(i - 1), static_cast<int>(i));

  std::vector<std::vector<int>> orders{plan::earliest_start_order(plan)};
  for (auto& order : plan::random_linearisations(plan, options.orders, options.seed)) orders.push_back(std::move(order));

  shop::Planner planner(domain, interpreter);
  // Plan symbols that neither file names are new objects: CHIMP's for the names SHOP2 makes.
  const shop::NamedSymbols named = shop::named_symbols(domain, problem);
  shopchimp::Validation out;
  out.orders_considered = orders.size();
  std::vector<std::vector<int>> checked;  // distinct orders, each checked once
  for (size_t k = 0; k < orders.size(); ++k) {
    if (std::find(checked.begin(), checked.end(), orders[k]) != checked.end()) continue;
    checked.push_back(orders[k]);
    std::vector<lisp::Value> actions;
    shop::StepHints hints;
    for (int i : orders[k]) {
      actions.push_back(listed[static_cast<size_t>(i)]);
      if (!listed_hints.empty()) hints.push_back(listed_hints[static_cast<size_t>(i)]);
    }
    OrderVerdict v = options.steps_only ? replay(planner, problem, actions, options.limits)
                                        : decompose(planner, problem, actions, options.limits, internal_steps, named,
                                                    listed_hints.empty() ? nullptr : &hints);
    v.order = k;
    out.checked.push_back(std::move(v));
  }
  out.valid = std::all_of(out.checked.begin(), out.checked.end(), [](const OrderVerdict& v) { return v.valid; });
  return out;
}

}  // namespace sc::api
