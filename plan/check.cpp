#include "plan/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

bool in_range(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

[[noreturn]] void fail(const Plan& plan, const std::string& what) {
  throw Error(fmt::format("inconsistent {} plan: {}", plan.planner.empty() ? "unnamed" : plan.planner, what));
}

void check_actions(const Plan& plan) {
  size_t timed = 0;
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    const Action& action = plan.actions[i];
    if (action.name.empty()) fail(plan, fmt::format("action {} has no name", i));
    if (action.task != -1 && !in_range(action.task, plan.tree.size()))
      fail(plan, fmt::format("action {} refers to task {} of {}", i, action.task, plan.tree.size()));
    if (action.task != -1 && plan.tree[action.task].action != static_cast<int>(i))
      fail(plan, fmt::format("action {} refers to task {}, which does not refer back", i, action.task));
    if (!action.time) continue;
    ++timed;
    const TimeWindow& t = *action.time;
    if (t.earliest_start > t.latest_start || t.earliest_end > t.latest_end ||
        t.earliest_end < t.earliest_start)
      fail(plan, fmt::format("action {} has an empty time window [{}, {}] [{}, {}]", i,
                             t.earliest_start, t.latest_start, t.earliest_end, t.latest_end));
  }
  if (timed != 0 && timed != plan.actions.size())
    fail(plan, fmt::format("{} of {} actions have time windows (all or none)", timed,
                           plan.actions.size()));
}

void check_tree(const Plan& plan) {
  for (size_t i = 0; i < plan.tree.size(); ++i) {
    const TaskNode& node = plan.tree[i];
    if (node.parent != -1) {
      if (!in_range(node.parent, plan.tree.size()))
        fail(plan, fmt::format("task {} has parent {} of {}", i, node.parent, plan.tree.size()));
      const auto& siblings = plan.tree[node.parent].children;
      if (std::find(siblings.begin(), siblings.end(), static_cast<int>(i)) == siblings.end())
        fail(plan, fmt::format("task {} is not among the children of its parent {}", i, node.parent));
    }
    for (int child : node.children) {
      if (!in_range(child, plan.tree.size()))
        fail(plan, fmt::format("task {} has child {} of {}", i, child, plan.tree.size()));
      if (plan.tree[child].parent != static_cast<int>(i))
        fail(plan, fmt::format("task {} lists child {}, whose parent is {}", i, child,
                               plan.tree[child].parent));
    }
    if (node.action != -1) {
      if (!in_range(node.action, plan.actions.size()))
        fail(plan, fmt::format("task {} refers to action {} of {}", i, node.action, plan.actions.size()));
      if (!node.children.empty()) fail(plan, fmt::format("primitive task {} has children", i));
    }
  }
}

// Parent links agree with child lists (checked above), so a node that no walk from a root
// reaches sits on a cycle; a node reached twice is listed twice.
void check_tree_is_forest(const Plan& plan) {
  std::vector<bool> seen(plan.tree.size(), false);
  std::vector<int> stack;
  for (size_t i = 0; i < plan.tree.size(); ++i)
    if (plan.tree[i].parent == -1) stack.push_back(static_cast<int>(i));
  size_t reached = 0;
  while (!stack.empty()) {
    int node = stack.back();
    stack.pop_back();
    if (seen[node]) fail(plan, fmt::format("task {} is listed twice as a child", node));
    seen[node] = true;
    ++reached;
    for (int child : plan.tree[node].children) stack.push_back(child);
  }
  if (reached != plan.tree.size()) fail(plan, "the decomposition tree has a cycle");
}

// Timelines come from the same timed network as the actions, so they need timed actions.
void check_timelines(const Plan& plan) {
  if (!plan.timelines.empty() && !plan.actions.empty() && !plan.actions.front().time)
    fail(plan, "state-variable timelines in a plan without time windows");
  for (const StateTimeline& timeline : plan.timelines) {
    if (timeline.name.empty()) fail(plan, "a state-variable timeline has no name");
    for (size_t k = 0; k < timeline.segments.size(); ++k) {
      const StateSegment& s = timeline.segments[k];
      if (s.earliest_end < s.earliest_start)
        fail(plan, fmt::format("segment {} of {} ends at {} before it starts at {}", k, timeline.name,
                               s.earliest_end, s.earliest_start));
      for (int action : {s.opened_by, s.closed_by}) {
        if (action != -1 && !in_range(action, plan.actions.size()))
          fail(plan, fmt::format("segment {} of {} refers to action {} of {}", k, timeline.name, action,
                                 plan.actions.size()));
      }
    }
  }
}

}  // namespace

bool has_times(const Plan& plan) {
  for (const auto& action : plan.actions)
    if (!action.time) return false;
  return true;
}

void check_plan(const Plan& plan) {
  check_actions(plan);
  check_tree(plan);
  check_tree_is_forest(plan);
  check_timelines(plan);
  for (const auto& [from, to] : plan.precedences) {
    if (!in_range(from, plan.actions.size()) || !in_range(to, plan.actions.size()))
      fail(plan, fmt::format("precedence {} -> {} with {} actions", from, to, plan.actions.size()));
    if (from == to) fail(plan, fmt::format("action {} precedes itself", from));
  }
}

}  // namespace sc::plan
