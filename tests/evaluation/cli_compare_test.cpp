// `shopchimp compare` on the bundled restaurant domain: one problem as a table, campaigns
// with results.csv, resume, shards + merge, and manifest errors. Expected SHOP numbers are the
// hand-derived ones of domains/shop2/restaurant/README.md (serve-coffee-1: 18 steps, 165 s
// serially, 138 s after the resource post-pass with resources.tsv).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cli_test.hpp"

namespace sc::evaluation {
namespace {

namespace fs = std::filesystem;
using plan::test::count;
using plan::test::read_file;

class CompareCli : public plan::test::CliTest {
 protected:
  const std::string shop = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
  std::string files(const std::vector<std::string>& problems) {
    std::string out = shop + "/restaurant.lisp " + shop + "/world.lisp";
    for (const auto& p : problems) out += " " + shop + "/" + p + ".lisp";
    return out + " --model " + shop + "/resources.tsv --time-limit 3";
  }
  std::string campaign() {
    return files({"serve-coffee-1", "move-object-1", "serve-coffee-unknown"}) +
           " --problem serve-coffee-1 move-object-1 serve-coffee-unknown";
  }
  // results.csv without the measured planning_ms column.
  static std::string without_times(const std::string& csv) {
    std::istringstream in(csv);
    std::string line;
    std::string out;
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string cell; std::getline(fields, cell, ',');) f.push_back(cell);
      if (f.size() >= 5) f.erase(f.begin() + 4);
      for (size_t i = 0; i < f.size(); ++i) out += (i ? "," : "") + f[i];
      out += "\n";
    }
    return out;
  }
};

TEST_F(CompareCli, OneProblemAsATableWithEveryPipeline) {
  std::string svg = (dir_ / "compare.svg").string();
  ASSERT_EQ(run("compare " + files({"serve-coffee-1"}) + " --format markdown --gantt " + svg) <= 1, true) << err_;
  EXPECT_NE(out_.find("| shop | 18 | 165000 | "), std::string::npos) << out_;
  EXPECT_NE(out_.find(" | 1 | yes | ok |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| shop+postpass | 18 | 138000 | "), std::string::npos) << out_;
  EXPECT_NE(out_.find(" | 3 | yes | ok |"), std::string::npos) << out_;
  for (const char* p : {"| shop+causal |", "| chimp-translated |", "| chimp-parallel |"})
    EXPECT_NE(out_.find(p), std::string::npos) << p << "\n" << out_;
  std::string picture = read_file(svg);
  EXPECT_EQ(plan::test::xml_syntax_error(picture), "");
  EXPECT_GE(count(picture, "<g class=\"plan\">"), 2u);
}

