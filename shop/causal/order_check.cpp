#include "shop/causal/order_check.hpp"

#include <random>

#include "plan/linearize.hpp"
#include "shop/causal/bookkeeping.hpp"

namespace sc::shop {

OrderCheck check_order(PlanReplayer& replayer, const plan::Plan& parallel, size_t samples, uint64_t seed) {
  OrderCheck check;
  // The order a dispatcher would start: by earliest start among the actions whose
  // predecessors have started. Ties by list order alone once put a zero-duration
  // !lift_mug before the !create_lifted_mug that precedes it (same earliest start).
  check.earliest_start_replays = replayer.replays(plan::earliest_start_order(parallel), &check.earliest_start_failure);
  std::mt19937_64 rng(seed);
  for (size_t k = 0; k < samples; ++k) {
    std::string why;
    if (!replayer.replays(plan::random_linearisation(parallel.actions.size(), parallel.precedences, rng), &why)) {
      if (check.failing++ == 0) check.example_failure = why;
    }
    ++check.samples;
  }
  return check;
}

CausalPostpass causal_postpass(PlanReplayer& replayer, const Domain& domain, const plan::Plan& serial,
                               const plan::ExecutionModel& model) {
  CausalPostpass out;
  std::set<std::string> used;
  for (const auto& action : serial.actions) used.insert(action.name);
  out.bookkeeping = bookkeeping_predicates(domain, used);
  out.bookkeeping.insert(model.bookkeeping().begin(), model.bookkeeping().end());
  for (const auto& p : model.causal()) out.bookkeeping.erase(p);
  out.order = plan::causal_order(replayer.trace(), out.bookkeeping);
  out.result = plan::parallelize(serial, model, out.order.edges, "shop+causal");
  return out;
}

}  // namespace sc::shop
