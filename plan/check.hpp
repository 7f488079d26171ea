#pragma once
// Structural consistency of a Plan built by some engine's converter: every index in range,
// tree links that agree in both directions, time windows either on all actions or on none.
// The writers call this first, so a faulty conversion is reported instead of read out of
// bounds.
#include "plan/plan.hpp"

namespace sc::plan {

// Throws sc::Error naming the first inconsistency found.
void check_plan(const Plan& plan);
// True when every action has a time window (an empty plan counts as timed).
bool has_times(const Plan& plan);

}  // namespace sc::plan
