// The campaign folder with pipelines whose results are known: the CSV rows by hand, resume
// after an interruption, shards merged back into the unsharded campaign, and refusals.
#include "evaluation/campaign.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "fake_pipelines.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::evaluation {
namespace {

namespace fs = std::filesystem;
using plan::test::read_file;

class CampaignTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("shopchimp-campaign-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    null_ = std::fopen("/dev/null", "w");
  }
  void TearDown() override {
    std::fclose(null_);
    fs::remove_all(root_);
  }

  CampaignRun run(test::FakePipelines& pipelines, const std::string& dir, int problems, Shard shard = {},
                  bool isolate = false) {
    CampaignOptions options;
    options.isolate = isolate;
    options.out = (root_ / dir).string();
    options.shard = shard;
    options.settings = {{"model", "fake"}};
    Progress progress(null_, false, static_cast<size_t>(problems));
    return run_campaign(test::fake_problems(problems), pipelines, options, progress);
  }
  std::string file(const std::string& dir, const std::string& name) { return read_file((root_ / dir / name).string()); }

  fs::path root_;
  std::FILE* null_ = nullptr;
};

TEST_F(CampaignTest, ResultsCsvHasTheHeaderAndOneRowPerProblemAndPipeline) {
  test::FakePipelines pipelines;
  CampaignRun done = run(pipelines, "out", 3);
  EXPECT_EQ(done.planned, 3u);
  EXPECT_EQ(done.resumed, 0u);
  // P3: serial 3 x 10 ms in a row; half: chains 0,2 and 1 -> 20 ms, not valid (odd).
  EXPECT_EQ(file("out", "results.csv"),
            "problem,pipeline,actions,makespan_ms,planning_ms,valid,status\n"
            "P1,serial,1,10,1.0,yes,ok\n"
            "P1,half,1,10,2.0,no,ok\n"
            "P1,none,-,-,0.5,-,no-plan: never plans\n"
            "P2,serial,2,20,2.0,yes,ok\n"
            "P2,half,2,10,4.0,yes,ok\n"
            "P2,none,-,-,0.5,-,no-plan: never plans\n"
            "P3,serial,3,30,3.0,yes,ok\n"
            "P3,half,3,20,6.0,no,ok\n"
            "P3,none,-,-,0.5,-,no-plan: never plans\n");
  EXPECT_TRUE(fs::exists(root_ / "out/problems/P2/serial.json"));
  EXPECT_TRUE(fs::exists(root_ / "out/problems/P2/half.json"));
  EXPECT_FALSE(fs::exists(root_ / "out/problems/P2/none.json"));
  EXPECT_EQ(plan::test::json_syntax_error(file("out", "problems/P2/half.json")), "");
  EXPECT_EQ(plan::test::xml_syntax_error(file("out", "problems/P2/gantt.svg")), "");
}

