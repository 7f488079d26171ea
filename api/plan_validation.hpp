#pragma once
// Checking a plan against a SHOP2 domain and problem (docs/validate.md), for `shopchimp
// validate` and the library API: by default the plan must be a decomposition of the
// problem's tasks (SHOP's search guided by the plan's steps), with `steps_only` its steps
// must replay from the initial state. A partially ordered plan is checked in earliest-start
// order and in `orders` random orders consistent with its precedences and time windows.
#include <string>

#include "lisp/interpreter.hpp"
#include "plan/plan.hpp"
#include "plan/plan_file.hpp"
#include "shop/model/domain.hpp"
#include "shopchimp/options.hpp"
#include "shopchimp/results.hpp"

namespace sc::api {

// `format` is the format the plan was read in (an IPC plan lists operators without their
// '!' and without SHOP's internal !! steps); `plan_name` names the plan in errors. A CHIMP
// plan of a translated domain is read back as a SHOP2 plan first. Errors and limits as
// the SHOP planner's.
shopchimp::Validation validate_plan(const shop::Domain& domain, const shop::Problem& problem,
                                    lisp::Interpreter& interpreter, plan::Plan plan, plan::PlanFormat format,
                                    const std::string& plan_name, const shopchimp::ValidateOptions& options);

}  // namespace sc::api
