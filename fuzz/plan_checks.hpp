#pragma once
// Properties every plan a reader returns must have, shared by the fuzz entries that read
// plans: it is consistent (plan/check.hpp), and its JSON reads back to a plan that writes
// the same JSON again. A violation throws InvariantBroken (fuzz/invariant.hpp).
#include <string>
#include <vector>

#include "plan/plan.hpp"

namespace sc::fuzz {

// `read_back`, when given, holds the JSON texts already read back during this input: a plan
// whose JSON is one of them is not read back again (the read-back depends on that text
// only), and a new one is added. Several readers of one input often return the same plan.
void expect_consistent_plan(const plan::Plan& plan, const char* reader, std::vector<std::string>* read_back = nullptr);

}  // namespace sc::fuzz