// The failing-linearisation counts travel through result.tsv into linearisations.csv (only
// pipelines whose orders were replayed) and the reports' column; results.csv keeps its header.
TEST_F(CampaignTest, LinearisationFailuresAreCountedPerProblemAndSummed) {
  test::FakePipelines pipelines;
  run(pipelines, "out", 3);
  EXPECT_EQ(file("out", "linearisations.csv"),
            "problem,pipeline,failing,samples\n"
            "P1,half,0,10\n"
            "P2,half,1,10\n"
            "P3,half,2,10\n");
  const std::string csv = file("out", "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "problem,pipeline,actions,makespan_ms,planning_ms,valid,status");
  const std::string md = file("out", "report.md");
  // Summary: 0 + 1 + 2 of 3 x 10 (half: makespans 10 10 20; no "shop" row, so no ratio);
  // serial has no count.
  EXPECT_NE(md.find("| half | 3/3 | 1/3 | 10 | - | 4.0 | 3/30 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| serial | 3/3 | 3/3 | 20 | - | 2.0 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| half | 2 | 10 | 4.0 | 2 | yes | 1/10 | ok |"), std::string::npos) << md;
  EXPECT_NE(file("out", "report.html").find("<th>failing linearisations</th>"), std::string::npos);
}

TEST_F(CampaignTest, AnInterruptedCampaignResumesWithoutRedoingFinishedProblems) {
  test::FakePipelines reference;
  run(reference, "fresh", 5);

  test::FakePipelines first;
  first.interrupt_at = 2;  // killed while planning the third problem
  EXPECT_THROW(run(first, "out", 5), test::Interrupted);
  EXPECT_EQ(first.runs.size(), 2u);
  // What finished is already in the table.
  EXPECT_NE(file("out", "results.csv").find("P2,half"), std::string::npos);
  EXPECT_EQ(file("out", "results.csv").find("P3,"), std::string::npos);

  test::FakePipelines second;
  CampaignRun done = run(second, "out", 5);
  EXPECT_EQ(done.resumed, 2u);
  EXPECT_EQ(done.planned, 3u);
  EXPECT_EQ(second.runs, (std::map<std::string, int>{{"P3", 1}, {"P4", 1}, {"P5", 1}}));
  for (const char* name : {"results.csv", "report.md", "report.html", "problems/P4/gantt.svg"})
    EXPECT_EQ(file("out", name), file("fresh", name)) << name;

  test::FakePipelines third;
  EXPECT_EQ(run(third, "out", 5).planned, 0u);
  EXPECT_TRUE(third.runs.empty());
}

TEST_F(CampaignTest, ShardsMergedEqualTheUnshardedCampaign) {
  test::FakePipelines whole;
  run(whole, "whole", 7);
  test::FakePipelines a;
  test::FakePipelines b;
  test::FakePipelines c;
  EXPECT_EQ(run(a, "s1", 7, {1, 3}).planned, 3u);  // P1 P4 P7
  EXPECT_EQ(run(b, "s2", 7, {2, 3}).planned, 2u);  // P2 P5
  EXPECT_EQ(run(c, "s3", 7, {3, 3}).planned, 2u);  // P3 P6
  EXPECT_EQ(a.runs, (std::map<std::string, int>{{"P1", 1}, {"P4", 1}, {"P7", 1}}));
  // A shard's own report lists what other shards do.
  EXPECT_NE(file("s2", "report.md").find("Not finished yet: P1 P3 P4 P6 P7"), std::string::npos);

  std::vector<std::string> shards = {(root_ / "s3").string(), (root_ / "s1").string(), (root_ / "s2").string()};
  EXPECT_TRUE(merge_campaigns(shards, (root_ / "merged").string()).empty());
  for (const char* name : {"campaign.tsv", "results.csv", "report.md", "report.html", "problems/P5/half.json",
                           "problems/P7/gantt.svg", "problems/P3/result.tsv"})
    EXPECT_EQ(file("merged", name), file("whole", name)) << name;
}

TEST_F(CampaignTest, MergingIncompleteShardsNamesWhatIsMissing) {
  test::FakePipelines a;
  run(a, "s1", 4, {1, 2});
  std::vector<std::string> missing = merge_campaigns({(root_ / "s1").string()}, (root_ / "merged").string());
  EXPECT_EQ(missing, (std::vector<std::string>{"P2", "P4"}));
  EXPECT_NE(file("merged", "report.md").find("2 of 4 problems finished"), std::string::npos);
}

TEST_F(CampaignTest, RefusesAFolderOfAnotherCampaign) {
  test::FakePipelines a;
  run(a, "out", 2);
  test::FakePipelines b;
  try {
    run(b, "out", 3);
    FAIL() << "a different problem list was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("holds a different campaign"), std::string::npos) << e.what();
  }
  test::FakePipelines c;
  run(c, "other", 3);
  EXPECT_THROW(merge_campaigns({(root_ / "out").string(), (root_ / "other").string()}, (root_ / "m").string()), Error);
}

TEST_F(CampaignTest, IsolatedProblemsAreIndependentAndACrashCostsOneProblem) {
  test::FakePipelines reference;
  run(reference, "fresh", 3);
  test::FakePipelines pipelines;
  EXPECT_EQ(run(pipelines, "isolated", 3, {}, true).planned, 3u);
  // Planned in child processes: the parent saw none of it, and the folder is the same.
  EXPECT_TRUE(pipelines.runs.empty());
  EXPECT_EQ(file("isolated", "results.csv"), file("fresh", "results.csv"));

  test::FakePipelines crashing;
  crashing.crash_on = "P2";
  EXPECT_EQ(run(crashing, "crash", 3, {}, true).planned, 3u);
  std::string csv = file("crash", "results.csv");
  EXPECT_NE(csv.find("P2,serial,-,-,-,-,error: the planning process killed by signal 6\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("P3,serial,3,30,3.0,yes,ok\n"), std::string::npos) << csv;
}

TEST(Shard, ParsesIOfNAndRejectsTheRest) {
  Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_TRUE(in_shard(1, s));
  EXPECT_TRUE(in_shard(6, s));
  EXPECT_FALSE(in_shard(2, s));
  for (const char* bad : {"0/3", "4/3", "1/0", "1", "a/b", "1/3x", ""}) EXPECT_THROW(parse_shard(bad), Error) << bad;
}

}  // namespace
}  // namespace sc::evaluation
