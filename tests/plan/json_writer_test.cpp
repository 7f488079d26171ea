#include "plan/json_writer.hpp"

#include <gtest/gtest.h>

#include "plan/json.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

TEST(JsonQuote, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(json_quote("plain"), "\"plain\"");
  EXPECT_EQ(json_quote("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_quote("line\nnext\ttab\rcr"), "\"line\\nnext\\ttab\\rcr\"");
  EXPECT_EQ(json_quote(std::string_view("\x01\x1f\b\f", 4)), "\"\\u0001\\u001f\\b\\f\"");
  EXPECT_EQ(json_quote(std::string_view("nul\0x", 5)), "\"nul\\u0000x\"");
  EXPECT_EQ(json_quote("/ and \x7f stay"), "\"/ and \x7f stay\"");
}

TEST(JsonQuote, KeepsValidUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(json_quote("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "\"caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80\"");
  EXPECT_EQ(json_quote("\xff"), "\"\\ufffd\"");
  EXPECT_EQ(json_quote("x\xc3"), "\"x\\ufffd\"");               // truncated sequence
  EXPECT_EQ(json_quote("\xc0\xaf"), "\"\\ufffd\\ufffd\"");        // overlong '/'
  EXPECT_EQ(json_quote("\xed\xa0\x80"), "\"\\ufffd\\ufffd\\ufffd\"");  // UTF-16 surrogate
  EXPECT_EQ(json_quote("\xf4\x90\x80\x80"), "\"\\ufffd\\ufffd\\ufffd\\ufffd\"");  // > U+10FFFF
}

TEST(JsonQuote, EveryByteValueGivesValidJson) {
  std::string all;
  for (int c = 0; c < 256; ++c) all += static_cast<char>(c);
  EXPECT_EQ(test::json_syntax_error(json_quote(all)), "");
}

Plan small_plan() {
  Plan plan;
  plan.planner = "shop";
  plan.problem = "p1";
  plan.total_cost = "2.0";
  Action pick = test::make_action("!PICK", {"\"a b\"", "X"}, {"arm"});
  pick.cost = "1.0";
  pick.time = TimeWindow{0, 1, 2, 3};
  pick.task = 1;
  Action drop = test::make_action("!DROP", {});
  drop.cost = "1.0";
  drop.time = TimeWindow{2, 3, 4, 5};
  plan.actions = {pick, drop};
  plan.precedences = {{0, 1}};
  plan.tree = {TaskNode{"deliver", {"X"}, "m-deliver", -1, {1}, -1},
               TaskNode{"!PICK", {"\"a b\"", "X"}, "", 0, {}, 0}};
  return plan;
}

TEST(PlanJson, WritesTheDocumentedLayout) {
  std::string expected = R"({
  "format": "shopchimp-plan-1",
  "planner": "shop",
  "problem": "p1",
  "time_unit": "",
  "total_cost": "2.0",
  "makespan": 4,
  "actions": [
    {"id": 0, "name": "!PICK", "args": ["\"a b\"", "X"], "cost": "1.0", "time": {"earliest_start": 0, "latest_start": 1, "earliest_end": 2, "latest_end": 3}, "resources": ["arm"], "task": 1},
    {"id": 1, "name": "!DROP", "args": [], "cost": "1.0", "time": {"earliest_start": 2, "latest_start": 3, "earliest_end": 4, "latest_end": 5}, "resources": [], "task": null}
  ],
  "precedences": [
    [0, 1]
  ],
  "tree": [
    {"id": 0, "name": "deliver", "args": ["X"], "method": "m-deliver", "parent": null, "children": [1], "action": null},
    {"id": 1, "name": "!PICK", "args": ["\"a b\"", "X"], "method": null, "parent": 0, "children": [], "action": 0}
  ]
}
)";
  EXPECT_EQ(plan_json(small_plan()), expected);
}

TEST(PlanJson, TimelinesFollowTheTreeOnlyWhenThePlanHasThem) {
  Plan plan = small_plan();
  plan.timelines = {StateTimeline{"At(r)", {StateSegment{"a", 0, 1, -1, 0}, StateSegment{"b", 2, 3, 0, -1}}},
                    StateTimeline{"Idle", {}}};
  std::string text = plan_json(plan);
  EXPECT_EQ(test::json_syntax_error(text), "") << text;
  std::string expected_tail = R"json(    {"id": 1, "name": "!PICK", "args": ["\"a b\"", "X"], "method": null, "parent": 0, "children": [], "action": 0}
  ],
  "timelines": [
    {"name": "At(r)", "segments": [
      {"value": "a", "earliest_start": 0, "earliest_end": 1, "opened_by": null, "closed_by": 0},
      {"value": "b", "earliest_start": 2, "earliest_end": 3, "opened_by": 0, "closed_by": null}
    ]},
    {"name": "Idle", "segments": []}
  ]
}
)json";
  ASSERT_GE(text.size(), expected_tail.size());
  EXPECT_EQ(text.substr(text.size() - expected_tail.size()), expected_tail);
  EXPECT_EQ(plan_json(small_plan()).find("timelines"), std::string::npos);
}

TEST(PlanJson, RejectsTimelinesNamingMissingActions) {
  Plan plan = small_plan();
  plan.timelines = {StateTimeline{"At(r)", {StateSegment{"a", 0, 1, -1, 2}}}};
  EXPECT_THROW(plan_json(plan), Error);
  plan.timelines = {StateTimeline{"At(r)", {StateSegment{"a", 3, 1, -1, -1}}}};
  EXPECT_THROW(plan_json(plan), Error);
}

TEST(PlanJson, EmptyAndUntimedPlansAreValidJson) {
  Plan empty;
  std::string text = plan_json(empty);
  EXPECT_EQ(test::json_syntax_error(text), "") << text;
  EXPECT_NE(text.find("\"makespan\": 0,"), std::string::npos);
  EXPECT_NE(text.find("\"actions\": [],"), std::string::npos);

  Plan untimed;
  untimed.actions = {test::make_action("!A")};
  text = plan_json(untimed);
  EXPECT_EQ(test::json_syntax_error(text), "") << text;
  EXPECT_NE(text.find("\"makespan\": null,"), std::string::npos);
  EXPECT_NE(text.find("\"total_cost\": null,"), std::string::npos);
}

TEST(PlanJson, HostileNamesStayValidJson) {
  Plan plan = small_plan();
  plan.planner = "a\"b\\";
  plan.actions[0].args = {"|odd\nsymbol|", "\"\\\"\"", "\x01\xff"};
  plan.tree[0].method = "m\t1";
  std::string text = plan_json(plan);
  EXPECT_EQ(test::json_syntax_error(text), "") << text;
  EXPECT_EQ(plan_json(plan), text);  // same plan, same bytes
}

TEST(PlanJson, RejectsInconsistentPlans) {
  Plan plan = small_plan();
  plan.precedences.emplace_back(0, 7);
  EXPECT_THROW(plan_json(plan), Error);
}

}  // namespace
}  // namespace sc::plan
