#include "cli/shop_output.hpp"

#include <fmt/format.h>

#include "lisp/printer.hpp"

namespace sc::cli {
namespace {

using lisp::print;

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
