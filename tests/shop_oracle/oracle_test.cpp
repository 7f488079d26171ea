// The SHOP3 oracle harness: every row of ../shared/oracle/shop3/results.tsv is run through the
// shopchimp binary exactly as the row says, and the first plan (ground operators in order,
// compared ignoring letter case) and its cost must equal SHOP3's; `noplan` rows must report no
// plan (exit 1), `error` rows an error (exit 2). Where the oracle counted all plans, the
// `--which all` count must match too. A per-suite summary (matched/total) is printed at the end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "tests/shop_oracle/oracle_rows.hpp"

namespace sc::test {
namespace {

namespace fs = std::filesystem;

const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";

struct Tally {
  int matched = 0, total = 0, skipped = 0;
  int all_matched = 0, all_total = 0;
  std::vector<std::string> mismatches;
};
std::map<std::string, Tally>& tallies() {
  static std::map<std::string, Tally> t;
  return t;
}

std::string command_for(const std::vector<std::string>& files, const OracleRow& row, const std::string& extra) {
  std::string include = fetched_dir() + "/openstacks-adl";
  std::string cmd = "SHOPCHIMP_INCLUDE_PATH=" + shell_quote(include) + " timeout 300 " + shell_quote(SHOPCHIMP_BINARY) + " shop";
  for (const auto& f : files) cmd += " " + shell_quote(f);
  cmd += " --problem " + shell_quote(row.problem) + " --stats " + extra;
  return cmd;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// Returns an empty string when the row matches, else the reason.
std::string check_first_plan(const OracleRow& row, const RunOutput& r) {
  if (row.status == "noplan") return r.exit_code == 1 ? "" : "expected no plan (exit 1), got exit " + std::to_string(r.exit_code) + " " + first_line(r.err);
  if (row.status == "error") return r.exit_code == 2 ? "" : "expected an error (exit 2), got exit " + std::to_string(r.exit_code);
  if (r.exit_code != 0) return "exit " + std::to_string(r.exit_code) + ": " + first_line(r.err);
  const ShopText ours = parse_shop_text(r.out);
  if (ours.plans.empty()) return "no plan printed";
  const auto expected = read_oracle_plan(kOracle + "/" + row.plan_file);
  const auto& got = ours.plans[0];
  for (size_t i = 0; i < std::min(got.size(), expected.size()); ++i)
    if (lowercase(got[i]) != lowercase(expected[i].action))
      return "step " + std::to_string(i + 1) + ": ours " + got[i] + ", SHOP3 " + expected[i].action;
  if (got.size() != expected.size())
    return "length: ours " + std::to_string(got.size()) + ", SHOP3 " + std::to_string(expected.size());
  if (lowercase(ours.costs[0]) != lowercase(row.plan_cost)) return "cost: ours " + ours.costs[0] + ", SHOP3 " + row.plan_cost;
  return "";
}

bool is_count(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

void run_suite(const std::string& suite) {
  Tally& t = tallies()[suite];
  for (const auto& row : read_oracle_rows(kOracle + "/results.tsv")) {
    if (row.suite != suite) continue;
    if (row.status == "not-run" || row.status == "timeout") {
      ++t.skipped;  // SHOP3 gave no answer to compare with
      continue;
    }
    std::string missing;
    const auto files = row_files(row, kOracle, &missing);
    if (files.empty()) {
      ++t.skipped;
      continue;
    }
    ++t.total;
    const std::string why = check_first_plan(row, run_command(command_for(files, row, "--time-limit 120")));
    if (why.empty()) ++t.matched;
    else t.mismatches.push_back(row.problem_file + " " + row.problem + ": " + why);
    if (row.status == "ok" && is_count(row.plans_found)) {
      ++t.all_total;
      const RunOutput all = run_command(command_for(files, row, "--which all --time-limit 20"));
      const ShopText counted = parse_shop_text(all.out);
      const size_t expected = std::stoul(row.plans_found);
      if (all.exit_code == 0 && counted.plans_reported == expected) ++t.all_matched;
      else
        t.mismatches.push_back(row.problem_file + " " + row.problem + ": --which all found " +
                               (counted.plans_reported ? std::to_string(*counted.plans_reported) : "?") + " plans (exit " +
                               std::to_string(all.exit_code) + "), SHOP3 " + row.plans_found);
    }
  }
}

class Summary : public testing::Environment {
 public:
  void TearDown() override {
    if (tallies().empty()) return;
    std::ostringstream s;
    s << "\nSHOP3 oracle summary (first plan and cost; --which all counts)\n";
    int m = 0, n = 0, am = 0, an = 0;
    for (const auto& [suite, t] : tallies()) {
      s << "  " << suite << ": " << t.matched << "/" << t.total;
      if (t.skipped > 0) s << " (skipped " << t.skipped << ")";
      if (t.all_total > 0) s << "; which-all " << t.all_matched << "/" << t.all_total;
      s << "\n";
      m += t.matched, n += t.total, am += t.all_matched, an += t.all_total;
    }
    s << "  TOTAL: " << m << "/" << n << "; which-all " << am << "/" << an << "\n";
    std::cout << s.str();
  }
};
const auto* const kSummary = testing::AddGlobalTestEnvironment(new Summary);

class OracleSuite : public testing::TestWithParam<std::string> {};

TEST_P(OracleSuite, FirstPlansMatchShop3) {
  if (GetParam() == "absent") GTEST_SKIP() << "no oracle data at " << kOracle;
  run_suite(GetParam());
  const Tally& t = tallies()[GetParam()];
  std::string list;
  for (const auto& mm : t.mismatches) list += "\n  " + mm;
  std::cout << GetParam() << ": " << t.matched << "/" << t.total << " first plans match; which-all " << t.all_matched << "/"
            << t.all_total << "\n";
  EXPECT_EQ(t.matched, t.total) << "mismatches:" << list;
  EXPECT_EQ(t.all_matched, t.all_total) << "mismatches:" << list;
}

std::string test_name(const testing::TestParamInfo<std::string>& info) { return test_param_name(info.param); }

INSTANTIATE_TEST_SUITE_P(Shop3, OracleSuite, testing::ValuesIn(oracle_suites(kOracle + "/results.tsv")), test_name);

}  // namespace
}  // namespace sc::test
