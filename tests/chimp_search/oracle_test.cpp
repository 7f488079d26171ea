// Every problem the Java CHIMP ran (../shared/oracle/chimp/results.tsv), in the configuration
// it was run with: where Java found a plan we must find one that passes the independent check,
// with no more operators and no larger makespan (largest earliest end); where Java gave up we
// must succeed within 10 s.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "chimp/search/run_problem.hpp"
#include "support/diagnostic.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using test::kInputs;
using test::kOracle;

struct Row {
  std::string domain, problem, config, status;
  long ops = -1, makespan = -1;
};

std::vector<Row> rows() {
  std::vector<Row> out;
  std::ifstream in(kOracle + "/results.tsv");
  std::string line;
  std::getline(in, line);
  std::map<std::string, size_t> col;
  {
    std::stringstream h(line);
    std::string name;
    for (size_t i = 0; std::getline(h, name, '\t'); ++i) col[name] = i;
  }
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream s(line);
    std::string field;
    while (std::getline(s, field, '\t')) f.push_back(field);
    f.resize(col.size());
    Row r{f[col["domain"]], f[col["problem"]], f[col["config"]], f[col["status"]]};
    if (!f[col["ops"]].empty()) r.ops = std::stol(f[col["ops"]]);
    if (!f[col["makespan"]].empty()) r.makespan = std::stol(f[col["makespan"]]);
    out.push_back(r);
  }
  return out;
}

search::RunResult run(const Row& row, double limit) {
  auto options = search::oracle_options(row.config, kOracle + "/move_duration_lookup.tsv");
  options.limits.time_seconds = limit;
  return search::run_problem(kInputs + "/" + row.domain, kInputs + "/" + row.problem, std::move(options), true);
}

TEST(Oracle, EveryJavaPlanIsMatched) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  size_t compared = 0;
  for (const Row& row : rows()) {
    if (row.status != "plan") continue;
    SCOPED_TRACE(row.config + " " + row.problem);
    search::RunResult r = run(row, 20);
    ASSERT_TRUE(r.found);
    EXPECT_TRUE(r.check.ok()) << (r.check.problems.empty() ? "" : r.check.problems.front());
    EXPECT_LE(static_cast<long>(r.operators), row.ops);
    if (row.makespan >= 0) {
      EXPECT_LE(r.makespan, row.makespan);
    }
    ++compared;
  }
  EXPECT_GE(compared, 105u);
}

TEST(Oracle, ProblemsJavaCouldNotSolve) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  for (const Row& row : rows()) {
    SCOPED_TRACE(row.config + " " + row.problem);
    if (row.status == "no_plan") {
      // test_same_negative_effects: two actions would delete the same fluent; exhausted.
      search::RunResult r = run(row, 20);
      EXPECT_FALSE(r.found);
      EXPECT_FALSE(r.limit_reached);
    } else if (row.status == "error") {
      // The problem file itself is malformed (Java: StringIndexOutOfBoundsException).
      EXPECT_THROW(run(row, 20), Error);
    } else if (row.status == "timeout" || row.status == "aborted") {
      // Java gave up after 120 s; in the same configuration every one is solved within 10 s.
      search::RunResult r = run(row, 10);
      EXPECT_TRUE(r.found);
      EXPECT_TRUE(r.check.ok());
      EXPECT_LT(r.seconds, 10.0);
    }
  }
}

// Restarts are on by default (unit 16, a first run of 256 failed nodes). Every recorded row
// that plans must keep the first run of the search without restarts: the same actions and
// windows and meta-values, no restart (the longest first run has 137 failed nodes).
TEST(Oracle, DefaultRestartsKeepEveryFirstRun) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  size_t compared = 0;
  for (const Row& row : rows()) {
    if (row.status == "error") continue;
    SCOPED_TRACE(row.config + " " + row.problem);
    auto options = [&](bool restarts) {
      auto o = search::oracle_options(row.config, kOracle + "/move_duration_lookup.tsv");
      o.limits.time_seconds = 20;
      if (!restarts) o.restart_unit = 0;
      return o;
    };
    EXPECT_NE(options(true).restart_unit, 0u);
    test::Outcome on = test::solve(kInputs + "/" + row.domain, kInputs + "/" + row.problem, options(true));
    test::Outcome off = test::solve(kInputs + "/" + row.domain, kInputs + "/" + row.problem, options(false));
    EXPECT_EQ(on.found, off.found);
    EXPECT_EQ(on.stats.restarts, 0u);
    EXPECT_EQ(on.actions, off.actions);
    EXPECT_EQ(on.stats.meta_values, off.stats.meta_values);
    EXPECT_LE(off.stats.first_run_failed_nodes, options(true).first_run_budget);
    ++compared;
  }
  EXPECT_GE(compared, 111u);
}

}  // namespace
}  // namespace sc::chimp
