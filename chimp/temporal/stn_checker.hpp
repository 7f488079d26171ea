#pragma once
// From-scratch solver for the same networks as Stn: plain Bellman-Ford from the origin (for
// latest bounds) and towards the origin (for earliest bounds) over every constraint plus the
// implicit 0 <= t <= H of every point. It shares no code with the incremental propagation, so
// tests and the plan verifier (--check) can use it as an independent judge.
#include <cstddef>
#include <span>
#include <vector>

#include "chimp/temporal/stn.hpp"

namespace sc::chimp {

struct StnSolution {
  bool consistent = false;
  std::vector<Time> earliest;  // filled only when consistent
  std::vector<Time> latest;
};

[[nodiscard]] StnSolution solve_from_scratch(Time horizon, size_t point_count,
                                             std::span<const DistanceConstraint> constraints);
[[nodiscard]] inline StnSolution solve_from_scratch(const Stn& stn) {
  return solve_from_scratch(stn.horizon(), stn.point_count(), stn.constraints());
}

}  // namespace sc::chimp
