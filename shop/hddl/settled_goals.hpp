#pragma once
// Settled goal literals (docs/hddl.md): which literals of the problem's goal the rest of the
// initial task network can no longer make true (an atom) or false (a negated atom). Such a
// literal, false once the tasks before are done, stays false to the end of the plan, so
// checking it there cuts every continuation of a prefix that has spoilt it, and loses no plan.
//
// What a task can change is over-approximated from the domain alone: for each action and
// abstract task, the atoms it may add and delete as patterns over its parameters (a place
// is a parameter, a constant, or anything), closed over its methods' subtasks.
#include <vector>

#include "parsers/hddl/syntax.hpp"

namespace sc::shop::hddl {

// For each k in 0..htn.size()-1: the goal conjuncts (atoms and negated atoms, as written in
// the problem's goal) to check before task k of the initial task network: those that tasks
// k.. cannot change towards their goal value, when task k-1 could (or k = 0), or when task
// k-1 could change them away from it (a settled literal, once spoilt, stays spoilt).
std::vector<std::vector<const parsers::hddl::Formula*>> settled_goal_literals(const parsers::hddl::Domain& domain,
                                                                             const parsers::hddl::Problem& problem);

}  // namespace sc::shop::hddl
