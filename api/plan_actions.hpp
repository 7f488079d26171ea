#pragma once
// A read plan's actions as the SHOP engine sees them: ground Lisp forms read by the SHOP
// reader, so that names and arguments compare as SHOP symbols (CHIMP's `!move_base` is
// SHOP's `!MOVE_BASE`; strings and numbers keep their Lisp meaning).
#include <string>
#include <vector>

#include "lisp/value.hpp"
#include "plan/plan.hpp"

namespace sc::api {

// One form per action, in the plan's listed order. sc::Error naming `plan_path` and the
// action when an action does not read as one Lisp form.
std::vector<lisp::Value> lisp_actions(const plan::Plan& plan, const std::string& plan_path);

// Per action, the tasks of its branch of the plan's decomposition tree, root first and the
// action's own task last, read like the actions (an action outside the tree has none);
// empty when the plan has no tree. The verifier's hint (docs/validate.md).
std::vector<std::vector<lisp::Value>> step_hints(const plan::Plan& plan, const std::string& plan_path);

}  // namespace sc::api
