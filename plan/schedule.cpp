#include "plan/schedule.hpp"

#include <algorithm>
#include <tuple>
#include <vector>

#include "plan/execution_model.hpp"

namespace sc::plan {

int64_t unit_duration(const Action& /*action*/) { return 1; }

void schedule_serially(Plan& plan, const DurationOf& duration) {
  int64_t now = 0;
  plan.precedences.clear();
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    Action& action = plan.actions[i];
    int64_t end = checked_add(now, duration(action), "the serial makespan");
    action.time = TimeWindow{now, now, end, end};
    now = end;
    if (i > 0) plan.precedences.emplace_back(static_cast<int>(i - 1), static_cast<int>(i));
  }
}

Plan with_times(const Plan& plan) {
  Plan copy = plan;
  bool timed = std::all_of(plan.actions.begin(), plan.actions.end(),
                           [](const Action& a) { return a.time.has_value(); });
  if (!timed) schedule_serially(copy);
  return copy;
}

void scale_times(Plan& plan, int64_t factor, const std::string& unit) {
  for (auto& action : plan.actions) {
    if (!action.time) continue;
    TimeWindow& t = *action.time;
    t = TimeWindow{t.earliest_start * factor, t.latest_start * factor, t.earliest_end * factor,
                   t.latest_end * factor};
  }
  for (auto& timeline : plan.timelines) {
    for (auto& segment : timeline.segments) {
      segment.earliest_start *= factor;
      segment.earliest_end *= factor;
    }
  }
  plan.time_unit = unit;
}

int64_t makespan(const Plan& plan) {
  int64_t end = 0;
  for (const auto& action : plan.actions)
    if (action.time) end = std::max(end, action.time->earliest_end);
  return end;
}

size_t max_parallelism(const Plan& plan) {
  // Sweep over start/end events. At equal times an end of a positive-length action comes
  // first (intervals are half open), then starts, then the ends of instantaneous actions.
  enum Kind { kEnd = 0, kStart = 1, kInstantEnd = 2 };
  std::vector<std::tuple<int64_t, int>> events;
  for (const auto& action : plan.actions) {
    if (!action.time) continue;
    const TimeWindow& t = *action.time;
    events.emplace_back(t.earliest_start, kStart);
    events.emplace_back(t.earliest_end, t.earliest_end > t.earliest_start ? kEnd : kInstantEnd);
  }
  std::sort(events.begin(), events.end());
  size_t running = 0;
  size_t most = 0;
  for (const auto& [time, kind] : events) {
    if (kind == kStart) {
      most = std::max(most, ++running);
    } else {
      --running;
    }
  }
  return most;
}

}  // namespace sc::plan
