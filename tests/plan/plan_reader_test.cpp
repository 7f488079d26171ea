#include "plan/plan_reader.hpp"

#include <gtest/gtest.h>

#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

Plan read_text(const std::string& text, const std::string& name = "plan.txt") {
  return read_shop_plan(test::add_source(name, text));
}

std::string error_of(const std::string& text, const std::string& name) {
  try {
    read_text(text, name);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

TEST(PlanReader, ReadsTheOracleFormat) {
  Plan plan = read_text(
      ";; SHOP3 4.3.1 first plan\n"
      ";; length: 3  cost: 2.5\n"
      "(!DROP BANJO) 1.0\n"
      "(!!PREPROCESSING \"./pfile18.lisp\") 0\n"
      "(!!RETRACT ((COMMUNICATE_SOIL_DATA  WAYPOINT4))) 1.5d0\n");
  ASSERT_EQ(plan.actions.size(), 3u);
  EXPECT_EQ(plan.planner, "shop");
  EXPECT_EQ(plan.actions[0].name, "!DROP");
  EXPECT_EQ(plan.actions[0].args, (std::vector<std::string>{"BANJO"}));
  EXPECT_EQ(plan.actions[0].cost, "1.0");
  EXPECT_EQ(plan.actions[1].args, (std::vector<std::string>{"\"./pfile18.lisp\""}));
  EXPECT_EQ(plan.actions[1].cost, "0");
  EXPECT_EQ(plan.actions[2].args, (std::vector<std::string>{"((COMMUNICATE_SOIL_DATA WAYPOINT4))"}));
  EXPECT_EQ(plan.actions[2].cost, "1.5d0");
  EXPECT_EQ(plan.total_cost, "2.5d0");
  EXPECT_TRUE(plan.precedences.empty());
  EXPECT_FALSE(plan.actions[0].time);
}

TEST(PlanReader, ReadsShopchimpOutputAndPrintedPlanLists) {
  Plan plan = read_text("; plan 1\n(!move_base area1)\n(!tuck_arms |Odd Sym| \"a ) b\")  ; two\n#| block\n|#(!noop)\n");
  ASSERT_EQ(plan.actions.size(), 3u);
  EXPECT_EQ(plan.actions[1].args, (std::vector<std::string>{"|Odd Sym|", "\"a ) b\""}));
  EXPECT_EQ(plan.actions[2].name, "!noop");
  EXPECT_TRUE(plan.actions[2].args.empty());
  EXPECT_EQ(plan.total_cost, "");

  plan = read_text("((!A X) 1.0 (!B) 2 (!C Y Z) 1/2)");
  ASSERT_EQ(plan.actions.size(), 3u);
  EXPECT_EQ(plan.actions[2].cost, "1/2");
  EXPECT_EQ(plan.total_cost, "3.5");  // single-float contagion

  EXPECT_TRUE(read_text("NIL\n").actions.empty());
  EXPECT_TRUE(read_text("()").actions.empty());
  EXPECT_TRUE(read_text(";; nothing\n").actions.empty());
}

TEST(PlanReader, SelectsOnePlanOfSeveral) {
  uint32_t text = test::add_source("two.txt",
                                   "; problem P\n; plan 1 of 2: length 1, cost 1.0\n(!A)\n"
                                   "; plan 2 of 2: length 2, cost 2.0\n(!B)\n(!C X)\n");
  EXPECT_EQ(read_shop_plan(text).actions.size(), 1u);
  Plan second = read_shop_plan(text, 2);
  ASSERT_EQ(second.actions.size(), 2u);
  EXPECT_EQ(second.actions[1].args, (std::vector<std::string>{"X"}));
  try {
    read_shop_plan(text, 3);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.render(), "two.txt:1:1: error: plan 3 was asked for, but the file holds 2 plan(s)");
  }

  uint32_t lisp = test::add_source("plans.lisp", "(((!A X) 1.0) NIL ((!B) 1.0 (!C) 1.0))\n");
  EXPECT_EQ(read_shop_plan(lisp, 1).actions.size(), 1u);
  EXPECT_TRUE(read_shop_plan(lisp, 2).actions.empty());
  EXPECT_EQ(read_shop_plan(lisp, 3).total_cost, "2.0");
  EXPECT_THROW(read_shop_plan(lisp, 4), Error);
  EXPECT_THROW(read_shop_plan(test::add_source("one.lisp", "((!A) 1.0)"), 2), Error);
}

TEST(PlanReader, ReportsMalformedPlansWithTheirLocation) {
  EXPECT_EQ(error_of("(!A x)\n(!B y\n", "e1.plan"),
            "e1.plan:2:1: error: list opened here is never closed: expected ')'");
  EXPECT_EQ(error_of("(!A x) 1.0 2.0\n", "e2.plan"),
            "e2.plan:1:12: error: expected an action such as (!op arg...), found the number '2.0' (a cost "
            "may follow each action only once)");
  EXPECT_EQ(error_of("(!A x))\n", "e3.plan"), "e3.plan:1:7: error: unexpected ')' with no list open");
  EXPECT_EQ(error_of("  (!A \"open)\n", "e4.plan"),
            "e4.plan:1:7: error: string opened here is never closed: expected \"");
  EXPECT_EQ(error_of("(!A 'x)\n", "e5.plan"),
            "e5.plan:1:5: error: expected an action or an argument, found the quote character ''' (plans "
            "hold ground data only)");
  EXPECT_EQ(error_of("(1 2)\n", "e6.plan"), "e6.plan:1:1: error: expected an action such as (!op arg...), found '(1 2)'");
  EXPECT_EQ(error_of("!A\n", "e7.plan"), "e7.plan:1:1: error: expected an action such as (!op arg...), found '!A'");
  EXPECT_EQ(error_of(std::string(5000, '('), "e8.plan"), "e8.plan:1:1001: error: lists nested more than 1000 deep");
}

TEST(PlanNumbers, ReadsLispNumberSyntax) {
  EXPECT_EQ(parse_number("1.0"), 1.0);
  EXPECT_EQ(parse_number("0"), 0.0);
  EXPECT_EQ(parse_number("-3/4"), -0.75);
  EXPECT_EQ(parse_number("1.5d0"), 1.5);
  EXPECT_EQ(parse_number("2.5e1"), 25.0);
  EXPECT_EQ(parse_number(".5"), 0.5);
  EXPECT_EQ(parse_number("3.4342424964904783d0"), 3.4342424964904783);
  EXPECT_FALSE(parse_number("d0"));
  EXPECT_FALSE(parse_number("1/0"));
  EXPECT_FALSE(parse_number("BANJO"));
  EXPECT_FALSE(parse_number("1.2.3"));
  EXPECT_FALSE(parse_number("-"));
  EXPECT_EQ(parse_lisp_number("12")->kind, LispNumber::kInteger);
  EXPECT_EQ(parse_lisp_number("12.")->kind, LispNumber::kInteger);
  EXPECT_EQ(parse_lisp_number("1.0")->kind, LispNumber::kSingle);
  EXPECT_EQ(parse_lisp_number("1e3")->kind, LispNumber::kSingle);
  EXPECT_EQ(parse_lisp_number("1.0D0")->kind, LispNumber::kDouble);
  EXPECT_EQ(parse_number("0.001"), static_cast<double>(0.001f));  // a single-float
  EXPECT_EQ(print_lisp_number({LispNumber::kInteger, 16}), "16");
  EXPECT_EQ(print_lisp_number({LispNumber::kSingle, 16}), "16.0");
  EXPECT_EQ(print_lisp_number({LispNumber::kSingle, static_cast<double>(0.002f)}), "0.002");
  EXPECT_EQ(print_lisp_number({LispNumber::kDouble, 3}), "3.0d0");
  EXPECT_EQ(print_lisp_number({LispNumber::kDouble, 1e20}), "1.0d20");
  EXPECT_EQ(print_lisp_number({LispNumber::kDouble, 0.1 + 0.2}), "0.30000000000000004d0");
}

// Every oracle plan: the number of steps equals results.tsv's plan_length, and the costs
// add up to plan_cost, to the printed digit.
TEST(PlanReader, ReadsEveryOracleShop3Plan) {
  std::string root = test::shared_dir() + "/oracle/shop3";
  if (!test::exists(root + "/results.tsv")) GTEST_SKIP() << "no oracle data at " << root;
  size_t read = 0;
  for (const auto& row : test::read_tsv(root + "/results.tsv")) {
    if (row.at("status") != "ok" || row.at("plan_file").empty()) continue;
    std::string path = root + "/" + row.at("plan_file");
    ASSERT_TRUE(test::exists(path)) << path;
    Plan plan = load_shop_plan(path);
    EXPECT_EQ(std::to_string(plan.actions.size()), row.at("plan_length")) << path;
    // Summed in plan order with Lisp's contagion and printed as SHOP3 printed it.
    EXPECT_EQ(plan.total_cost, row.at("plan_cost")) << path;
    ++read;
  }
  EXPECT_GT(read, 300u);
}

}  // namespace
}  // namespace sc::plan
