// The report from records: summary medians by hand, one Gantt figure per finished problem,
// well-formed plots, deterministic bytes.
#include "evaluation/report.hpp"

#include <gtest/gtest.h>

#include "evaluation/plots.hpp"
#include "test_support.hpp"

namespace sc::evaluation {
namespace {

RecordRow row(std::string pipeline, std::string actions, std::string makespan, std::string planning,
              std::string valid = "yes") {
  RecordRow r;
  r.pipeline = std::move(pipeline);
  r.actions = std::move(actions);
  r.makespan_ms = std::move(makespan);
  r.planning_ms = std::move(planning);
  r.max_parallelism = r.actions == "-" ? "-" : "1";
  r.valid = std::move(valid);
  r.status = r.actions == "-" ? "no-plan: none" : "ok";
  return r;
}

ReportInput input() {
  ReportInput in;
  in.pipelines = {"shop", "chimp"};
  in.settings = {{"model", "m.model"}};
  in.problems = {"A", "B", "C", "D"};
  in.records = {{"A", 10, {row("shop", "4", "400", "1.0"), row("chimp", "3", "100", "10.0")}},
                {"B", 20, {row("shop", "6", "600", "2.0"), row("chimp", "-", "-", "50.0", "-")}},
                {"C", 40, {row("shop", "8", "800", "3.0"), row("chimp", "5", "400", "1000.0", "no")}}};
  for (const auto& r : in.records) {
    in.gantt[r.problem] = "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><g class=\"plan\"/></svg>\n";
    in.plan_files[r.problem] = "problems/" + r.problem;
  }
  return in;
}

TEST(Report, SummaryMediansByHand) {
  std::string md = report_markdown(input());
  // shop: makespans 400 600 800 -> 600; planning 1 2 3 -> 2.0; ratio 1.
  EXPECT_NE(md.find("| shop | 3/3 | 3/3 | 600 | 1.000 | 2.0 |"), std::string::npos) << md;
  // chimp: plans on A and C: makespans 100 400 -> 250; ratios 0.25, 0.5 -> 0.375; planning 10, 1000 -> 505.0.
  EXPECT_NE(md.find("| chimp | 2/3 | 1/3 | 250 | 0.375 | 505.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("3 of 4 problems finished. model: m.model."), std::string::npos) << md;
  EXPECT_NE(md.find("Not finished yet: D"), std::string::npos) << md;
  EXPECT_NE(md.find("![Gantt charts of B](problems/B/gantt.svg)"), std::string::npos) << md;
}

TEST(Report, HtmlIsSelfContainedWithTablesPlotsAndEveryGantt) {
  std::string html = report_html(input());
  EXPECT_EQ(plan::test::count(html, "<table class=\"summary\">"), 1u);
  EXPECT_EQ(plan::test::count(html, "<table class=\"results\">"), 3u);
  EXPECT_EQ(plan::test::count(html, "<figure class=\"gantt\">"), 3u);
  EXPECT_EQ(plan::test::count(html, "<g class=\"plan\"/>"), 3u);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);  // declarations stripped for inline use
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
  EXPECT_EQ(report_html(input()), html);
}

TEST(Plots, BarsAndPointsForPlansOnly) {
  ReportInput in = input();
  std::string bars = makespan_plot_svg(in.records, in.pipelines);
  EXPECT_EQ(plan::test::xml_syntax_error(bars), "");
  EXPECT_EQ(plan::test::count(bars, "class=\"bar\""), 5u);  // 3 shop + 2 chimp
  EXPECT_NE(bars.find("<title>C chimp: 400 ms</title>"), std::string::npos);
  std::string points = planning_time_plot_svg(in.records, in.pipelines);
  EXPECT_EQ(plan::test::xml_syntax_error(points), "");
  EXPECT_EQ(plan::test::count(points, "class=\"point\""), 5u);
  // Log scale: ticks 0.1 ... 1000 ms.
  for (const char* tick : {">0.1</text>", ">1</text>", ">10</text>", ">100</text>", ">1000</text>"})
    EXPECT_NE(points.find(tick), std::string::npos) << tick;
}

TEST(Report, Median) {
  EXPECT_FALSE(median({}).has_value());
  EXPECT_EQ(*median({3, 1, 2}), 2);
  EXPECT_EQ(*median({4, 1, 3, 2}), 2.5);
}

}  // namespace
}  // namespace sc::evaluation
