#include "api/plan_actions.hpp"

#include <fmt/format.h>

#include "parsers/lisp_reader.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::api {

std::vector<lisp::Value> lisp_actions(const plan::Plan& plan, const std::string& plan_path) {
  // One action a line of one registered text, so that a reader error names the action's line.
  std::string text;
  for (const plan::Action& a : plan.actions) text += plan::action_text(a) + "\n";
  const auto forms = parsers::read_lisp_string(plan_path + " (actions, one a line)", text);
  std::vector<lisp::Value> actions;
  for (const auto& form : forms) {
    lisp::Value v = form.value;
    if (!v.is_cons() || !lisp::car(v).is_symbol() || lisp::car(v).is_nil())
      throw Error(fmt::format("expected a ground operator such as (!PICK-UP A) as action {}", actions.size() + 1), form.loc);
    actions.push_back(v);
  }
  if (actions.size() != plan.actions.size())
    throw Error(fmt::format("{}: {} actions read back as {} Lisp forms (an argument is not one Lisp atom)", plan_path,
                            plan.actions.size(), actions.size()));
  return actions;
}

}  // namespace sc::api
