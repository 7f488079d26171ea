// `shopchimp chimp ... --gantt --format json` on the bundled restaurant domain: one Gantt
// lane per declared state variable, each with the segments the JSON output lists.
#include <gtest/gtest.h>

#include <sstream>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

const std::string kRestaurant = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant";

// "P(v)" for every value v of every `(StateVariable P 1 v...)` line of a .ddl file.
std::vector<std::string> declared_state_variables(const std::string& ddl) {
  std::vector<std::string> names;
  std::istringstream lines(ddl);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("(StateVariable ", 0) != 0) continue;
    std::istringstream words(line.substr(1, line.find(')') - 1));
    std::string keyword, predicate, position;
    words >> keyword >> predicate >> position;
    EXPECT_EQ(position, "1") << line;
    for (std::string value; words >> value;) names.push_back(predicate + "(" + value + ")");
  }
  return names;
}

class ChimpGanttCli : public test::CliTest {};

TEST_F(ChimpGanttCli, ServeCoffeeHasALanePerStateVariableAndJsonTimelines) {
  std::string svg_path = (dir_ / "serve.svg").string();
  ASSERT_EQ(run("chimp " + kRestaurant + "/restaurant.ddl " + kRestaurant + "/serve_coffee.pdl --format json --gantt " +
                svg_path),
            0)
      << err_;
  std::string svg = test::read_file(svg_path);
  EXPECT_EQ(test::xml_syntax_error(svg), "");
  EXPECT_EQ(test::json_syntax_error(out_), "") << out_;
  std::vector<std::string> variables = declared_state_variables(test::read_file(kRestaurant + "/restaurant.ddl"));
  ASSERT_EQ(variables.size(), 10u);
  EXPECT_EQ(test::count(svg, "<rect class=\"state-lane\""), variables.size());
  size_t timelines_at = out_.find("\"timelines\": [");
  ASSERT_NE(timelines_at, std::string::npos) << out_;
  std::string timelines = out_.substr(timelines_at);
  for (const std::string& name : variables) {
    EXPECT_NE(svg.find(">" + name + "</text>"), std::string::npos) << name;
    EXPECT_EQ(test::count(timelines, "{\"name\": \"" + name + "\""), 1u) << name;
  }
  // Both outputs show the same values: a rectangle per segment.
  size_t segments = test::count(timelines, "{\"value\": ");
  EXPECT_GE(segments, 2 * variables.size() - 1);  // all but On(sugarPot1) change
  EXPECT_EQ(test::count(svg, "<rect class=\"segment\""), segments);
}

}  // namespace
}  // namespace sc::plan
