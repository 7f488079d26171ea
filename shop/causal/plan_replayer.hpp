#pragma once
// Replays a plan::Plan (or any reordering of its actions) in the SHOP engine, and records
// the trace that plan/causal_order.hpp turns into the plan's causal dependencies.
#include <string>
#include <vector>

#include "plan/causal_order.hpp"
#include "plan/plan.hpp"
#include "shop/engine/planner.hpp"

namespace sc::shop {

class PlanReplayer {
 public:
  // The domain, problem and interpreter must outlive the replayer. sc::Error when an action
  // of the plan cannot be read as a Lisp datum.
  PlanReplayer(const Domain& domain, const Problem& problem, lisp::Interpreter& interpreter, const plan::Plan& plan,
               const SearchLimits& limits = {});

  // Do the plan's actions, in this order (indices into the plan), replay from the initial
  // state? `why` gets the first failing step and the reason.
  bool replays(const std::vector<int>& order, std::string* why = nullptr);
  // The trace of the plan in its own order; sc::Error when the plan does not replay.
  plan::CausalTrace trace();

 private:
  const Problem& problem_;
  Planner planner_;
  std::vector<Value> actions_;
  SearchLimits limits_;
};

}  // namespace sc::shop
