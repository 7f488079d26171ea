#include "plan/postpass.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "plan/check.hpp"

namespace sc::plan {

namespace {

// The unit slots of one resource: each remembers its last user (-1 for none).
struct Slots {
  std::vector<int> last;
};

// Each action scheduled with its minimum duration on the unit slots of its resources.
PostpassResult schedule(const Plan& serial, const std::vector<ActionUsage>& usage, const ExecutionModel& model,
                        const Edges& required, const std::string& planner) {
  check_plan(serial);
  PostpassResult result;
  Plan& plan = result.plan;
  plan = serial;
  plan.planner = planner;
  plan.precedences.clear();

  const size_t n = plan.actions.size();
  std::vector<std::vector<int>> required_before(n);
  for (auto [from, to] : required) required_before[static_cast<size_t>(to)].push_back(from);
  std::vector<int64_t> start(n, 0), end(n, 0);
  std::map<std::string, Slots, std::less<>> slots;
  Edges edges = required;
  for (size_t i = 0; i < n; ++i) {
    const int me = static_cast<int>(i);
    result.serial_makespan = checked_add(result.serial_makespan, usage[i].duration.min, "the serial makespan");
    for (int p : required_before[i]) start[i] = std::max(start[i], end[static_cast<size_t>(p)]);
    for (const auto& use : usage[i].uses) {
      auto [it, fresh] = slots.try_emplace(use.resource);
      if (fresh) it->second.last.assign(static_cast<size_t>(model.resource(use.resource)->capacity), -1);
      std::vector<int>& last = it->second.last;
      // The `amount` slots that free up first (free ones, then by end time, then by slot).
      std::vector<size_t> order(last.size());
      for (size_t s = 0; s < order.size(); ++s) order[s] = s;
      auto free_at = [&](size_t s) { return last[s] < 0 ? int64_t{-1} : end[static_cast<size_t>(last[s])]; };
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return free_at(a) < free_at(b); });
      for (int64_t k = 0; k < use.amount; ++k) {
        size_t s = order[static_cast<size_t>(k)];
        if (last[s] >= 0) {
          edges.emplace_back(last[s], me);
          start[i] = std::max(start[i], end[static_cast<size_t>(last[s])]);
        }
        last[s] = me;
      }
    }
    end[i] = checked_add(start[i], usage[i].duration.min, "an action's end time");
    result.makespan = std::max(result.makespan, end[i]);
  }
  plan.precedences = transitive_reduction(n, edges);

  // Backward pass: the latest times that keep the makespan.
  std::vector<std::vector<int>> before(n);
  for (auto [from, to] : plan.precedences) before[static_cast<size_t>(to)].push_back(from);
  std::vector<int64_t> latest_end(n, result.makespan);
  for (size_t k = n; k-- > 0;) {
    int64_t latest_start = latest_end[k] - usage[k].duration.min;
    for (int p : before[k]) latest_end[static_cast<size_t>(p)] = std::min(latest_end[static_cast<size_t>(p)], latest_start);
    plan.actions[k].time = TimeWindow{start[k], latest_start, end[k], latest_end[k]};
  }
  return result;
}

}  // namespace

PostpassResult parallelize(const Plan& serial, const ExecutionModel& model, const Edges& required,
                           const std::string& planner) {
  const std::vector<ActionUsage> usage = model.ground(serial);
  PostpassResult result = schedule(serial, usage, model, required, planner);
  result.plan.time_unit = model.time_unit();
  for (size_t i = 0; i < usage.size(); ++i) result.plan.actions[i].resources = resource_names(usage[i]);
  return result;
}

PostpassResult parallelize(const Plan& serial, const ExecutionModel& model) {
  return parallelize(serial, model, {}, "shop+postpass");
}

}  // namespace sc::plan
