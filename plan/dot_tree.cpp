#include "plan/dot_tree.hpp"

#include <fmt/format.h>

#include "plan/check.hpp"
#include "plan/plan_text.hpp"

namespace sc::plan {

namespace {

// A DOT double-quoted string; "\n" in `text` becomes a centred line break.
std::string dot_quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c != '\r') {
      out += c;
    }
  }
  return out + "\"";
}

std::string primitive_label(const Plan& plan, int action) {
  return fmt::format("{}: {}", action, action_text(plan.actions[action]));
}

}  // namespace

std::string decomposition_dot(const Plan& plan) {
  check_plan(plan);
  std::string out =
      "digraph decomposition {\n"
      "  ordering=out;\n"
      "  node [fontname=\"monospace\", fontsize=10];\n";
  for (size_t i = 0; i < plan.tree.size(); ++i) {
    const TaskNode& node = plan.tree[i];
    if (node.action >= 0) {
      out += fmt::format("  t{} [shape=ellipse, label={}];\n", i,
                         dot_quote(primitive_label(plan, node.action)));
    } else {
      std::string label = call_text(node.name, node.args);
      if (!node.method.empty()) label += "\n" + node.method;
      out += fmt::format("  t{} [shape=box, label={}];\n", i, dot_quote(label));
    }
  }
  bool loose = false;
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    if (plan.actions[i].task >= 0) continue;
    if (!loose) out += "  plan [shape=plaintext, label=\"plan\"];\n";
    loose = true;
    out += fmt::format("  a{} [shape=ellipse, label={}];\n  plan -> a{};\n", i,
                       dot_quote(primitive_label(plan, static_cast<int>(i))), i);
  }
  for (size_t i = 0; i < plan.tree.size(); ++i)
    for (int child : plan.tree[i].children) out += fmt::format("  t{} -> t{};\n", i, child);
  out += "}\n";
  return out;
}

}  // namespace sc::plan
