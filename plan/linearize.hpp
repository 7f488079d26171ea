#pragma once
// Total orders of a partially ordered plan's actions, as the verifier checks them (see
// docs/validate.md). An order is consistent when every precedence (from, to) has `from`
// first and, for timed actions, no action comes after one that the time windows force to
// start later (a.latest_start < b.earliest_start puts a before b).
#include <cstdint>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan {

// The consistent order that takes, of the actions whose predecessors are placed, the one with
// the earliest start (ties: the one listed first); untimed, the first listed that is ready.
std::vector<int> earliest_start_order(const Plan& plan);

// `count` orders drawn at random (each step picks uniformly among the actions whose
// predecessors are all placed) from a generator seeded with `seed`: the same plan and seed
// give the same orders on every run. Throws sc::Error if the constraints have a cycle.
std::vector<std::vector<int>> random_linearisations(const Plan& plan, size_t count, uint64_t seed);

}  // namespace sc::plan
