#pragma once
// Properties every plan a reader returns must have, shared by the fuzz entries that read
// plans: it is consistent (plan/check.hpp), and its JSON reads back to a plan that writes
// the same JSON again. A violation throws InvariantBroken (fuzz/invariant.hpp).
#include "plan/plan.hpp"

namespace sc::fuzz {

void expect_consistent_plan(const plan::Plan& plan, const char* reader);

}  // namespace sc::fuzz
