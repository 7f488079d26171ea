#pragma once
// Replay checks of a post-passed partial order in SHOP: its earliest-start order and random
// linearisations (seeded, so a report is reproducible), and the causal post-pass built from
// the replay trace. What `parallelize` reports and `compare` marks as valid.
#include <cstdint>
#include <set>
#include <string>

#include "plan/causal_order.hpp"
#include "plan/execution_model.hpp"
#include "plan/postpass.hpp"
#include "shop/causal/plan_replayer.hpp"

namespace sc::shop {

struct OrderCheck {
  bool earliest_start_replays = false;
  std::string earliest_start_failure;  // first failing step and why, when it does not replay
  size_t samples = 0;                  // random linearisations replayed
  size_t failing = 0;                  // of those, how many do not replay
  std::string example_failure;         // the first failing one's step and reason
};

OrderCheck check_order(PlanReplayer& replayer, const plan::Plan& parallel, size_t samples, uint64_t seed);

struct CausalPostpass {
  plan::PostpassResult result;  // planner "shop+causal"
  plan::CausalOrder order;      // the causal dependencies alone
  std::set<std::string> bookkeeping;
};

// The causal post-pass of `serial` (which must replay): bookkeeping predicates are those of
// the domain's rule over the plan's operators (shop/causal/bookkeeping.hpp), plus the model's `bookkeeping`, minus
// its `causal` declarations.
CausalPostpass causal_postpass(PlanReplayer& replayer, const Domain& domain, const plan::Plan& serial,
                               const plan::ExecutionModel& model);

}  // namespace sc::shop
