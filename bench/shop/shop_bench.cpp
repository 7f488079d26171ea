// Times the SHOP engine on the SHOP3 oracle problems and compares with SHOP3's recorded CPU
// time (../shared/oracle/shop3/results.tsv, median_cpu_ms). Each benchmark also checks that
// its first plan equals the oracle's (ignoring letter case). At the end a table gives, per
// suite, plans matched and the median and worst speed ratio (SHOP3 time / our time), and the
// worst row of each suite.
//
// What is timed, and why it matches SHOP3's figure: SHOP3's median_cpu_ms is the process CPU
// time of one `find-plans` call with the domain and problem already loaded (defdomain, which
// compiles the domain, is not part of it; building the initial state and the search are).
// Our equivalent is one Planner::plan() call on a Planner constructed beforehand (the
// constructor compiles the domain, as defdomain does): plan() compiles the problem's tasks,
// builds the initial state, searches and returns the plans. It is timed with
// CLOCK_PROCESS_CPUTIME_ID (all threads, as SHOP3's clock). SHOP3 reports, for calls under
// 1 s, the median of 2-20 warm repeats; for 1-20 s calls a second (warm) run; else the one
// run. We do the same: after the first call, calls under 1 s are repeated in batches (a batch
// is one clock reading around k calls, k chosen so that a batch takes about 2 ms, because a
// process-clock reading costs about a microsecond, the order of the smallest problems) until
// SHOP_BENCH_BUDGET_MS (default 300) of CPU time is spent, with 3 to 20 batches, and the
// median per-call time of the batches is reported; 1-20 s calls are run once more
// (bench/repeat_timing.hpp, shared with bench/shop3).
// Rows with helper files ("A + b + c") load them as tests/shop_oracle does; a row whose helpers
// are not on this machine is left out with a message.
// Usage: shop_bench [--suites=blocks,depots,...] [google-benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/repeat_timing.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/ascii.hpp"
#include "support/diagnostic.hpp"
#include "tests/shop_oracle/oracle_rows.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";

