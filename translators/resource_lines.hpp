#pragma once
// The Duration and ResourceUsage lines of one CHIMP operator from the execution model
// (plan/execution_model.hpp, docs/execution-model.md), so that the translation's CHIMP plans
// are timed by the same numbers as the SHOP pipelines.
//  - Each rule's `uses` become (ResourceUsage (Usage R A) (Param i C)...), one Param per
//    constant of the rule's pattern: CHIMP adds up matching usages as the model does.
//  - A duration becomes (Constraint Duration[MIN,MAX](task)) in ms (CHIMP's unit here).
//    CHIMP's Duration cannot depend on arguments, so it is exact only for one fixed
//    duration on an all-variable rule. A lookup table, or durations on constant patterns,
//    become the hull of their bounds; each such approximation is described with the
//    model's file:line:col. (CHIMP's move-duration meta-constraint, chimp/meta/move_duration.hpp,
//    is tied to the thesis domain's !move_base and RobotAt(area) and its own table file, so
//    it cannot read a translated domain's lookups.)
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "plan/execution_model.hpp"

namespace sc::translators {

struct ModelLines {
  std::vector<std::string> lines;          // to append to the operator's schema
  std::vector<std::string> approximations; // "model:line:col: what was approximated"
};

// `declare(resource, capacity)` is called for every resource a line uses. `op_name` as
// SHOP prints it (e.g. "!MOVE_BASE"); only rules with `arity` arguments apply. Internal
// operators (!!name) get nothing: they are never part of a plan.
ModelLines model_lines(const plan::ExecutionModel& model, const std::string& op_name, size_t arity,
                       const std::function<void(const std::string&, int64_t)>& declare);

}  // namespace sc::translators
