#pragma once
// The decomposition tree as Graphviz DOT: compound tasks as boxes labelled with the task
// and the method that decomposed it, primitive tasks as ellipses with their plan position,
// children left to right in order. Actions outside the tree (or all actions, when the plan
// has no tree) hang below a node "plan". Same plan, same bytes.
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

std::string decomposition_dot(const Plan& plan);

}  // namespace sc::plan
