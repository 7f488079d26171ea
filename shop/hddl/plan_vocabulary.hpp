#pragma once
// A SHOP plan of a compiled HDDL problem in the HDDL vocabulary: names spelled as in the HDDL
// files (no '!' on actions), method names as in the domain, and none of the compilation's own
// parts (the synthetic root task, the goal operator, !!INOP).
#include <string>

#include "plan/plan.hpp"
#include "shop/engine/planner.hpp"
#include "shop/hddl/compile.hpp"

namespace sc::shop::hddl {

plan::Plan hddl_plan(const FoundPlan& found, const Compiled& model);

// A name as the HDDL files spell it; symbols the files do not name print in lower case.
std::string spelled(lisp::Value v, const Compiled& model);

}  // namespace sc::shop::hddl
