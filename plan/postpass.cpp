#include "plan/postpass.hpp"

#include <algorithm>
#include <map>
#include <vector>

#include "plan/check.hpp"

namespace sc::plan {

namespace {

// Direct predecessors of each action in the transitive reduction of the resource order.
// Only the last earlier user of each of an action's resources can be a direct predecessor
// (any earlier user of that resource precedes that last user), so those are the candidates;
// a candidate is dropped when another candidate is reachable from it. Edges run forward in
// plan order, so a candidate can only be reached from higher-numbered candidates, which are
// therefore searched first.
class ReductionBuilder {
 public:
  explicit ReductionBuilder(size_t size) : predecessors_(size), reached_by_(size, -1) {}

  void add(int action, std::vector<int> candidates) {
    std::sort(candidates.begin(), candidates.end(), std::greater<>());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    if (candidates.empty()) return;
    int lowest = candidates.back();
    for (int candidate : candidates) {
      if (reached_by_[candidate] == action) continue;  // implied through a later candidate
      predecessors_[action].push_back(candidate);
      mark_ancestors(action, candidate, lowest);
    }
    std::sort(predecessors_[action].begin(), predecessors_[action].end());
  }

  [[nodiscard]] const std::vector<int>& predecessors(int action) const {
    return predecessors_[action];
  }

 private:
  void mark_ancestors(int action, int from, int lowest) {
    stack_.assign(1, from);
    while (!stack_.empty()) {
      int node = stack_.back();
      stack_.pop_back();
      for (int p : predecessors_[node]) {
        if (p < lowest || reached_by_[p] == action) continue;
        reached_by_[p] = action;
        stack_.push_back(p);
      }
    }
  }

  std::vector<std::vector<int>> predecessors_;
  std::vector<int> reached_by_;  // stamp: the action whose candidates reached this node
  std::vector<int> stack_;
};

}  // namespace

PostpassResult parallelize(const Plan& serial, const ResourceMap& resources) {
  check_plan(serial);
  PostpassResult result;
  Plan& plan = result.plan;
  plan = serial;
  plan.planner = "shop+postpass";
  plan.precedences.clear();

  const size_t n = plan.actions.size();
  std::vector<int64_t> duration(n);
  std::vector<int64_t> earliest_start(n, 0);
  std::map<std::string, int> last_user;
  ReductionBuilder reduction(n);
  for (size_t i = 0; i < n; ++i) {
    Action& action = plan.actions[i];
    action.resources = resources.resources_of(action);
    duration[i] = resources.duration_of(action);
    result.serial_makespan += duration[i];
    std::vector<int> candidates;
    for (const auto& resource : action.resources) {
      auto [it, fresh] = last_user.try_emplace(resource, static_cast<int>(i));
      if (!fresh) {
        candidates.push_back(it->second);
        it->second = static_cast<int>(i);
      }
    }
    for (int c : candidates)
      earliest_start[i] = std::max(earliest_start[i], earliest_start[c] + duration[c]);
    result.makespan = std::max(result.makespan, earliest_start[i] + duration[i]);
    reduction.add(static_cast<int>(i), std::move(candidates));
  }

  // Backward pass: the latest times that keep the makespan.
  std::vector<int64_t> latest_end(n, result.makespan);
  for (size_t k = n; k-- > 0;) {
    int64_t latest_start = latest_end[k] - duration[k];
    for (int p : reduction.predecessors(static_cast<int>(k)))
      latest_end[p] = std::min(latest_end[p], latest_start);
    plan.actions[k].time = TimeWindow{earliest_start[k], latest_start,
                                      earliest_start[k] + duration[k], latest_end[k]};
  }
  for (size_t i = 0; i < n; ++i)
    for (int p : reduction.predecessors(static_cast<int>(i)))
      plan.precedences.emplace_back(p, static_cast<int>(i));
  std::sort(plan.precedences.begin(), plan.precedences.end());
  return result;
}

}  // namespace sc::plan
