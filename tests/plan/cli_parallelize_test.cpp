// `shopchimp parallelize` end to end: files in, report and SVG out, exit codes.
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

class ParallelizeCli : public test::CliTest {};

const char* const kPlan =
    ";; five actions\n(!A) 1.0\n(!B) 1.0\n(!C) 1.0\n(!D) 1.0\n(!E) 1.0\n";
const char* const kMap = "# see postpass_test\n!A r1 2\n!B r2 3\n!C r1,r2 1\n!D r3 4\n!E r1 2\n";

TEST_F(ParallelizeCli, PrintsTheScheduleAndWritesTheGantt) {
  std::string plan = write("five.plan", kPlan);
  std::string map = write("five.tsv", kMap);
  std::string svg = (dir_ / "five.svg").string();
  ASSERT_EQ(run("parallelize " + plan + " --resources " + map + " --gantt " + svg), 0) << err_;
  EXPECT_NE(out_.find("serial makespan: 12\nparallel makespan: 6\nspeed-up: 2.00\nmax parallelism: 3\n"),
            std::string::npos)
      << out_;
  EXPECT_NE(out_.find("precedences (transitive reduction, by plan position):\n  0 -> 2\n  1 -> 2\n  2 -> 4\n"),
            std::string::npos)
      << out_;
  std::string picture = test::read_file(svg);
  EXPECT_EQ(test::xml_syntax_error(picture), "");
  // Serial and parallel sections; C occupies two lanes in each.
  EXPECT_EQ(test::count(picture, "<rect class=\"action\""), 12u);
}

TEST_F(ParallelizeCli, WritesJsonWithDurationOverrides) {
  std::string plan = write("five.plan", kPlan);
  std::string map = write("five.tsv", kMap);
  std::string durations = write("durations.tsv", "!D 10\n");
  ASSERT_EQ(run("parallelize " + plan + " --resources " + map + " --durations " + durations + " --format json"), 0)
      << err_;
  EXPECT_EQ(test::json_syntax_error(out_), "") << out_;
  EXPECT_NE(out_.find("\"serial_makespan\": 18,\n  \"makespan\": 10,"), std::string::npos) << out_;
  EXPECT_NE(out_.find("\"planner\": \"shop+postpass\""), std::string::npos);
}

TEST_F(ParallelizeCli, BadInputExitsWithTwoAndALocation) {
  std::string plan = write("five.plan", kPlan);
  std::string map = write("bad.tsv", "!A r1 2\n!B r2 three\n");
  EXPECT_EQ(run("parallelize " + plan + " --resources " + map), 2);
  EXPECT_EQ(err_, map + ":2:7: error: expected a duration (a non-negative integer), found 'three'\n");
  std::string good_map = write("good.tsv", kMap);
  EXPECT_EQ(run("parallelize " + (dir_ / "missing.plan").string() + " --resources " + good_map), 2);
  EXPECT_NE(err_.find("cannot open file"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::plan
