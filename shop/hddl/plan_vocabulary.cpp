#include "shop/hddl/plan_vocabulary.hpp"

#include "lisp/printer.hpp"
#include "parsers/hddl/reader.hpp"

namespace sc::shop::hddl {
namespace {

void call(lisp::Value task, const Compiled& model, std::string& name, std::vector<std::string>& args) {
  name = spelled(lisp::car(task), model);
  args.clear();
  for (lisp::Value a : lisp::ListRange(lisp::cdr(task))) args.push_back(spelled(a, model));
}

}  // namespace

std::string spelled(lisp::Value v, const Compiled& model) {
  if (v.is_symbol()) {
    auto it = model.spelling.find(v.as_symbol());
    if (it != model.spelling.end()) return it->second;
  }
  return parsers::hddl::folded(lisp::print(v, lisp::PrintStyle::Princ));
}

plan::Plan hddl_plan(const FoundPlan& found, const Compiled& model) {
  plan::Plan p;
  p.planner = "shop";
  p.problem = spelled(lisp::Value::symbol(model.problem.name), model);
  std::vector<int> step_index(found.steps.size(), -1);
  lisp::Value last_cost = lisp::NIL;  // actions mostly share one cost: printed once
  std::string last_cost_text;
  bool printed = false;
  for (size_t i = 0; i < found.steps.size(); ++i) {
    const lisp::Value head = lisp::car(found.steps[i].action);
    if (lisp::symbol_name(head).rfind("!!", 0) == 0) continue;  // the goal, cycle-avoidance marks
    plan::Action a;
    call(found.steps[i].action, model, a.name, a.args);
    const lisp::Value cost = found.steps[i].cost;
    if (!printed || cost.bits() != last_cost.bits()) {
      printed = true;
      last_cost = cost;
      last_cost_text = lisp::print(cost);
    }
    a.cost = last_cost_text;
    step_index[i] = static_cast<int>(p.actions.size());
    p.actions.push_back(std::move(a));
  }
  const auto& nodes = found.tree.nodes;
  // Pre-order walk by an explicit stack: (node, parent in the new tree).
  std::vector<std::pair<uint32_t, int>> todo;
  for (auto r = found.tree.roots.rbegin(); r != found.tree.roots.rend(); ++r) todo.emplace_back(*r, -1);
  while (!todo.empty()) {
    const auto [node, parent] = todo.back();
    todo.pop_back();
    const PlanTreeNode& n = nodes[node];
    const lisp::Value head = lisp::car(n.task);
    int here = parent;
    if (head.as_symbol() != model.root_task && model.hidden_tasks.count(head.as_symbol()) == 0) {
      const bool primitive = n.method.is_nil();
      if (primitive && (n.step < 0 || step_index[static_cast<size_t>(n.step)] < 0)) continue;  // !!INOP, the goal
      plan::TaskNode t;
      call(n.task, model, t.name, t.args);
      t.parent = parent;
      if (primitive) {
        t.action = step_index[static_cast<size_t>(n.step)];
        p.actions[static_cast<size_t>(t.action)].task = static_cast<int>(p.tree.size());
      } else {
        t.method = spelled(n.method, model);
      }
      here = static_cast<int>(p.tree.size());
      if (parent >= 0) p.tree[static_cast<size_t>(parent)].children.push_back(here);
      p.tree.push_back(std::move(t));
    }
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) todo.emplace_back(*c, here);
  }
  p.total_cost = lisp::print(found.total_cost);
  return p;
}

}  // namespace sc::shop::hddl
