// Every first plan of the SHOP3 oracle (../shared/oracle/shop3, rows with status ok) must
// verify as a decomposition of its problem with `shopchimp validate`. Two mutations of each
// must never be accepted: the plan without its last step (truncated), and the plan with the
// first argument of its middle step (among the steps that have arguments) replaced by a
// symbol that neither the domain nor the problem mentions (wrong argument), which no
// decomposition can produce. Each is counted as rejected (exit 1) or undecided within
// 50000 search nodes (exit 3): proving a plan invalid can need a search of every
// decomposition of its valid prefix (docs/validate.md). The limit counts nodes, not
// seconds, so the counts do not depend on the machine or its load. A per-suite summary with
// the verification times is printed at the end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "tests/shop_oracle/oracle_rows.hpp"
#include "tests/verify/verify_cli.hpp"

namespace sc::test {
namespace {

namespace fs = std::filesystem;

const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";
const char* kStranger = "SHOPCHIMP-NOT-AN-OBJECT";
const char* kMutationLimit = "--node-limit 50000";

struct Tally {
  int verified = 0, total = 0, skipped = 0;
  int truncated_rejected = 0, truncated_total = 0, truncated_undecided = 0;
  int wrong_rejected = 0, wrong_total = 0, wrong_undecided = 0;
  double seconds = 0, slowest = 0;
  std::string slowest_row;
  std::vector<std::string> failures;
};
std::map<std::string, Tally>& tallies() {
  static std::map<std::string, Tally> t;
  return t;
}

struct Timed {
  RunOutput run;
  double seconds = 0;
};

Timed validate(const std::vector<std::string>& files, const OracleRow& row, const std::string& plan, const std::string& extra) {
  std::string cmd = "SHOPCHIMP_INCLUDE_PATH=" + shell_quote(fetched_dir() + "/openstacks-adl") + " timeout 300 " +
                    shell_quote(SHOPCHIMP_BINARY) + " validate " + shell_quote(files.front()) + " " +
                    shell_quote(files.back()) + " " + shell_quote(plan) + " --problem " + shell_quote(row.problem);
  for (size_t i = 1; i + 1 < files.size(); ++i) cmd += " --load " + shell_quote(files[i]);
  cmd += " " + extra;
  const auto start = std::chrono::steady_clock::now();
  Timed t{run_command(cmd), 0};
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return t;
}

std::string write_plan(const fs::path& path, const std::vector<PlanStep>& steps) {
  std::ofstream out(path);
  for (const auto& s : steps) out << s.action << " " << s.cost << "\n";
  return path.string();
}

// The step's action with its first argument replaced; false if it has none.
bool replace_first_argument(std::string& action) {
  const size_t name_end = action.find(' ');
  if (name_end == std::string::npos) return false;
  size_t arg_end = name_end + 1, depth = 0;
  for (; arg_end < action.size(); ++arg_end) {
    char c = action[arg_end];
    if (c == '(') ++depth;
    if (c == ')' && depth-- == 0) break;
    if (c == ' ' && depth == 0) break;
  }
  action.replace(name_end + 1, arg_end - name_end - 1, kStranger);
  return true;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

// One test per suite and problem file: the largest suite (logistic, 80 problems in 8 files)
// in one test outran ctest's timeout under AddressSanitizer.
struct ProblemGroup {
  std::string suite, problem_file;
};

// GoogleTest names the parameter by this in ctest's listing.
void PrintTo(const ProblemGroup& g, std::ostream* os) { *os << g.suite << " " << g.problem_file; }

std::vector<ProblemGroup> problem_groups() {
  if (oracle_suites(kOracle + "/results.tsv").front() == "absent") return {{"absent", ""}};
  std::vector<ProblemGroup> groups;
  for (const auto& row : read_oracle_rows(kOracle + "/results.tsv")) {
    const bool known = std::any_of(groups.begin(), groups.end(), [&](const ProblemGroup& g) {
      return g.suite == row.suite && g.problem_file == row.problem_file;
    });
    if (!known) groups.push_back({row.suite, row.problem_file});
  }
  return groups;
}

void run_group(const ProblemGroup& group, const fs::path& scratch) {
  Tally& t = tallies()[group.suite];
  for (const auto& row : read_oracle_rows(kOracle + "/results.tsv")) {
    if (row.suite != group.suite || row.problem_file != group.problem_file || row.status != "ok") continue;
    const auto files = row_files(row, kOracle);
    if (files.empty()) {
      ++t.skipped;
      continue;
    }
    ++t.total;
    const std::string label = row.problem_file + " " + row.problem;
    const std::string plan = kOracle + "/" + row.plan_file;
    const Timed ok = validate(files, row, plan, "--time-limit 120");
    t.seconds += ok.seconds;
    if (ok.seconds > t.slowest) t.slowest = ok.seconds, t.slowest_row = label;
    if (ok.run.exit_code == 0) ++t.verified;
    else t.failures.push_back(label + ": exit " + std::to_string(ok.run.exit_code) + " " + first_line(ok.run.out + ok.run.err));

    auto steps = read_oracle_plan(plan);
    if (steps.empty()) continue;
    const std::string stem = (scratch / fs::path(row.plan_file).filename()).string();
    ++t.truncated_total;
    auto truncated = steps;
    truncated.pop_back();
    const Timed cut = validate(files, row, write_plan(stem + ".truncated", truncated), kMutationLimit);
    if (cut.run.exit_code == 1) ++t.truncated_rejected;
    else if (cut.run.exit_code == 3) ++t.truncated_undecided;
    else t.failures.push_back(label + " truncated: exit " + std::to_string(cut.run.exit_code) + " " + first_line(cut.run.out + cut.run.err));

    std::vector<size_t> with_args;
    for (size_t i = 0; i < steps.size(); ++i)
      if (steps[i].action.find(" ") != std::string::npos && steps[i].action.find('"') == std::string::npos) with_args.push_back(i);
    if (with_args.empty()) continue;
    ++t.wrong_total;
    const size_t k = with_args[with_args.size() / 2];
    auto wrong = steps;
    replace_first_argument(wrong[k].action);
    const Timed bad = validate(files, row, write_plan(stem + ".wrong", wrong), kMutationLimit);
    if (bad.run.exit_code == 1) ++t.wrong_rejected;
    else if (bad.run.exit_code == 3) ++t.wrong_undecided;
    else t.failures.push_back(label + " wrong argument at step " + std::to_string(k + 1) + ": exit " +
                              std::to_string(bad.run.exit_code) + " " + first_line(bad.run.out + bad.run.err));
  }
}


class Summary : public testing::Environment {
 public:
  void TearDown() override {
    if (tallies().empty()) return;
    std::ostringstream s;
    s << "\nSHOP3 oracle plans verified as decompositions (truncated / wrong-argument mutations rejected)\n";
    int v = 0, n = 0, tr = 0, tt = 0, tu = 0, wr = 0, wt = 0, wu = 0;
    double seconds = 0;
    for (const auto& [suite, t] : tallies()) {
      s << "  " << suite << ": " << t.verified << "/" << t.total << " in " << t.seconds << " s (slowest " << t.slowest
        << " s, " << t.slowest_row << "); truncated rejected " << t.truncated_rejected << "/" << t.truncated_total
        << " (undecided " << t.truncated_undecided << "); wrong argument rejected " << t.wrong_rejected << "/"
        << t.wrong_total << " (undecided " << t.wrong_undecided << ")\n";
      v += t.verified, n += t.total, tr += t.truncated_rejected, tt += t.truncated_total, tu += t.truncated_undecided;
      wr += t.wrong_rejected, wt += t.wrong_total, wu += t.wrong_undecided, seconds += t.seconds;
    }
    s << "  TOTAL: " << v << "/" << n << " in " << seconds << " s; truncated rejected " << tr << "/" << tt << " (undecided "
      << tu << "); wrong argument rejected " << wr << "/" << wt << " (undecided " << wu << ")\n";
    std::cout << s.str();
  }
};
const auto* const kSummary = testing::AddGlobalTestEnvironment(new Summary);

class OracleVerify : public testing::TestWithParam<ProblemGroup> {};

TEST_P(OracleVerify, FirstPlansAreDecompositionsAndMutationsAreNot) {
  const ProblemGroup& group = GetParam();
  if (group.suite == "absent") GTEST_SKIP() << "no oracle data at " << kOracle;
  const fs::path scratch = fs::temp_directory_path() / ("shopchimp-verify-oracle-" + test_param_name(group.suite));
  fs::create_directories(scratch);
  const Tally before = tallies()[group.suite];
  run_group(group, scratch);
  const Tally& t = tallies()[group.suite];
  std::string list;
  for (size_t i = before.failures.size(); i < t.failures.size(); ++i) list += "\n  " + t.failures[i];
  EXPECT_EQ(t.verified - before.verified, t.total - before.total) << list;
  EXPECT_EQ(t.truncated_rejected + t.truncated_undecided - before.truncated_rejected - before.truncated_undecided,
            t.truncated_total - before.truncated_total)
      << list;
  EXPECT_EQ(t.wrong_rejected + t.wrong_undecided - before.wrong_rejected - before.wrong_undecided,
            t.wrong_total - before.wrong_total)
      << list;
}

std::string test_name(const testing::TestParamInfo<ProblemGroup>& info) {
  return test_param_name(info.param.suite + "_" + fs::path(info.param.problem_file).stem().string());
}

INSTANTIATE_TEST_SUITE_P(Shop3, OracleVerify, testing::ValuesIn(problem_groups()), test_name);

}  // namespace
}  // namespace sc::test
