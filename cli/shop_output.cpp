#include "cli/shop_output.hpp"

#include <fmt/format.h>

#include "lisp/printer.hpp"

namespace sc::cli {
namespace {

using lisp::print;

void split_call(lisp::Value call, std::string& name, std::vector<std::string>& args) {
  name = print(lisp::car(call));
  args.clear();
  for (lisp::Value a : lisp::ListRange(lisp::cdr(call))) args.push_back(print(a));
}

// Lines indent two spaces per level down to kMaxIndent levels; deeper lines keep that
// indentation and name their level ("@41 "), so a decomposition 100000 levels deep prints in
// space linear in its size, not in the square of its depth.
constexpr size_t kMaxIndent = 40;

// Depth-first, preorder, by an explicit stack: the tree may be deeper than the C++ stack.
void tree_lines(const shop::PlanTree& tree, uint32_t root, std::string& out) {
  std::vector<std::pair<uint32_t, size_t>> todo{{root, 1}};
  while (!todo.empty()) {
    const auto [node, depth] = todo.back();
    todo.pop_back();
    const auto& n = tree.nodes[node];
    if (depth <= kMaxIndent) out += fmt::format("; {:{}}{}", "", depth * 2, print(n.task));
    else out += fmt::format("; {:{}}@{} {}", "", kMaxIndent * 2, depth, print(n.task));
    if (!n.method.is_nil()) out += fmt::format("  [{}]", print(n.method));
    out += "\n";
    for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) todo.emplace_back(*c, depth + 1);
  }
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

std::string text_plans(const std::string& problem, const shop::PlanResult& result, bool tree) {
  std::string out = fmt::format("; problem {}\n", problem);
  if (result.plans.empty()) return out + "; no plan\n";
  for (size_t i = 0; i < result.plans.size(); ++i) {
    const auto& plan = result.plans[i];
    out += fmt::format("; plan {} of {}: length {}, cost {}\n", i + 1, result.plans.size(), plan.steps.size(),
                       print(plan.total_cost));
    for (const auto& step : plan.steps) out += print(step.action) + "\n";
    if (tree) out += text_tree(plan);
  }
  return out;
}

std::string lisp_plans(const shop::PlanResult& result) {
  if (result.plans.empty()) return "NIL\n";
  std::string out = "(";
  for (size_t i = 0; i < result.plans.size(); ++i) {
    if (i > 0) out += " ";
    if (result.plans[i].steps.empty()) {
      out += "NIL";
      continue;
    }
    out += "(";
    bool first = true;
    for (const auto& step : result.plans[i].steps) {
      if (!first) out += " ";
      first = false;
      out += print(step.action) + " " + print(step.cost);
    }
    out += ")";
  }
  return out + ")\n";
}

std::string text_tree(const shop::FoundPlan& found) {
  std::string out = "; decomposition tree:\n";
  for (uint32_t r : found.tree.roots) tree_lines(found.tree, r, out);
  return out;
}

}  // namespace sc::cli
