// report.html as a browser sees it: a small restaurant campaign rendered by headless
// Chromium (--dump-dom gives the DOM after parsing), which must hold the summary table,
// one results table and one Gantt chart (an <svg> with the plans) per problem, and both
// plots. Skipped when Debian's chromium is not installed.
#include <gtest/gtest.h>

#include <cstdlib>

#include "cli_test.hpp"

namespace sc::evaluation {
namespace {

using plan::test::count;
using plan::test::read_file;

class ReportRender : public plan::test::CliTest {};

TEST_F(ReportRender, ChromiumSeesTheTableEveryGanttChartAndThePlots) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium is not installed";
  const std::string shop = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
  const std::string out = (dir_ / "campaign").string();
  ASSERT_EQ(run("compare " + shop + "/restaurant.lisp " + shop + "/world.lisp " + shop + "/serve-coffee-1.lisp " +
                shop + "/move-object-1.lisp " + shop + "/serve-coffee-unknown.lisp --all-problems --model " + shop +
                "/restaurant.model --time-limit 2 --out " + out),
            0)
      << err_;
  const std::string dom = (dir_ / "dom.html").string();
  // A private profile folder: nothing of the user's browser is read or written. A browser
  // that does not finish (seen once on a heavily loaded machine) fails the test after 120 s
  // instead of holding the whole suite.
  std::string command = "timeout 120 chromium --headless --no-sandbox --disable-gpu --user-data-dir=" + (dir_ / "profile").string() +
                        " --dump-dom file://" + out + "/report.html >" + dom + " 2>/dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::string text = read_file(dom);
  EXPECT_EQ(count(text, "<table class=\"summary\">"), 1u) << text.substr(0, 2000);
  // Every pipeline has its summary row; the causal post-pass plans all three problems (SHOP2
  // does) and every one of its orders replays.
  for (const char* pipeline : {"shop", "shop+postpass", "shop+causal", "chimp-translated", "chimp-parallel"})
    EXPECT_NE(text.find("<tr><td>" + std::string(pipeline) + "</td>"), std::string::npos) << pipeline;
  EXPECT_NE(text.find("<tr><td>shop+causal</td><td class=\"n\">3/3</td><td class=\"n\">3/3</td>"), std::string::npos);
  EXPECT_EQ(count(text, "<table class=\"results\">"), 3u);
  EXPECT_EQ(count(text, "<figure class=\"gantt\">"), 3u);
  // Each Gantt figure holds an SVG with the charts of the pipelines that planned (shop and
  // shop+postpass at least).
  size_t at = 0;
  for (int i = 0; i < 3; ++i) {
    at = text.find("<figure class=\"gantt\">", at);
    ASSERT_NE(at, std::string::npos);
    size_t end = text.find("</figure>", at);
    std::string figure = text.substr(at, end - at);
    EXPECT_NE(figure.find("<svg"), std::string::npos) << figure.substr(0, 300);
    EXPECT_GE(count(figure, "<g class=\"plan\">"), 2u) << figure.substr(0, 300);
    at = end;
  }
  EXPECT_EQ(count(text, "class=\"plot\""), 2u);
  for (const char* problem : {"SERVE-COFFEE-1", "MOVE-OBJECT-1", "SERVE-COFFEE-UNKNOWN"})
    EXPECT_NE(text.find("id=\"problem-" + std::string(problem) + "\""), std::string::npos) << problem;
}

}  // namespace
}  // namespace sc::evaluation
