// `shopchimp parallelize` end to end: files in, report and SVG out, exit codes.
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

class ParallelizeCli : public test::CliTest {};

const char* const kPlan =
    ";; five actions\n(!A) 1.0\n(!B) 1.0\n(!C) 1.0\n(!D) 1.0\n(!E) 1.0\n";
// See postpass_test: A r1 2, B r2 3, C r1+r2 1, D r3 4, E r1 2.
const char* const kModel =
    "unit s\nresource r1\nresource r2\nresource r3\n"
    "operator !A\n duration 2\n uses r1\noperator !B\n duration 3\n uses r2\n"
    "operator !C\n duration 1\n uses r1 r2\noperator !D\n duration 4\n uses r3\n"
    "operator !E\n duration 2\n uses r1\n";

TEST_F(ParallelizeCli, PrintsTheScheduleAndWritesTheGantt) {
  std::string plan = write("five.plan", kPlan);
  std::string model = write("five.model", kModel);
  std::string svg = (dir_ / "five.svg").string();
  ASSERT_EQ(run("parallelize " + plan + " --model " + model + " --gantt " + svg), 0) << err_;
  EXPECT_NE(out_.find("mode: resource-only\nactions: 5\nserial makespan: 12 s\nparallel makespan: 6 s\nspeed-up: 2.00\n"
                      "max parallelism: 3\n"),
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

TEST_F(ParallelizeCli, WritesJson) {
  std::string plan = write("five.plan", kPlan);
  std::string model = write("five.model", kModel);
  ASSERT_EQ(run("parallelize " + plan + " --model " + model + " --format json"), 0) << err_;
  EXPECT_EQ(test::json_syntax_error(out_), "") << out_;
  EXPECT_NE(out_.find("\"mode\": \"resource-only\",\n  \"serial_makespan\": 12,\n  \"makespan\": 6,\n  \"check\": null,"),
            std::string::npos)
      << out_;
  EXPECT_NE(out_.find("\"planner\": \"shop+postpass\""), std::string::npos);
  EXPECT_NE(out_.find("\"precedences\": ["), std::string::npos);
}

// The lamps of causal_test: (!on a) (!on b) (!off a) (!cut), none sharing a resource.
TEST_F(ParallelizeCli, CausalModeReplaysAndCountsWhatResourceOnlyDrops) {
  std::string domain = write("lamps.lisp",
                             "(defdomain lamps ((:operator (!on ?x) ((power) (not (on ?x))) () ((on ?x)))\n"
                             " (:operator (!off ?x) ((on ?x)) ((on ?x)) ()) (:operator (!cut) ((power)) ((power)) ())))\n"
                             "(defproblem lamps-1 lamps ((power)) ((!on a)))\n");
  std::string plan = write("lamps.plan", "(!ON A)\n(!ON B)\n(!OFF A)\n(!CUT)\n");
  std::string model = write("lamps.model", "operator !on ?x\n duration 2\noperator !off ?x\n duration 1\noperator !cut\n duration 1\n");
  ASSERT_EQ(run("parallelize " + plan + " --model " + model + " --causal --shop " + domain + " --samples 50"), 0) << err_;
  EXPECT_NE(out_.find("mode: causal\n"), std::string::npos) << out_;
  EXPECT_NE(out_.find("parallel makespan: 3 unit\n"), std::string::npos) << out_;
  EXPECT_NE(out_.find("causal dependencies (reduced): 3, not kept by this order: 0\n"), std::string::npos) << out_;
  EXPECT_NE(out_.find("random linearisations failing SHOP replay: 0 of 50\n"), std::string::npos) << out_;
  ASSERT_EQ(run("parallelize " + plan + " --model " + model + " --shop " + domain + " --samples 50"), 0) << err_;
  EXPECT_NE(out_.find("mode: resource-only\n"), std::string::npos) << out_;
  EXPECT_NE(out_.find("parallel makespan: 2 unit\n"), std::string::npos) << out_;
  EXPECT_NE(out_.find("causal dependencies (reduced): 3, not kept by this order: 3\n"), std::string::npos) << out_;
  // All four start at 0: (!off a) before (!on a) fails.
  EXPECT_NE(out_.find("earliest-start order replays in SHOP: yes\n"), std::string::npos) << out_;
  EXPECT_EQ(out_.find("failing SHOP replay: 0 of 50"), std::string::npos) << out_;
  EXPECT_EQ(run("parallelize " + plan + " --model " + model + " --causal"), 2);
  EXPECT_NE(err_.find("--causal needs the SHOP domain and problem"), std::string::npos) << err_;
}

TEST_F(ParallelizeCli, BadInputExitsWithTwoAndALocation) {
  std::string plan = write("five.plan", kPlan);
  std::string model = write("bad.model", "operator !A\n  duration three\n");
  EXPECT_EQ(run("parallelize " + plan + " --model " + model), 2);
  EXPECT_EQ(err_, model + ":2:12: error: expected a duration (a non-negative integer), found 'three'\n");
  std::string huge = write("huge.model", "operator !A\n  duration 9223372036854775807\n");
  EXPECT_EQ(run("parallelize " + plan + " --model " + huge), 2);
  EXPECT_NE(err_.find(huge + ":2:12: error: a duration '9223372036854775807' is too large"), std::string::npos) << err_;
  std::string partial = write("partial.model", "operator !A\n  duration 1\n");
  EXPECT_EQ(run("parallelize " + plan + " --model " + partial), 2);
  EXPECT_EQ(err_, "error: the execution model has no rule for (!B)\n");
  std::string good = write("good.model", kModel);
  EXPECT_EQ(run("parallelize " + (dir_ / "missing.plan").string() + " --model " + good), 2);
  EXPECT_NE(err_.find("cannot open file"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::plan
