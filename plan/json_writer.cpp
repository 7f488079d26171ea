#include "plan/json_writer.hpp"

#include <fmt/format.h>

#include "plan/check.hpp"
#include "plan/json.hpp"
#include "plan/schedule.hpp"

namespace sc::plan {

namespace {

std::string string_or_null(const std::string& text) {
  return text.empty() ? "null" : json_quote(text);
}

std::string index_or_null(int index) { return index < 0 ? "null" : std::to_string(index); }

std::string time_json(const std::optional<TimeWindow>& time) {
  if (!time) return "null";
  return fmt::format(
      "{{\"earliest_start\": {}, \"latest_start\": {}, \"earliest_end\": {}, \"latest_end\": {}}}",
      time->earliest_start, time->latest_start, time->earliest_end, time->latest_end);
}

std::string action_json(size_t id, const Action& action) {
  return fmt::format(
      "{{\"id\": {}, \"name\": {}, \"args\": {}, \"cost\": {}, \"time\": {}, \"resources\": {}, "
      "\"task\": {}}}",
      id, json_quote(action.name), json_string_array(action.args), string_or_null(action.cost),
      time_json(action.time), json_string_array(action.resources), index_or_null(action.task));
}

std::string node_json(size_t id, const TaskNode& node) {
  std::string children = "[";
  for (size_t i = 0; i < node.children.size(); ++i)
    children += (i > 0 ? ", " : "") + std::to_string(node.children[i]);
  children += ']';
  return fmt::format(
      "{{\"id\": {}, \"name\": {}, \"args\": {}, \"method\": {}, \"parent\": {}, \"children\": {}, "
      "\"action\": {}}}",
      id, json_quote(node.name), json_string_array(node.args), string_or_null(node.method),
      index_or_null(node.parent), children, index_or_null(node.action));
}

std::string segment_json(const StateSegment& s) {
  return fmt::format(
      "{{\"value\": {}, \"earliest_start\": {}, \"earliest_end\": {}, \"opened_by\": {}, "
      "\"closed_by\": {}}}",
      json_quote(s.value), s.earliest_start, s.earliest_end, index_or_null(s.opened_by),
      index_or_null(s.closed_by));
}

// One segment a line below its timeline's name.
std::string timeline_json(const StateTimeline& timeline) {
  std::string out = "{\"name\": " + json_quote(timeline.name) + ", \"segments\": [";
  for (size_t i = 0; i < timeline.segments.size(); ++i)
    out += (i > 0 ? ",\n      " : "\n      ") + segment_json(timeline.segments[i]);
  out += timeline.segments.empty() ? "]}" : "\n    ]}";
  return out;
}

// "[\n    item,\n    item\n  ]" or "[]".
template <typename Items, typename Render>
std::string json_block(const Items& items, Render render) {
  if (items.empty()) return "[]";
  std::string out = "[\n";
  for (size_t i = 0; i < items.size(); ++i) {
    out += "    " + render(i, items[i]);
    out += i + 1 < items.size() ? ",\n" : "\n";
  }
  out += "  ]";
  return out;
}

}  // namespace

std::string plan_json(const Plan& plan) {
  check_plan(plan);
  std::string out = "{\n";
  out += "  \"format\": \"shopchimp-plan-1\",\n";
  out += "  \"planner\": " + json_quote(plan.planner) + ",\n";
  out += "  \"problem\": " + json_quote(plan.problem) + ",\n";
  out += "  \"time_unit\": " + json_quote(plan.time_unit) + ",\n";
  out += "  \"total_cost\": " + string_or_null(plan.total_cost) + ",\n";
  bool timed = has_times(plan);
  out += "  \"makespan\": " + (timed ? std::to_string(makespan(plan)) : std::string("null")) + ",\n";
  out += "  \"actions\": " +
         json_block(plan.actions, [](size_t i, const Action& a) { return action_json(i, a); }) +
         ",\n";
  out += "  \"precedences\": " +
         json_block(plan.precedences,
                    [](size_t, const std::pair<int, int>& p) {
                      return fmt::format("[{}, {}]", p.first, p.second);
                    }) +
         ",\n";
  out += "  \"tree\": " +
         json_block(plan.tree, [](size_t i, const TaskNode& n) { return node_json(i, n); });
  // Only plans with timelines (CHIMP) have the key, so other plans keep their bytes.
  if (!plan.timelines.empty())
    out += ",\n  \"timelines\": " +
           json_block(plan.timelines, [](size_t, const StateTimeline& t) { return timeline_json(t); });
  out += "\n";
  out += "}\n";
  return out;
}

}  // namespace sc::plan
