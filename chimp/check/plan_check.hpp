#pragma once
// Independent re-verification of a solved CHIMP network (--check). It recomputes rather than
// trusts: the temporal network is solved again from scratch by Bellman-Ford and compared with
// the incremental bounds; resource profiles and state variables are evaluated on that
// earliest-start schedule; preconditions are checked against the operators and methods that
// were applied; the decomposition is walked from every goal task down to operators.
#include <string>
#include <vector>

#include "chimp/search/planner.hpp"

namespace sc::chimp::check {

struct CheckReport {
  std::vector<std::string> problems;  // empty: the plan passes
  std::vector<std::string> notes;     // findings that do not invalidate the plan
  size_t temporal_points = 0;
  size_t temporal_constraints = 0;
  size_t preconditions_checked = 0;
  size_t tasks_checked = 0;
  [[nodiscard]] bool ok() const { return problems.empty(); }
};

[[nodiscard]] CheckReport check_plan(const search::Planner& planner);

}  // namespace sc::chimp::check
