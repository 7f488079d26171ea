#include "api/shop_plan_model.hpp"

#include "lisp/printer.hpp"

namespace sc::api {
namespace {

using lisp::print;

void split_call(lisp::Value call, std::string& name, std::vector<std::string>& args) {
  name = print(lisp::car(call));
  args.clear();
  for (lisp::Value a : lisp::ListRange(lisp::cdr(call))) args.push_back(print(a));
}

}  // namespace

plan::Plan to_plan_model(const shop::FoundPlan& found, const std::string& problem) {
  plan::Plan p;
  p.planner = "shop";
  p.problem = problem;
  for (const auto& step : found.steps) {
    plan::Action a;
    split_call(step.action, a.name, a.args);
    a.cost = print(step.cost);
    p.actions.push_back(std::move(a));
  }
  p.total_cost = print(found.total_cost);
  const auto& tree = found.tree;
  p.tree.resize(tree.nodes.size());
  for (size_t i = 0; i < tree.nodes.size(); ++i) {
    const auto& n = tree.nodes[i];
    auto& t = p.tree[i];
    split_call(n.task, t.name, t.args);
    // Without the "#:" of a generated (uninterned) name: the plan formats want identifiers.
    if (!n.method.is_nil()) t.method = print(n.method, lisp::PrintStyle::Princ);
    t.action = n.step;
    if (n.step >= 0 && static_cast<size_t>(n.step) < p.actions.size()) p.actions[static_cast<size_t>(n.step)].task = static_cast<int>(i);
    for (uint32_t c : n.children) {
      t.children.push_back(static_cast<int>(c));
      p.tree[c].parent = static_cast<int>(i);
    }
  }
  return p;
}

}  // namespace sc::api