struct Row {
  std::string suite, domain_file, problem_file, status, plan_file, problem;
  double cpu_ms = 0;
};
struct Outcome {
  std::string row;
  bool matched = false;
  double ours_ms = 0;
  double shop3_ms = 0;
};
std::map<std::string, std::vector<Outcome>>& outcomes() {
  static std::map<std::string, std::vector<Outcome>> o;
  return o;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

std::vector<Row> read_rows(const std::vector<std::string>& suites) {
  std::vector<Row> rows;
  std::ifstream in(kOracle + "/results.tsv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head = split(line, '\t');
  auto col = [&](const std::string& name) { return std::find(head.begin(), head.end(), name) - head.begin(); };
  while (std::getline(in, line)) {
    auto f = split(line, '\t');
    f.resize(head.size());
    Row r{f[col("suite")], f[col("domain_file")], f[col("problem_file")], f[col("status")], f[col("plan_file")],
          f[col("problem")], 0};
    if (r.status != "ok") continue;
    if (!suites.empty() && std::find(suites.begin(), suites.end(), r.suite) == suites.end()) continue;
    r.cpu_ms = std::stod(f[col("median_cpu_ms")]);
    rows.push_back(r);
  }
  return rows;
}

std::vector<std::string> oracle_plan(const Row& r) {
  std::vector<std::string> steps;
  std::ifstream in(kOracle + "/" + r.plan_file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.rfind(";;", 0) == 0) continue;
    steps.push_back(sc::ascii_upper(line.substr(0, line.rfind(' '))));
  }
  return steps;
}

// CPU ms per call over `calls` consecutive plan() calls.
double batch_ms(sc::shop::Planner& planner, const sc::shop::Problem& problem, const sc::shop::PlanOptions& options,
                int calls) {
  const double t0 = sc::bench::process_cpu_ms();
  for (int i = 0; i < calls; ++i) benchmark::DoNotOptimize(planner.plan(problem, options).plans.size());
  return (sc::bench::process_cpu_ms() - t0) / calls;
}

void run_row(benchmark::State& state, const Row& row, const std::vector<std::string>& files) {
  using namespace sc;
  lisp::Interpreter interp;
  shop::Loader loader{&interp};
  try {
    for (const auto& f : files) loader.load_file(f);
  } catch (const Error& e) {
    state.SkipWithError(e.render().c_str());
    return;
  }
  const shop::Problem* problem = loader.find_problem(shop::Loader::read_symbol(row.problem));
  if (problem == nullptr) {
    state.SkipWithError("problem not found");
    return;
  }
  const shop::Domain& domain = loader.domain_for(*problem);
  shop::PlanOptions options;
  shop::PlanResult result;
  double ours_ms = 0;
  try {
    shop::Planner planner(domain, interp);
    const char* env = std::getenv("SHOP_BENCH_BUDGET_MS");
    const double budget_ms = env != nullptr ? std::atof(env) : 300.0;
    for (auto _ : state) {
      const double t0 = sc::bench::process_cpu_ms();
      result = planner.plan(*problem, options);
      const double first_ms = sc::bench::process_cpu_ms() - t0;
      ours_ms = sc::bench::repeat_median_ms(first_ms, budget_ms, 20, [&](int calls) {
        return batch_ms(planner, *problem, options, calls);
      });
      benchmark::DoNotOptimize(result.plans.size());
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    outcomes()[row.suite].push_back({row.problem_file + ":" + row.problem, false, 0, row.cpu_ms});
    return;
  }
  std::vector<std::string> ours;
  if (!result.plans.empty()) {
    for (const auto& s : result.plans[0].steps) ours.push_back(sc::ascii_upper(lisp::print(s.action)));
  }
  Outcome o;
  o.row = row.problem_file + ":" + row.problem;
  o.matched = !result.plans.empty() && ours == oracle_plan(row);
  if (!o.matched && std::getenv("SHOP_BENCH_SHOW_MISMATCH") != nullptr) {
    std::vector<std::string> want = oracle_plan(row);
    for (size_t i = 0; i < std::max(ours.size(), want.size()); ++i) {
      std::fprintf(stderr, "%s %-60s | %s\n", i < ours.size() && i < want.size() && ours[i] == want[i] ? " " : "*",
                   i < ours.size() ? ours[i].c_str() : "-", i < want.size() ? want[i].c_str() : "-");
    }
  }
  o.shop3_ms = row.cpu_ms;
  o.ours_ms = ours_ms;
  state.counters["ours_ms"] = ours_ms;
  state.counters["shop3_ms"] = row.cpu_ms;
  state.counters["ratio"] = o.ours_ms > 0 ? row.cpu_ms / o.ours_ms : 0;
  state.counters["matched"] = o.matched ? 1 : 0;
  outcomes()[row.suite].push_back(o);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> suites;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--suites=", 0) == 0) suites = split(a.substr(9), ',');
    else args.push_back(argv[i]);
  }
  if (!fs::exists(kOracle + "/results.tsv")) {
    std::fprintf(stderr, "no oracle data at %s\n", kOracle.c_str());
    return 0;
  }
  static std::vector<Row> rows = read_rows(suites);
  // Multi-file rows ("A + b + c") need the Rovers helpers that ../shared does not ship, and
  // openstacks reads its PDDL domain at read time (see tests/shop_oracle).
  if (std::getenv("SHOPCHIMP_INCLUDE_PATH") == nullptr)
    setenv("SHOPCHIMP_INCLUDE_PATH", (sc::test::fetched_dir() + "/openstacks-adl").c_str(), 0);
  for (const Row& r : rows) {
    sc::test::OracleRow oracle_row;
    oracle_row.domain_file = r.domain_file;
    oracle_row.problem_file = r.problem_file;
    std::string missing;
    std::vector<std::string> files = sc::test::row_files(oracle_row, kOracle, &missing);
    if (files.empty()) {
      std::fprintf(stderr, "left out %s:%s: helper file %s not found\n", r.problem_file.c_str(), r.problem.c_str(),
                   missing.c_str());
      continue;
    }
    if (files[files.size() - 2] == files.back()) files.pop_back();  // the domain file defines the problem
    benchmark::RegisterBenchmark((r.suite + "/" + r.problem_file + ":" + r.problem).c_str(),
                                 [&r, files](benchmark::State& s) { run_row(s, r, files); })
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  std::printf("\n%-40s %9s %10s %10s  %s\n", "suite", "matched", "median x", "worst x", "worst row (ours ms / SHOP3 ms)");
  for (auto& [suite, list] : outcomes()) {
    std::vector<double> ratios;
    int matched = 0;
    const Outcome* worst = nullptr;
    auto ratio = [](const Outcome& o) { return o.ours_ms > 0 ? o.shop3_ms / o.ours_ms : 0; };
    for (const auto& o : list) {
      matched += o.matched ? 1 : 0;
      ratios.push_back(ratio(o));
      if (worst == nullptr || ratio(o) < ratio(*worst)) worst = &o;
    }
    std::sort(ratios.begin(), ratios.end());
    double median = ratios.empty() ? 0 : ratios[ratios.size() / 2];
    std::printf("%-40s %4d/%-4zu %10.1f %10.1f  %s (%.4g / %.4g)\n", suite.c_str(), matched, list.size(), median,
                ratios.empty() ? 0 : ratios.front(), worst != nullptr ? worst->row.c_str() : "-",
                worst != nullptr ? worst->ours_ms : 0, worst != nullptr ? worst->shop3_ms : 0);
  }
  return 0;
}
