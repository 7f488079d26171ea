// The JSON plan reader (plan/json_reader.hpp): what plan_json writes reads back, and broken
// input is an error at its file:line:col.
#include <gtest/gtest.h>

#include "plan/json_reader.hpp"
#include "plan/json_writer.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::plan {
namespace {

uint32_t add(const std::string& text) { return SourceManager::global().add("test.json", text); }

std::string error_of(const std::string& text) {
  try {
    read_json_plan(add(text));
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

TEST(JsonReader, ReadsBackWhatTheWriterWrites) {
  Plan plan;
  plan.planner = "chimp";
  plan.problem = "p \"1\"";
  plan.time_unit = "ms";
  Action a;
  a.name = "!move_base";
  a.args = {"trixi1", "\"a\\b\"", "é"};
  a.time = TimeWindow{0, 5, 10, 20};
  a.resources = {"RobotAt(trixi1)"};
  Action b;
  b.name = "!PICK";
  b.cost = "1.0";
  b.time = TimeWindow{10, 20, 30, 40};
  plan.actions = {a, b};
  plan.precedences = {{0, 1}};
  const Plan back = read_json_plan(add(plan_json(plan) + plan_json(plan)), 2);
  EXPECT_EQ(back.planner, "chimp");
  EXPECT_EQ(back.problem, plan.problem);
  ASSERT_EQ(back.actions.size(), 2u);
  EXPECT_EQ(back.actions[0].name, "!move_base");
  EXPECT_EQ(back.actions[0].args, a.args);
  EXPECT_EQ(back.actions[0].time->latest_end, 20);
  EXPECT_EQ(back.actions[0].resources, a.resources);
  EXPECT_EQ(back.actions[1].cost, "1.0");
  EXPECT_EQ(back.precedences, plan.precedences);
  const Plan wrapped = read_json_plan(add("{\"makespan\": 3, \"plan\": " + plan_json(plan) + "}"));
  EXPECT_EQ(wrapped.actions.size(), 2u);
}

TEST(JsonReader, ErrorsNameTheirLocation) {
  EXPECT_EQ(error_of("null\n"), "test.json:1:1: error: this plan is null: the planner found no plan");
  EXPECT_NE(error_of("{\"format\": \"x\"}").find("test.json:1:12: error: expected \"format\": \"shopchimp-plan-1\""),
            std::string::npos);
  EXPECT_NE(error_of("{\"format\": \"shopchimp-plan-1\", \"actions\": [\n {\"name\": \"!a\"}]}")
                .find("test.json:2:2: error: expected a member \"args\""),
            std::string::npos);
  EXPECT_NE(error_of("{\"format\": \"shopchimp-plan-1\",\n \"actions\": [], \"precedences\": [[0, 1]]}")
                .find("test.json:2:33: error: expected action ids below 0 (the number of actions)"),
            std::string::npos);
  EXPECT_NE(error_of("{\"a\": [1, }").find("test.json:1:11: error: expected a JSON value but found '}'"), std::string::npos);
  EXPECT_NE(error_of("{\"a\": \"x").find("expected '\"' to end the string but found the end of the file"), std::string::npos);
  EXPECT_NE(error_of(std::string(1000, '[')).find("at most 256 nested"), std::string::npos);
  EXPECT_NE(error_of("").find("the file is empty"), std::string::npos);
}

// A schedule times every action or none, and each window is non-empty (the fuzzer's plan
// reader target found a partly timed plan read as if it were consistent).
TEST(JsonReader, TimeWindowsAreOnEveryActionOrNoneAndNonEmpty) {
  const std::string timed = "\"time\": {\"earliest_start\": 0, \"latest_start\": 5, \"earliest_end\": 2, \"latest_end\": 7}";
  const std::string head = "{\"format\": \"shopchimp-plan-1\", \"actions\": [\n";
  EXPECT_NE(error_of(head + "{\"name\": \"!a\", \"args\": [], " + timed + "},\n {\"name\": \"!b\", \"args\": []}]}")
                .find("test.json:3:2: error: expected a \"time\" window on every action or on none, but action 1 lacks one"),
            std::string::npos);
  const std::string empty = "\"time\": {\"earliest_start\": 6, \"latest_start\": 5, \"earliest_end\": 7, \"latest_end\": 7}";
  EXPECT_NE(error_of(head + "{\"name\": \"!a\", \"args\": [], " + empty + "}]}").find("test.json:2:36: error: expected a time window"),
            std::string::npos);
}

// The decomposition tree (CHIMP's, the verifier's hint) reads back with its links, and a
// link out of range is an error at its place.
TEST(JsonReader, ReadsBackTheDecompositionTree) {
  Plan plan;
  Action a;
  a.name = "!pick";
  a.args = {"mug1"};
  a.task = 1;
  plan.actions = {a};
  TaskNode root;
  root.name = "move_object";
  root.args = {"mug1", "area2"};
  root.method = "method 3";
  root.children = {1};
  TaskNode leaf;
  leaf.name = "!pick";
  leaf.args = {"mug1"};
  leaf.parent = 0;
  leaf.action = 0;
  plan.tree = {root, leaf};
  const Plan back = read_json_plan(add(plan_json(plan)));
  ASSERT_EQ(back.tree.size(), 2u);
  EXPECT_EQ(back.actions[0].task, 1);
  EXPECT_EQ(back.tree[0].name, "move_object");
  EXPECT_EQ(back.tree[0].args, root.args);
  EXPECT_EQ(back.tree[0].method, "method 3");
  EXPECT_EQ(back.tree[0].parent, -1);
  EXPECT_EQ(back.tree[0].children, std::vector<int>{1});
  EXPECT_EQ(back.tree[0].action, -1);
  EXPECT_EQ(back.tree[1].parent, 0);
  EXPECT_EQ(back.tree[1].action, 0);
  EXPECT_TRUE(back.tree[1].method.empty());

  const std::string head = "{\"format\": \"shopchimp-plan-1\", \"actions\": [],\n\"tree\": [";
  EXPECT_NE(error_of(head + "{\"id\": 0, \"name\": \"t\", \"args\": [], \"parent\": 1}]}")
                .find("test.json:2:55: error: expected a tree node id below 1 as \"parent\""),
            std::string::npos);
  EXPECT_NE(error_of(head + "{\"id\": 1, \"name\": \"t\", \"args\": []}]}")
                .find("test.json:2:10: error: expected tree node 0 to have \"id\": 0"),
            std::string::npos);
  EXPECT_NE(error_of(head + "{\"id\": 0, \"name\": \"t\", \"args\": [], \"action\": 0}]}")
                .find("expected an action id below 0 as \"action\""),
            std::string::npos);
  // In range, but the child does not name its parent back.
  EXPECT_NE(error_of(head + "{\"id\": 0, \"name\": \"t\", \"args\": [], \"children\": [1]},\n"
                            "{\"id\": 1, \"name\": \"u\", \"args\": []}]}")
                .find("test.json:2:9: error: inconsistent unnamed plan: task 0 lists child 1, whose parent is -1"),
            std::string::npos);
}

}  // namespace
}  // namespace sc::plan
