#include "plan/json_reader.hpp"

#include <fmt/format.h>

#include <charconv>

#include "plan/check.hpp"
#include "plan/json_value.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

const char* kind_name(JsonValue::Kind k) {
  switch (k) {
    case JsonValue::Null: return "null";
    case JsonValue::Bool: return "a boolean";
    case JsonValue::Number: return "a number";
    case JsonValue::String: return "a string";
    case JsonValue::Array: return "an array";
    case JsonValue::Object: return "an object";
  }
  return "a value";
}

const JsonValue& want(const JsonValue& v, JsonValue::Kind kind, std::string_view what) {
  if (v.kind != kind) throw Error(fmt::format("expected {} as {} but found {}", kind_name(kind), what, kind_name(v.kind)), v.loc);
  return v;
}

const JsonValue& member(const JsonValue& object, std::string_view key, JsonValue::Kind kind) {
  const JsonValue* v = object.find(key);
  if (v == nullptr) throw Error(fmt::format("expected a member \"{}\" in this object", key), object.loc);
  return want(*v, kind, fmt::format("\"{}\"", key));
}

// A string member that may be null or absent (then empty).
std::string optional_string(const JsonValue& object, std::string_view key) {
  const JsonValue* v = object.find(key);
  if (v == nullptr || v->kind == JsonValue::Null) return "";
  return want(*v, JsonValue::String, fmt::format("\"{}\"", key)).text;
}

int64_t integer(const JsonValue& v, std::string_view what) {
  want(v, JsonValue::Number, what);
  int64_t out = 0;
  auto [end, ec] = std::from_chars(v.text.data(), v.text.data() + v.text.size(), out);
  if (ec != std::errc() || end != v.text.data() + v.text.size())
    throw Error(fmt::format("expected an integer as {} but found {}", what, v.text), v.loc);
  return out;
}

Action read_action(const JsonValue& v) {
  want(v, JsonValue::Object, "an action");
  Action a;
  a.name = member(v, "name", JsonValue::String).text;
  if (a.name.empty()) throw Error("expected a non-empty action name", v.find("name")->loc);
  for (const JsonValue& arg : member(v, "args", JsonValue::Array).items) a.args.push_back(want(arg, JsonValue::String, "an argument").text);
  a.cost = optional_string(v, "cost");
  if (const JsonValue* t = v.find("time"); t != nullptr && t->kind != JsonValue::Null) {
    want(*t, JsonValue::Object, "\"time\"");
    TimeWindow w;
    w.earliest_start = integer(member(*t, "earliest_start", JsonValue::Number), "\"earliest_start\"");
    w.latest_start = integer(member(*t, "latest_start", JsonValue::Number), "\"latest_start\"");
    w.earliest_end = integer(member(*t, "earliest_end", JsonValue::Number), "\"earliest_end\"");
    w.latest_end = integer(member(*t, "latest_end", JsonValue::Number), "\"latest_end\"");
    if (w.earliest_start > w.latest_start || w.earliest_end > w.latest_end || w.earliest_end < w.earliest_start)
      throw Error(fmt::format("expected a time window with earliest <= latest start and end, and no end before the "
                              "start, but found [{}, {}] [{}, {}]",
                              w.earliest_start, w.latest_start, w.earliest_end, w.latest_end),
                  t->loc);
    a.time = w;
  }
  if (const JsonValue* r = v.find("resources"); r != nullptr)
    for (const JsonValue& name : want(*r, JsonValue::Array, "\"resources\"").items) a.resources.push_back(want(name, JsonValue::String, "a resource").text);
  return a;
}

// An index member that may be null or absent (then -1), below `limit`.
int optional_index(const JsonValue& object, std::string_view key, int64_t limit, std::string_view of_what) {
  const JsonValue* v = object.find(key);
  if (v == nullptr || v->kind == JsonValue::Null) return -1;
  const int64_t i = integer(*v, fmt::format("\"{}\"", key));
  if (i < 0 || i >= limit) throw Error(fmt::format("expected {} id below {} as \"{}\"", of_what, limit, key), v->loc);
  return static_cast<int>(i);
}

