#include "plan/postpass.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "plan/check.hpp"

namespace sc::plan {

namespace {

// What the scheduler needs per action, whatever the model's source.
struct Demand {
  std::vector<ResourceUse> uses;
  int64_t duration = 0;
};

// The unit slots of one resource: each remembers its last user (-1 for none).
struct Slots {
  std::vector<int> last;
};

PostpassResult schedule(const Plan& serial, const std::vector<Demand>& demand,
                        const std::map<std::string, int64_t, std::less<>>& capacity, const Edges& required,
                        const std::string& planner) {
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
    result.serial_makespan = checked_add(result.serial_makespan, demand[i].duration, "the serial makespan");
    for (int p : required_before[i]) start[i] = std::max(start[i], end[static_cast<size_t>(p)]);
    for (const auto& use : demand[i].uses) {
      auto [it, fresh] = slots.try_emplace(use.resource);
      if (fresh) it->second.last.assign(static_cast<size_t>(capacity.find(use.resource)->second), -1);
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
    end[i] = checked_add(start[i], demand[i].duration, "an action's end time");
    result.makespan = std::max(result.makespan, end[i]);
  }
  plan.precedences = transitive_reduction(n, edges);

  // Backward pass: the latest times that keep the makespan.
  std::vector<std::vector<int>> before(n);
  for (auto [from, to] : plan.precedences) before[static_cast<size_t>(to)].push_back(from);
  std::vector<int64_t> latest_end(n, result.makespan);
  for (size_t k = n; k-- > 0;) {
    int64_t latest_start = latest_end[k] - demand[k].duration;
    for (int p : before[k]) latest_end[static_cast<size_t>(p)] = std::min(latest_end[static_cast<size_t>(p)], latest_start);
    plan.actions[k].time = TimeWindow{start[k], latest_start, end[k], latest_end[k]};
  }
  return result;
}

}  // namespace

PostpassResult parallelize(const Plan& serial, const ExecutionModel& model, const Edges& required,
                           const std::string& planner) {
  std::vector<ActionUsage> usage = model.ground(serial);
  std::vector<Demand> demand;
  std::map<std::string, int64_t, std::less<>> capacity;
  for (const auto& r : model.resources()) capacity[r.name] = r.capacity;
  for (const auto& u : usage) demand.push_back(Demand{u.uses, u.duration.min});
  PostpassResult result = schedule(serial, demand, capacity, required, planner);
  result.plan.time_unit = model.time_unit();
  for (size_t i = 0; i < usage.size(); ++i) result.plan.actions[i].resources = resource_names(usage[i]);
  return result;
}

PostpassResult parallelize(const Plan& serial, const ExecutionModel& model) {
  return parallelize(serial, model, {}, "shop+postpass");
}

PostpassResult parallelize(const Plan& serial, const ResourceMap& resources) {
  std::vector<Demand> demand;
  std::map<std::string, int64_t, std::less<>> capacity;
  for (const auto& action : serial.actions) {
    Demand d{{}, resources.duration_of(action)};
    for (auto& name : resources.resources_of(action)) {
      capacity[name] = 1;
      d.uses.push_back(ResourceUse{std::move(name), 1});
    }
    demand.push_back(std::move(d));
  }
  PostpassResult result = schedule(serial, demand, capacity, {}, "shop+postpass");
  for (size_t i = 0; i < demand.size(); ++i) result.plan.actions[i].resources = resources.resources_of(serial.actions[i]);
  return result;
}

}  // namespace sc::plan