TEST_F(CompareCli, ACampaignWritesCsvReportsAndPlansAndResumes) {
  std::string out = (dir_ / "campaign").string();
  ASSERT_EQ(run("compare " + campaign() + " --out " + out), 0) << err_;
  std::string csv = read_file(out + "/results.csv");
  EXPECT_EQ(csv.rfind("problem,pipeline,actions,makespan_ms,planning_ms,valid,status\n", 0), 0u) << csv;
  EXPECT_EQ(count(csv, "\n"), 1u + 3 * 5) << csv;
  EXPECT_NE(csv.find("SERVE-COFFEE-1,shop,18,165000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("SERVE-COFFEE-1,shop+postpass,18,138000,"), std::string::npos) << csv;
  // Problem order is the command line's.
  EXPECT_LT(csv.find("SERVE-COFFEE-1,"), csv.find("MOVE-OBJECT-1,"));
  EXPECT_LT(csv.find("MOVE-OBJECT-1,"), csv.find("SERVE-COFFEE-UNKNOWN,"));
  for (const char* f : {"/report.md", "/report.html", "/problems/MOVE-OBJECT-1/shop.json",
                        "/problems/MOVE-OBJECT-1/shop+postpass.json", "/problems/MOVE-OBJECT-1/gantt.svg"})
    EXPECT_TRUE(fs::exists(out + f)) << f;
  std::string html = read_file(out + "/report.html");
  EXPECT_EQ(count(html, "<figure class=\"gantt\">"), 3u);
  // Not a terminal: plain progress lines.
  EXPECT_NE(err_.find("[3/3] SERVE-COFFEE-UNKNOWN: "), std::string::npos) << err_;
  EXPECT_EQ(err_.find('\r'), std::string::npos);

  ASSERT_EQ(run("compare " + campaign() + " --out " + out), 0) << err_;
  EXPECT_NE(out_.find("3 problems in this run: 0 planned, 3 already finished"), std::string::npos) << out_;
  fs::remove(out + "/problems/MOVE-OBJECT-1/result.tsv");  // as if killed while planning it
  ASSERT_EQ(run("compare " + campaign() + " --out " + out), 0) << err_;
  EXPECT_NE(out_.find("3 problems in this run: 1 planned, 2 already finished"), std::string::npos) << out_;
  EXPECT_NE(err_.find("[3/3] MOVE-OBJECT-1: "), std::string::npos) << err_;
  EXPECT_EQ(without_times(read_file(out + "/results.csv")), without_times(csv));
}

TEST_F(CompareCli, ShardsMergeIntoTheUnshardedCampaign) {
  std::string whole = (dir_ / "whole").string();
  ASSERT_EQ(run("compare " + campaign() + " --out " + whole), 0) << err_;
  std::string a = (dir_ / "a").string();
  std::string b = (dir_ / "b").string();
  ASSERT_EQ(run("compare " + campaign() + " --shard 1/2 --out " + a), 0) << err_;
  EXPECT_NE(out_.find("2 problems in this run: 2 planned"), std::string::npos) << out_;
  ASSERT_EQ(run("compare " + campaign() + " --shard 2/2 --out " + b), 0) << err_;
  EXPECT_NE(out_.find("1 problems in this run: 1 planned"), std::string::npos) << out_;
  std::string merged = (dir_ / "merged").string();
  ASSERT_EQ(run("compare --merge " + b + " " + a + " --out " + merged), 0) << err_;
  EXPECT_EQ(without_times(read_file(merged + "/results.csv")), without_times(read_file(whole + "/results.csv")));
  EXPECT_EQ(read_file(merged + "/problems/SERVE-COFFEE-UNKNOWN/shop+postpass.json"),
            read_file(whole + "/problems/SERVE-COFFEE-UNKNOWN/shop+postpass.json"));
  EXPECT_EQ(read_file(merged + "/problems/SERVE-COFFEE-1/gantt.svg"), read_file(whole + "/problems/SERVE-COFFEE-1/gantt.svg"));
}

TEST_F(CompareCli, ManifestErrorsNameFileLineAndColumn) {
  std::string manifest = write("bad.manifest", "# restaurant\n" + shop + "/move-object-1.lisp\n  no-such-problem.lisp\n");
  EXPECT_EQ(run("compare " + files({}) + " --manifest " + manifest), 2);
  EXPECT_NE(err_.find(manifest + ":3:3: error: expected a SHOP problem file but '"), std::string::npos) << err_;

  manifest = write("names.manifest", shop + "/move-object-1.lisp move-object-1 serve-nothing\n");
  EXPECT_EQ(run("compare " + files({}) + " --manifest " + manifest), 2);
  EXPECT_NE(err_.find(manifest + ":1:"), std::string::npos) << err_;
  EXPECT_NE(err_.find("defines no problem serve-nothing (it defines: MOVE-OBJECT-1)"), std::string::npos) << err_;

  manifest = write("twice.manifest", shop + "/move-object-1.lisp\n" + shop + "/move-object-1.lisp\n");
  EXPECT_EQ(run("compare " + files({}) + " --manifest " + manifest), 2);
  EXPECT_NE(err_.find(manifest + ":2:1: error: problem MOVE-OBJECT-1 is planned twice in this campaign (first at " +
                      manifest + ":1:1)"),
            std::string::npos)
      << err_;
}

TEST_F(CompareCli, AManifestCampaignPlansItsProblems) {
  std::string manifest = write("ok.manifest", shop + "/move-object-1.lisp\n" + shop + "/serve-coffee-unknown.lisp\n");
  std::string out = (dir_ / "m").string();
  ASSERT_EQ(run("compare " + files({}) + " --manifest " + manifest + " --out " + out), 0) << err_;
  std::string csv = read_file(out + "/results.csv");
  EXPECT_NE(csv.find("MOVE-OBJECT-1,shop,16,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("SERVE-COFFEE-UNKNOWN,shop,2,"), std::string::npos) << csv;
}

TEST_F(CompareCli, AManifestLineCanBringAHandWrittenChimpProblem) {
  const std::string chimp = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant";
  std::string manifest = write("chimp.manifest", shop + "/serve-coffee-milk-sugar.lisp chimp-domain=" + chimp +
                                                     "/restaurant.ddl chimp-problem=" + chimp + "/serve_coffee.pdl\n" +
                                                     shop + "/serve-coffee-unknown.lisp\n");
  std::string out = (dir_ / "m").string();
  ASSERT_EQ(run("compare " + files({}) + " --manifest " + manifest + " --out " + out), 0) << err_;
  std::string csv = read_file(out + "/results.csv");
  // The hand-written domain's own plan (37 actions, chimp --check passes) beside SHOP2's 41.
  EXPECT_NE(csv.find("SERVE-COFFEE-MILK-SUGAR,shop,41,380000,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("SERVE-COFFEE-MILK-SUGAR,chimp,37,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",yes,ok\nSERVE-COFFEE-UNKNOWN,shop,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("SERVE-COFFEE-UNKNOWN,chimp,-,-,-,-,unavailable: no hand-written CHIMP problem"), std::string::npos)
      << csv;
  EXPECT_NE(read_file(out + "/report.md").find("durations from the hand-written domain, not the model"),
            std::string::npos);
}

TEST_F(CompareCli, UsageErrors) {
  EXPECT_EQ(run("compare"), 2);
  EXPECT_NE(err_.find("nothing to compare"), std::string::npos) << err_;
  EXPECT_EQ(run("compare " + shop + "/serve-coffee-1.lisp"), 2);
  EXPECT_NE(err_.find("compare needs --model"), std::string::npos) << err_;
  EXPECT_EQ(run("compare " + files({"serve-coffee-1", "move-object-1"})), 2);
  EXPECT_NE(err_.find("choose with --problem NAME... or --all-problems"), std::string::npos) << err_;
  EXPECT_EQ(run("compare " + files({"serve-coffee-1"}) + " --shard 3/2 --out " + (dir_ / "x").string()), 2);
  EXPECT_NE(err_.find("expected I/N with 1 <= I <= N"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::evaluation