// The decomposition tree: nodes in id order, their links in range (plan/json_writer.cpp).
std::vector<TaskNode> read_tree(const JsonValue& tree, int64_t actions) {
  const std::vector<JsonValue>& items = want(tree, JsonValue::Array, "\"tree\"").items;
  const auto n = static_cast<int64_t>(items.size());
  std::vector<TaskNode> out;
  for (const JsonValue& v : items) {
    want(v, JsonValue::Object, "a tree node");
    if (integer(member(v, "id", JsonValue::Number), "\"id\"") != static_cast<int64_t>(out.size()))
      throw Error(fmt::format("expected tree node {} to have \"id\": {}", out.size(), out.size()), v.loc);
    TaskNode node;
    node.name = member(v, "name", JsonValue::String).text;
    for (const JsonValue& arg : member(v, "args", JsonValue::Array).items)
      node.args.push_back(want(arg, JsonValue::String, "an argument").text);
    node.method = optional_string(v, "method");
    node.parent = optional_index(v, "parent", n, "a tree node");
    if (const JsonValue* c = v.find("children"); c != nullptr)
      for (const JsonValue& child : want(*c, JsonValue::Array, "\"children\"").items) {
        const int64_t i = integer(child, "a child id");
        if (i < 0 || i >= n) throw Error(fmt::format("expected a tree node id below {} as a child", n), child.loc);
        node.children.push_back(static_cast<int>(i));
      }
    node.action = optional_index(v, "action", actions, "an action");
    out.push_back(std::move(node));
  }
  return out;
}

Plan read_plan(const JsonValue& v) {
  if (v.kind == JsonValue::Null) throw Error("this plan is null: the planner found no plan", v.loc);
  want(v, JsonValue::Object, "a plan");
  // A report that carries the plan under "plan" (parallelize --format json).
  if (const JsonValue* inner = v.find("plan"); inner != nullptr && v.find("format") == nullptr) return read_plan(*inner);
  const std::string format = member(v, "format", JsonValue::String).text;
  if (format != "shopchimp-plan-1")
    throw Error(fmt::format("expected \"format\": \"shopchimp-plan-1\" but found \"{}\"", format), v.find("format")->loc);
  Plan plan;
  plan.planner = optional_string(v, "planner");
  plan.problem = optional_string(v, "problem");
  plan.time_unit = optional_string(v, "time_unit");
  plan.total_cost = optional_string(v, "total_cost");
  const std::vector<JsonValue>& actions = member(v, "actions", JsonValue::Array).items;
  for (const JsonValue& a : actions) plan.actions.push_back(read_action(a));
  // A schedule times every action or none (plan/check.hpp).
  for (size_t i = 0; i < plan.actions.size(); ++i)
    if (plan.actions[i].time.has_value() != plan.actions.front().time.has_value())
      throw Error(fmt::format("expected a \"time\" window on every action or on none, but action {} {} one",
                              i, plan.actions[i].time ? "has" : "lacks"),
                  actions[i].loc);
  const auto n = static_cast<int64_t>(plan.actions.size());
  if (const JsonValue* p = v.find("precedences"); p != nullptr) {
    for (const JsonValue& edge : want(*p, JsonValue::Array, "\"precedences\"").items) {
      want(edge, JsonValue::Array, "a precedence [from, to]");
      if (edge.items.size() != 2) throw Error("expected a precedence [from, to] of two action ids", edge.loc);
      int64_t from = integer(edge.items[0], "an action id"), to = integer(edge.items[1], "an action id");
      if (from < 0 || from >= n || to < 0 || to >= n)
        throw Error(fmt::format("expected action ids below {} (the number of actions) in a precedence", n), edge.loc);
      plan.precedences.emplace_back(static_cast<int>(from), static_cast<int>(to));
    }
  }
  if (const JsonValue* t = v.find("tree"); t != nullptr && t->kind != JsonValue::Null) {
    plan.tree = read_tree(*t, n);
    for (size_t i = 0; i < actions.size(); ++i)
      plan.actions[i].task = optional_index(actions[i], "task", static_cast<int64_t>(plan.tree.size()), "a tree node");
    // Links in range may still disagree (a child whose parent is another node, a cycle).
    try {
      check_plan(plan);
    } catch (const Error& e) {
      throw Error(e.what(), t->loc);
    }
  }
  return plan;
}

}  // namespace

Plan read_json_plan(uint32_t file, size_t which) {
  const std::vector<JsonValue> values = read_json_values(file);
  if (values.empty()) throw Error("expected a JSON plan but the file is empty", SourceLoc{file, 1, 1});
  if (which == 0 || which > values.size())
    throw Error(fmt::format("asked for plan {} but the file holds {}", which, values.size()), values.front().loc);
  return read_plan(values[which - 1]);
}

}  // namespace sc::plan
