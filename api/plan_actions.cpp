#include "api/plan_actions.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "parsers/lisp_reader.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::api {

namespace {

// One form per call (name args...), one a line of one registered text, so that a reader
// error names the line; `one` and `what` name one of them and all of them in errors.
std::vector<lisp::Value> read_calls(const std::vector<plan::Action>& calls, const std::string& plan_path,
                                    const std::string& one, const std::string& what) {
  std::string text;
  for (const plan::Action& a : calls) text += plan::action_text(a) + "\n";
  const auto forms = parsers::read_lisp_string(plan_path + " (" + what + ", one a line)", text);
  std::vector<lisp::Value> out;
  for (const auto& form : forms) {
    lisp::Value v = form.value;
    if (!v.is_cons() || !lisp::car(v).is_symbol() || lisp::car(v).is_nil())
      throw Error(fmt::format("expected a ground operator such as (!PICK-UP A) as {} {}", one, out.size() + 1), form.loc);
    out.push_back(v);
  }
  if (out.size() != calls.size())
    throw Error(fmt::format("{}: {} {} read back as {} Lisp forms (an argument is not one Lisp atom)", plan_path,
                            calls.size(), what, out.size()));
  return out;
}

}  // namespace

std::vector<lisp::Value> lisp_actions(const plan::Plan& plan, const std::string& plan_path) {
  return read_calls(plan.actions, plan_path, "action", "actions");
}

std::vector<std::vector<lisp::Value>> step_hints(const plan::Plan& plan, const std::string& plan_path) {
  if (plan.tree.empty()) return {};
  std::vector<plan::Action> calls;
  for (const plan::TaskNode& n : plan.tree) {
    plan::Action call;
    call.name = n.name;
    call.args = n.args;
    calls.push_back(std::move(call));
  }
  const std::vector<lisp::Value> tasks = read_calls(calls, plan_path, "tree task", "tree tasks");
  std::vector<std::vector<lisp::Value>> out(plan.actions.size());
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    // Up from the action's node (a malformed tree's cycle ends after as many nodes as it has).
    for (int k = plan.actions[i].task; k >= 0 && k < static_cast<int>(tasks.size()) && out[i].size() < tasks.size();
         k = plan.tree[static_cast<size_t>(k)].parent)
      out[i].push_back(tasks[static_cast<size_t>(k)]);
    std::reverse(out[i].begin(), out[i].end());
  }
  return out;
}

}  // namespace sc::api
