// Differential test against the real SHOP3 on problems that are not in ../shared: for each
// domain of problem_generator.hpp, N random problems (deterministic seeds) are written to the
// build directory, planned by SHOP3 (bench/shop3/shop3-driver.lisp, one SBCL process per
// domain) and by `shopchimp shop`, and the first plans (ignoring letter case) and their costs
// must be identical; `no plan` must agree too.
//
// Runs only when SHOP3 is available (sbcl on PATH and SHOP3_DIR set, see docs/bench.md);
// otherwise the comparison tests skip. Environment:
//   SHOP3_DIFF_COUNT  problems per domain (default 20)
//   SHOP3_DIFF_SEED   base seed (default 1); problem i of domain d has seed problem_seed(base, d, i)
//   SHOP3_DIFF_DOMAINS  comma-separated domain keys (default all)
// A mismatch is reported with the generated file and the shopchimp command reproducing it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/shop3_diff/problem_generator.hpp"
#include "tests/shop3_diff/shop3_client.hpp"
#include "tests/shop_oracle/oracle_rows.hpp"

namespace sc::test {
namespace {

namespace fs = std::filesystem;
const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";

uint64_t env_number(const char* name, uint64_t fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::stoull(v) : fallback;
}

bool domain_selected(const std::string& key) {
  const char* v = std::getenv("SHOP3_DIFF_DOMAINS");
  if (v == nullptr || *v == '\0') return true;
  std::istringstream in(v);
  for (std::string item; std::getline(in, item, ',');)
    if (item == key) return true;
  return false;
}

std::vector<std::string> domain_keys() {
  std::vector<std::string> keys;
  for (const auto& d : generator_domains()) keys.push_back(d.key);
  return keys;
}

const GeneratorDomain& domain_named(const std::string& key) {
  for (const auto& d : generator_domains())
    if (d.key == key) return d;
  throw std::runtime_error("no generator for " + key);
}

// The folder holding the files a domain reads at load time, or "" when it needs none or
// $SHOP3_DIR (which ships them) is not set.
std::string include_dir_of(const GeneratorDomain& d) {
  const char* shop3 = std::getenv("SHOP3_DIR");
  if (d.include_dir.empty() || shop3 == nullptr) return "";
  return (fs::path(shop3) / d.include_dir).string();
}

// `shopchimp shop FILES --problem NAME` with the domain's include folder.
std::string shopchimp_command(const GeneratorDomain& d, const std::vector<std::string>& files, const std::string& problem) {
  std::string cmd;
  if (!include_dir_of(d).empty()) cmd = "SHOPCHIMP_INCLUDE_PATH=" + shell_quote(include_dir_of(d)) + " ";
  cmd += shell_quote(SHOPCHIMP_BINARY) + " shop";
  for (const auto& f : files) cmd += " " + shell_quote(f);
  return cmd + " --problem " + problem + " --time-limit 120";
}

// Empty when our run agrees with SHOP3's report, else the difference.
std::string compare(const Shop3Report& theirs, const RunOutput& r) {
  if (theirs.status == "error") return "SHOP3 signalled an error: " + theirs.error;
  if (theirs.status == "noplan") return r.exit_code == 1 ? "" : "SHOP3 finds no plan, shopchimp exit " + std::to_string(r.exit_code);
  if (r.exit_code != 0) return "shopchimp exit " + std::to_string(r.exit_code) + ": " + r.err.substr(0, r.err.find('\n'));
  const ShopText ours = parse_shop_text(r.out);
  if (ours.plans.empty()) return "shopchimp printed no plan";
  const auto& got = ours.plans[0];
  for (size_t i = 0; i < std::min(got.size(), theirs.steps.size()); ++i)
    if (lowercase(got[i]) != lowercase(theirs.steps[i].action))
      return "step " + std::to_string(i + 1) + ": ours " + got[i] + ", SHOP3 " + theirs.steps[i].action;
  if (got.size() != theirs.steps.size())
    return "length: ours " + std::to_string(got.size()) + ", SHOP3 " + std::to_string(theirs.steps.size());
  if (lowercase(ours.costs[0]) != lowercase(theirs.cost)) return "cost: ours " + ours.costs[0] + ", SHOP3 " + theirs.cost;
  return "";
}

TEST(Shop3Generator, SameSeedSameProblemOtherSeedOtherProblem) {
  for (const auto& d : generator_domains()) {
    const uint64_t s1 = problem_seed(1, d.key, 0), s2 = problem_seed(1, d.key, 1);
    EXPECT_NE(s1, s2);
    EXPECT_EQ(d.generate(s1, "P").text, d.generate(s1, "P").text) << d.key;
    EXPECT_NE(d.generate(s1, "P").text, d.generate(s2, "P").text) << d.key;
  }
}

// The generated files load and plan in shopchimp (SHOP3 not needed): a problem generator that
// wrote ill-formed input would make the comparison say nothing.
TEST(Shop3Generator, ProblemsLoadInShopchimp) {
  if (!fs::exists(kOracle + "/results.tsv")) GTEST_SKIP() << "no oracle data at " << kOracle;
  const fs::path dir = fs::path(SHOP3_DIFF_WORK_DIR) / "load-check";
  fs::create_directories(dir);
  for (const auto& d : generator_domains()) {
    if (!d.include_dir.empty() && include_dir_of(d).empty()) continue;  // needs SHOP3's files
    for (uint64_t i = 0; i < 3; ++i) {
      const GeneratedProblem p = d.generate(problem_seed(7, d.key, i), "GEN-CHECK");
      const fs::path file = dir / (d.key + "-" + std::to_string(i) + ".lisp");
      std::ofstream(file) << p.text;
      std::vector<std::string> files;
      for (const auto& f : d.domain_files) files.push_back(kOracle + "/" + f);
      files.push_back(file.string());
      const RunOutput r = run_command(shopchimp_command(d, files, "GEN-CHECK"));
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << d.key << " " << file << ": exit " << r.exit_code << "\n" << r.err;
    }
  }
}

TEST(Shop3Client, ParsesDriverReports) {
  const Shop3Run run = parse_shop3_output(
      "chatter\n@sbcl 2.2.9.debian\n@problem P1\n@status ok\n@step (!PICKUP A) 1.0\n@step (!STACK A \"x y\") 2\n"
      "@cost 3.0\n@cpu-ms 0.5000\n@first-cpu-ms 2.0\n@reps 7\n@problem P2\n@status noplan\n@cpu-ms 1.0\n");
  EXPECT_EQ(run.sbcl_version, "2.2.9.debian");
  ASSERT_EQ(run.reports.size(), 2u);
  EXPECT_EQ(run.reports[0].problem, "P1");
  ASSERT_EQ(run.reports[0].steps.size(), 2u);
  EXPECT_EQ(run.reports[0].steps[1].action, "(!STACK A \"x y\")");
  EXPECT_EQ(run.reports[0].steps[1].cost, "2");
  EXPECT_EQ(run.reports[0].cost, "3.0");
  EXPECT_DOUBLE_EQ(run.reports[0].cpu_ms, 0.5);
  EXPECT_EQ(run.reports[0].reps, 7);
  EXPECT_EQ(run.reports[1].status, "noplan");
}

class Shop3Differential : public testing::TestWithParam<std::string> {};

TEST_P(Shop3Differential, FirstPlansEqualShop3OnGeneratedProblems) {
  std::string why;
  const auto setup = find_shop3(why);
  if (!setup) GTEST_SKIP() << "SHOP3 not available: " << why;
  if (!fs::exists(kOracle + "/results.tsv")) GTEST_SKIP() << "no oracle data at " << kOracle;
  const GeneratorDomain& domain = domain_named(GetParam());
  if (!domain_selected(domain.key)) GTEST_SKIP() << domain.key << " not in SHOP3_DIFF_DOMAINS";

  const uint64_t count = env_number("SHOP3_DIFF_COUNT", 20), base = env_number("SHOP3_DIFF_SEED", 1);
  const fs::path dir = fs::path(SHOP3_DIFF_WORK_DIR) / "generated" / domain.key;
  fs::create_directories(dir);
  std::vector<std::string> domain_files;
  for (const auto& f : domain.domain_files) domain_files.push_back(kOracle + "/" + f);

  Shop3Request request;
  request.files = domain_files;
  request.budget_seconds = 0;
  request.include_dir = include_dir_of(domain);
  request.problem_timeout_seconds = 60;  // SHOP3 is far slower on problems with a huge search
  request.timeout_seconds = static_cast<int>(120 + 65 * count);
  std::vector<std::string> problem_files;
  for (uint64_t i = 0; i < count; ++i) {
    const std::string name = "GEN-" + lowercase(domain.key) + "-" + std::to_string(i);
    const GeneratedProblem p = domain.generate(problem_seed(base, domain.key, i), name);
    const fs::path file = dir / (name + ".lisp");
    std::ofstream(file) << p.text;
    request.files.push_back(file.string());
    request.problems.push_back(p.name);
    problem_files.push_back(file.string());
  }
  const Shop3Run shop3 = run_shop3(*setup, request);
  ASSERT_FALSE(shop3.reports.empty()) << "SHOP3 gave no report: " << shop3.error << "\n" << shop3.raw.substr(0, 2000);

  int identical = 0, compared = 0, shop3_errors = 0;
  std::vector<std::string> shop3_timeouts;
  std::vector<std::string> mismatches;
  for (size_t i = 0; i < request.problems.size(); ++i) {
    if (i >= shop3.reports.size() || shop3.reports[i].status.empty()) break;  // SHOP3 was stopped here
    const Shop3Report& theirs = shop3.reports[i];
    ASSERT_EQ(theirs.problem, request.problems[i]);
    if (theirs.status == "timeout") {
      shop3_timeouts.push_back(theirs.problem);  // no answer to compare with
      continue;
    }
    if (theirs.status == "error") {
      ++shop3_errors;  // a generated problem SHOP3 rejects: nothing to compare with
      mismatches.push_back(request.problems[i] + ": SHOP3 error " + theirs.error);
      continue;
    }
    std::vector<std::string> files = domain_files;
    files.push_back(problem_files[i]);
    const std::string command = shopchimp_command(domain, files, request.problems[i]);
    const std::string diff = compare(theirs, run_command(command));
    ++compared;
    if (diff.empty()) ++identical;
    else mismatches.push_back(request.problems[i] + ": " + diff + "\n    reproduce: " + command);
  }
  std::cout << domain.key << ": " << identical << "/" << compared << " identical first plans (" << count << " generated, "
            << compared + shop3_errors << " answered by SHOP3" << (shop3.error.empty() ? "" : ", " + shop3.error) << ", "
            << shop3_errors << " SHOP3 errors)\n";
  std::string list;
  for (const auto& m : mismatches) list += "\n  " + m;
  EXPECT_EQ(identical, compared) << "mismatches:" << list;
  EXPECT_EQ(shop3_errors, 0) << "SHOP3 rejected generated problems:" << list;
  // Problems SHOP3 did not answer within the process time-out compare nothing; they are
  // counted in the line above (answered < generated) rather than failed.
  for (const auto& t : shop3_timeouts) std::cout << domain.key << ": SHOP3 timed out on " << t << " (not compared)\n";
  const size_t answered = static_cast<size_t>(compared + shop3_errors) + shop3_timeouts.size();
  if (answered < request.problems.size())
    std::cout << domain.key << ": SHOP3 stopped at " << request.problems[answered] << ": " << shop3.error << "\n";
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string n;
  for (char c : info.param) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Generated, Shop3Differential, testing::ValuesIn(domain_keys()), test_name);

}  // namespace
}  // namespace sc::test
