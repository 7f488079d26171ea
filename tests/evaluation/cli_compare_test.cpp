// `shopchimp compare` on the bundled restaurant domain: one problem as a table, campaigns
// with results.csv, resume, shards + merge, and manifest errors. Expected SHOP numbers are the
// hand-derived ones of domains/shop2/restaurant/README.md (serve-coffee-1: 18 steps, 165 s
// serially, 138 s after the resource post-pass with restaurant.model).
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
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
  std::string files(const std::vector<std::string>& problems, const std::string& limits = "--time-limit 3") {
    std::string out = shop + "/restaurant.lisp " + shop + "/world.lisp";
    for (const auto& p : problems) out += " " + shop + "/" + p + ".lisp";
    return out + " --model " + shop + "/restaurant.model " + limits;
  }
  // Campaign runs that are compared row for row must stop at the same place: a node limit
  // (CHIMP on the translated restaurant domain needs far more than 50), not a time limit that
  // a loaded machine reaches at a different point of the search.
  std::string campaign() {
    return files({"serve-coffee-1", "move-object-1", "serve-coffee-unknown"}, "--node-limit 50 --time-limit 60") +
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
  EXPECT_NE(out_.find(" | 1 | yes | - | ok |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| shop+postpass | 18 | 138000 | "), std::string::npos) << out_;
  EXPECT_NE(out_.find(" | 3 | yes | 0/100 | ok |"), std::string::npos) << out_;
  // The causal post-pass keeps serve-coffee-1's plan order (every step depends on the one
  // before under the domain), so its makespan is the serial one; all its sampled orders replay.
  EXPECT_NE(out_.find("| shop+causal | 18 | 165000 | "), std::string::npos) << out_;
  EXPECT_NE(out_.find(" | 1 | yes | 0/100 | ok |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("shop+causal: its earliest-start order replays in SHOP2; 0 of 100 random linearisations fail"),
            std::string::npos)
      << out_;
  for (const char* p : {"| chimp-translated |", "| chimp-parallel |"})
    EXPECT_NE(out_.find(p), std::string::npos) << p << "\n" << out_;
  std::string picture = read_file(svg);
  EXPECT_EQ(plan::test::xml_syntax_error(picture), "");
  EXPECT_GE(count(picture, "<g class=\"plan\">"), 2u);
}

// The resource-only post-pass (the thesis's) allows orderings that fail SHOP2 replay on the
// legacy RACE domain (issue 8 measured 3 of 20 with the old resource map: the torso may be
// moved after the pick-up that needs it up); the causal one allows none. Makespans: serial >=
// causal >= resource-only, since the causal order contains the resource order.
TEST_F(CompareCli, RaceLinearisationsFailForTheResourceOnlyPostpassOnly) {
  const fs::path race = fs::path(plan::test::shared_dir()) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << "no " << race;
  ASSERT_EQ(run("compare " + (race / "shop2_domain.lisp").string() + " " + (race / "race_problems_expanded.lisp").string() +
                " --problem race-serve-coffee-1 --model " + SHOPCHIMP_SOURCE_DIR + "/examples/race/pr2.model" +
                " --time-limit 1 --format json") <= 1,
            true)
      << err_;
  std::map<std::string, std::string> rows;  // pipeline -> its JSON object
  for (size_t at = out_.find("{\"problem\""); at != std::string::npos; at = out_.find("{\"problem\"", at + 1)) {
    std::string row = out_.substr(at, out_.find('\n', at) - at);
    size_t p = row.find("\"pipeline\": \"") + 13;
    rows[row.substr(p, row.find('"', p) - p)] = row;
  }
  auto number = [&](const std::string& pipeline, const std::string& field) {
    const std::string& row = rows[pipeline];
    size_t at = row.find("\"" + field + "\": ");
    EXPECT_NE(at, std::string::npos) << pipeline << " " << field << "\n" << out_;
    return at == std::string::npos ? -1.0 : std::stod(row.substr(at + field.size() + 4));
  };
  // The failing-linearisations column, which must agree with the detail's words.
  auto failing = [&](const std::string& pipeline) {
    const std::string& row = rows[pipeline];
    EXPECT_NE(row.find("\"samples\": 100}"), std::string::npos) << row;
    const std::string key = "\"linearisations\": {\"failing\": ";
    size_t at = row.find(key);
    EXPECT_NE(at, std::string::npos) << pipeline << "\n" << out_;
    if (at == std::string::npos) return -1;
    int n = std::stoi(row.substr(at + key.size()));
    EXPECT_NE(row.find("; " + std::to_string(n) + " of 100 random linearisations fail replay"), std::string::npos) << row;
    return n;
  };
  EXPECT_GT(failing("shop+postpass"), 0) << rows["shop+postpass"];
  EXPECT_EQ(failing("shop+causal"), 0) << rows["shop+causal"];
  EXPECT_NE(rows["shop+postpass"].find("\"valid\": \"yes\""), std::string::npos) << rows["shop+postpass"];
  EXPECT_NE(rows["shop+causal"].find("\"valid\": \"yes\""), std::string::npos) << rows["shop+causal"];
  EXPECT_GE(number("shop", "makespan_ms"), number("shop+causal", "makespan_ms"));
  EXPECT_GE(number("shop+causal", "makespan_ms"), number("shop+postpass", "makespan_ms"));
}

// A pipeline stopped by its limit is charged the time it ran, not 0: CHIMP on the translated
// restaurant domain runs to a 1 s limit (it needs far longer today).
// The translation's warnings, and the CHIMP loader's on the translated files, are not
// printed problem after problem: each domain's one-screen summary appears once per mode
// (strict, --parallel), also in a campaign, where every problem is planned in its own
// process and the summary is kept in DIR/translations/.
TEST_F(CompareCli, TheTranslationSummaryIsShownOncePerDomainAndMode) {
  const fs::path race = fs::path(plan::test::shared_dir()) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << "no " << race;
  const std::string args = "compare " + (race / "shop2_domain.lisp").string() + " " +
                           (race / "race_problems_expanded.lisp").string() +
                           " --problem race-serve-coffee-1 race-serve-coffee-2 --model " + SHOPCHIMP_SOURCE_DIR +
                           "/examples/race/pr2.model --node-limit 2000";
  const std::string strict = "translation of domain RACE-DOMAIN (with problem RACE-SERVE-COFFEE-1;";
  const std::string parallel = "translation of domain RACE-DOMAIN --parallel (with problem RACE-SERVE-COFFEE-1;";
  auto check_once = [&](const std::string& what) {
    EXPECT_EQ(count(err_, "translation summary\n"), 2u) << what << "\n" << err_;
    EXPECT_EQ(count(err_, strict), 1u) << what << "\n" << err_;
    EXPECT_EQ(count(err_, parallel), 1u) << what << "\n" << err_;
    EXPECT_EQ(count(err_, "  translation: EXACT"), 2u) << what << "\n" << err_;
    EXPECT_EQ(err_.find("<translated"), std::string::npos) << what << "\n" << err_;  // no loader warning lines
  };
  EXPECT_LE(run(args), 1) << err_;
  check_once("table");
  // The counts the warnings no longer print are in the rows' details.
  EXPECT_NE(out_.find("CHIMP's loader: "), std::string::npos) << out_;
  const std::string out = (dir_ / "summaries").string();
  EXPECT_LE(run(args + " --out " + out), 1) << err_;
  check_once("campaign");
  EXPECT_NE(read_file(out + "/translations/RACE-DOMAIN.txt").find(strict), std::string::npos);
  EXPECT_NE(read_file(out + "/translations/RACE-DOMAIN-parallel.txt").find(parallel), std::string::npos);
  EXPECT_EQ(run(args + " --out " + out), 0) << err_;  // resumed: nothing planned, nothing shown again
  EXPECT_EQ(err_.find("translation summary"), std::string::npos) << err_;
}

TEST_F(CompareCli, ARowStoppedByTheTimeLimitReportsTheTimeSpent) {
  // The strict translation of a generated four-task DWR problem keeps SHOP2's serial order,
  // whose makespan exceeds the 600 s horizon: CHIMP proves that there is no plan in 2.8 s
  // CPU here, more than ten times the limit. (Restaurant problems plan within 1 s since
  // the resource schedulers read only their own usages.)
  const std::string dwr = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/dwr";
  const std::string problem = (dir_ / "dwr-g4-s1.lisp").string();
  ASSERT_EQ(run("generate dwr --seed 1 --goals 4 --form shop2 -o " + problem), 0) << err_;
  std::string args = dwr + "/dwr.lisp " + problem + " --model " + dwr +
                     "/dwr.model --horizon 600000 --time-limit 0.25 --format json";
  ASSERT_EQ(run("compare " + args) <= 1, true) << err_;
  size_t limited = 0;
  for (size_t at = out_.find("\"status\": \"limit"); at != std::string::npos;
       at = out_.find("\"status\": \"limit", at + 1)) {
    size_t p = out_.rfind("\"planning_ms\": ", at);
    ASSERT_NE(p, std::string::npos) << out_;
    EXPECT_GE(std::stod(out_.substr(p + 15)), 250.0) << out_.substr(p, at - p);
    ++limited;
  }
  EXPECT_GE(limited, 1U) << "no pipeline reached the 0.25 s limit:\n" << out_;
}

// A limit that stops a pipeline after its plan was checked leaves no valid plan behind: the
// row has no plan, so its validity is '-' and no linearisations are counted (until 0e4ba40
// it kept "yes" from the checks already done, and a campaign's summary counted it as a
// valid plan). With a node limit of 100 CHIMP plans the strict translation of a generated
// two-goal RACE problem (checked first below, on the translated files), and what stops the
// pipeline is the SHOP2 replay and decomposition check that follows, with limits of its own:
// without CHIMP's tree as a hint (--no-hint) the check of the 28-step plan takes 102 nodes
// (68 with it, which would end within the limit).
TEST_F(CompareCli, ALimitReachedAfterThePlanWasCheckedLeavesNoValidPlan) {
  const fs::path race = fs::path(plan::test::shared_dir()) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << "no " << race;
  const std::string problem = (dir_ / "race-g2-s1.lisp").string();
  const std::string model = std::string(SHOPCHIMP_SOURCE_DIR) + "/examples/race/pr2.model";
  ASSERT_EQ(run("generate race --seed 1 --goals 2 --form shop2 -o " + problem), 0) << err_;
  const std::string translated = (dir_ / "translated").string();
  ASSERT_EQ(run("translate " + (race / "shop2_domain.lisp").string() + " " + problem +
                " --problem race-g2-s1 --quiet --model " + model + " -o " + translated),
            0)
      << err_;
  ASSERT_EQ(run("chimp " + translated + ".ddl " + translated + ".pdl --node-limit 100"), 0) << err_;
  ASSERT_NE(out_.find("Solution found"), std::string::npos) << out_;

  ASSERT_EQ(run("compare " + (race / "shop2_domain.lisp").string() + " " + problem + " --model " + model +
                " --node-limit 100 --time-limit 60 --no-hint --format markdown"),
            1)
      << err_;
  const size_t row = out_.find("| chimp-translated |");
  ASSERT_NE(row, std::string::npos) << out_;
  std::vector<std::string> cells;
  std::stringstream line(out_.substr(row, out_.find('\n', row) - row));
  for (std::string cell; std::getline(line, cell, '|');) cells.push_back(cell);
  // "", pipeline, actions, makespan, planning, parallelism, valid, linearisations, status
  ASSERT_EQ(cells.size(), 9u) << out_;
  EXPECT_EQ(cells[2], " - ") << out_;
  EXPECT_EQ(cells[6], " - ") << out_;
  EXPECT_EQ(cells[7], " - ") << out_;
  EXPECT_EQ(cells[8].rfind(" limit: node limit of 100 reached", 0), 0u) << out_;
}

// compare's CHIMP pipelines search with `chimp`'s flags: a 1 ms horizon leaves no room for
// the translation's 7000 ms pick-up (pr2.model), so CHIMP finds no plan where the default
// horizon plans; the flags are named in the table's heading and in a campaign's settings.
TEST_F(CompareCli, ChimpOptionsReachTheChimpPipelinesAndAreRecorded) {
  const fs::path race = fs::path(plan::test::shared_dir()) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << "no " << race;
  const std::string args = "compare " + (race / "shop2_domain.lisp").string() + " " +
                           (race / "race_problems_expanded.lisp").string() + " --problem race-clear-table-1 --model " +
                           SHOPCHIMP_SOURCE_DIR + "/examples/race/pr2.model --time-limit 5 --format markdown";
  ASSERT_EQ(run(args), 0) << err_;
  EXPECT_NE(out_.find("CHIMP options: defaults"), std::string::npos) << out_;
  EXPECT_EQ(out_.find("| chimp-translated | - |"), std::string::npos) << out_;
  ASSERT_EQ(run(args + " --horizon 1 --guess-ordering"), 1) << err_;
  EXPECT_NE(out_.find("CHIMP options: --guess-ordering --horizon 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| chimp-translated | - | - |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("no-plan: CHIMP finds no plan"), std::string::npos) << out_;
  // A campaign records them among its settings, and the report shows them.
  const std::string out = (dir_ / "campaign").string();
  ASSERT_EQ(run(args + " --htn-unification --out " + out), 0) << err_;
  EXPECT_NE(read_file(out + "/report.md").find("CHIMP options: --htn-unification"), std::string::npos)
      << read_file(out + "/report.md");
  EXPECT_EQ(run(args + " --horizon 0"), 2);
  EXPECT_NE(err_.find("--horizon: expected a positive number of ms, found 0"), std::string::npos) << err_;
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

// The strict translation promises a decomposition, which a replay of the steps cannot see:
// with the Lisp test dropped (it reads a global, so the translation cannot compute it),
// CHIMP takes branch 1, whose step replays, though SHOP2 never takes that branch. The row
// must say "no" and why; --parallel promises replay only.
TEST_F(CompareCli, TheStrictTranslationIsCheckedAsADecomposition) {
  std::string lisp = write("branches.lisp", R"(
(defparameter *least* 2)
(defdomain branches (
  (:operator (!a) () () ())
  (:operator (!b) () () ())
  (:method (top) first ((eval (> 1 *least*))) ((!a)) second () ((!b)))))
(defproblem p branches () ((top)))
)");
  std::string model = write("branches.model", "unit ms 1\nresource robot\noperator !a\n  duration 5\n  uses robot\noperator !b\n  duration 5\n  uses robot\n");
  ASSERT_LE(run("compare " + lisp + " --model " + model + " --format markdown"), 1) << err_;
  EXPECT_NE(out_.find("| shop | 1 | 5 | "), std::string::npos) << out_;
  EXPECT_NE(out_.find("chimp-translated: "), std::string::npos) << out_;
  EXPECT_NE(out_.find("not a decomposition of the problem's tasks"), std::string::npos) << out_;
  std::string translated = out_.substr(out_.find("| chimp-translated |"));
  translated = translated.substr(0, translated.find('\n'));
  EXPECT_NE(translated.find(" | no | "), std::string::npos) << translated;
  std::string parallel = out_.substr(out_.find("| chimp-parallel |"));
  parallel = parallel.substr(0, parallel.find('\n'));
  EXPECT_NE(parallel.find(" | yes | "), std::string::npos) << parallel;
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
  // Every makespan is shown in ms: a model whose unit has no ms factor is refused.
  std::string model = write("no-ms.model", "unit step\nresource base\noperator !move_base ?to\n  duration 1\n");
  EXPECT_EQ(run("compare " + shop + "/restaurant.lisp " + shop + "/serve-coffee-1.lisp --model " + model), 2);
  EXPECT_NE(err_.find("give the model's unit with its ms, e.g. `unit s 1000`"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::evaluation
