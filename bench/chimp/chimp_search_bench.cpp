// Benchmarks the CHIMP search on every problem of the oracle's results.tsv in its recorded
// configuration. `--oracle-table` instead prints one line per problem with our result next
// to Java's (status, operators, makespan, time, speed-up) and the median speed-up:
//   chimp_search_bench [--no-lookahead] --oracle-table [LIMIT_SECONDS [FILTER]]
// FILTER keeps the rows whose "config problem" contains it. --no-lookahead searches without
// the HTN look-ahead (the state before it existed), for before/after tables in one build.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <string_view>

#include "bench/chimp/oracle_rows.hpp"
#include "chimp/search/run_problem.hpp"
#include "support/diagnostic.hpp"

namespace {

const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/chimp";
bool lookahead = true;

sc::chimp::search::PlannerOptions options_for(const sc::bench::OracleRow& row, double time_limit) {
  auto options = sc::chimp::search::oracle_options(row.config, kOracle + "/move_duration_lookup.tsv");
  options.limits.time_seconds = time_limit;
  options.lookahead = lookahead;
  return options;
}

std::string status_of(const sc::bench::OracleRow& row, double time_limit, sc::chimp::search::RunResult& result) {
  try {
    result = sc::chimp::search::run_problem(kOracle + "/inputs/" + row.domain, kOracle + "/inputs/" + row.problem,
                                            options_for(row, time_limit), true);
    if (result.limit_reached) return "limit";
    if (!result.found) return "no_plan";
    return result.check.ok() ? "plan" : "plan-CHECK-FAILED";
  } catch (const sc::Error&) {
    return "error";
  }
}

// What the closing summary counts.
struct Tally {
  int java_plans = 0;      // rows where Java found a plan
  int matched = 0;         // ... and we found one that passes the check
  int more_operators = 0;  // ... with more operators than Java's
  int longer = 0;          // ... with a larger makespan
  int java_gave_up = 0;    // timeout or aborted rows
  int gave_up_solved = 0;  // ... that we solve (checked)
  double gave_up_worst_ms = 0;
};

int print_table(double time_limit, std::string_view filter) {
  std::vector<double> speedups;
  Tally tally;
  for (const auto& row : sc::bench::read_oracle_rows(kOracle + "/results.tsv")) {
    if (!filter.empty() && (row.config + " " + row.problem).find(filter) == std::string::npos) continue;
    sc::chimp::search::RunResult r;
    std::string status = status_of(row, time_limit, r);
    std::string java_ms = row.median_ms ? fmt::format("{:.0f}", *row.median_ms) : "-";
    std::string speed = "-";
    double ours_ms = r.seconds * 1000.0;
    if (row.median_ms && *row.median_ms > 0 && status == "plan" && row.status == "plan") {
      double s = *row.median_ms / std::max(ours_ms, 0.001);
      speedups.push_back(s);
      speed = fmt::format("{:.0f}x", s);
    }
    std::string flags;
    if (row.status == "plan") {
      ++tally.java_plans;
      if (status != "plan") flags += " MISSING";
    }
    if (row.status == "plan" && status == "plan") {
      ++tally.matched;
      if (row.ops && static_cast<long>(r.operators) > *row.ops) {
        flags += " MORE-OPS";
        ++tally.more_operators;
      }
      if (row.makespan && r.makespan > *row.makespan) {
        flags += " LONGER";
        ++tally.longer;
      }
    }
    if (row.status == "timeout" || row.status == "aborted") {
      ++tally.java_gave_up;
      if (status == "plan") ++tally.gave_up_solved;
      tally.gave_up_worst_ms = std::max(tally.gave_up_worst_ms, ours_ms);
    }
    fmt::print("{:8} {:60} java {:8} ops {:>3} mk {:>7} {:>6}ms | ours {:8} ops {:>3} mk {:>7} {:>9.3f}ms {:>7} "
               "mv {} bt {}{}\n",
               row.config, row.problem, row.status, row.ops ? std::to_string(*row.ops) : "-",
               row.makespan ? std::to_string(*row.makespan) : "-", java_ms, status, r.operators, r.makespan, ours_ms,
               speed, r.meta_values, r.backtracks, flags);
  }
  fmt::print("Java plans: {} | ours solved and checked: {} | more operators: {} | larger makespan: {}\n",
             tally.java_plans, tally.matched, tally.more_operators, tally.longer);
  fmt::print("Java gave up: {} | ours solved and checked: {} | slowest: {:.1f} ms\n", tally.java_gave_up,
             tally.gave_up_solved, tally.gave_up_worst_ms);
  if (!speedups.empty()) {
    std::sort(speedups.begin(), speedups.end());
    fmt::print("median speed-up over Java: {:.0f}x (min {:.1f}x, {} problems)\n", speedups[speedups.size() / 2],
               speedups.front(), speedups.size());
  }
  return 0;
}

void register_benchmarks() {
  for (const auto& row : sc::bench::read_oracle_rows(kOracle + "/results.tsv")) {
    if (row.status != "plan") continue;
    std::string name = fmt::format("{}/{}", row.config, row.problem);
    benchmark::RegisterBenchmark(name.c_str(), [row](benchmark::State& state) {
      double planning = 0;
      for (auto _ : state) {
        sc::chimp::search::RunResult r;
        std::string status = status_of(row, 60, r);
        if (status != "plan") state.SkipWithError(status.c_str());
        planning += r.seconds;
      }
      state.counters["planning_ms"] = benchmark::Counter(planning * 1000.0, benchmark::Counter::kAvgIterations);
      if (row.median_ms) state.counters["java_ms"] = *row.median_ms;
    })->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-lookahead") == 0) lookahead = false;
  }
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--oracle-table") == 0) {
      double limit = i + 1 < argc ? std::atof(argv[i + 1]) : 60.0;
      std::string_view filter = i + 2 < argc ? argv[i + 2] : "";
      return print_table(limit > 0 ? limit : 60.0, filter);
    }
  }
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
