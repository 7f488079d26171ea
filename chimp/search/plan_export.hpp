#pragma once
// The solved network as the project's one plan model: actions (operators applied, not the
// ones unified with another) in earliest-start order (ties: creation order) with their
// [[est,lst],[eet,let]] windows and the resources they use, the decomposition tree of every
// task fluent, the precedences the network forces between actions, and the state-variable
// timelines (chimp/search/state_timelines.hpp).
#include "chimp/search/planner.hpp"
#include "plan/plan.hpp"

namespace sc::chimp::search {

struct PlanCounts {
  size_t operators = 0;       // primitive tasks planned by an operator
  size_t compound_tasks = 0;  // compound tasks (all, as the original counts them)
  size_t unified = 0;         // tasks planned by unification
  size_t fluents = 0;
  size_t causal_links = 0;
};

[[nodiscard]] PlanCounts count_plan(const network::Network& net);

// `with_precedences` computes the forced action orderings (one shortest-path query per
// action pair: skip it when only the action list is wanted).
[[nodiscard]] plan::Plan export_plan(const Planner& planner, bool with_precedences);

// The actions' fluents in plan order.
[[nodiscard]] std::vector<network::FluentId> plan_actions(const network::Network& net);

}  // namespace sc::chimp::search
