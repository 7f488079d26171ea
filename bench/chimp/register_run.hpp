#pragma once
// One CHIMP run as a Google Benchmark: one iteration timed as process CPU time (so that
// other load on the machine counts less), counters meta_values and solved (0 when a limit
// stopped the search); a plan that fails --check is reported as an error.
#include <benchmark/benchmark.h>

#include <functional>
#include <string>

#include "chimp/search/run_problem.hpp"

namespace sc::bench {

inline void register_chimp_run(const std::string& name, std::string ddl, std::string pdl,
                               std::function<chimp::search::PlannerOptions()> options) {
  benchmark::RegisterBenchmark(name.c_str(), [ddl, pdl, options](benchmark::State& state) {
    chimp::search::RunResult r;
    for (auto _ : state) {
      r = chimp::search::run_problem(ddl, pdl, options(), true);
      if (r.found && !r.check.ok()) state.SkipWithError("plan fails --check");
    }
    state.counters["meta_values"] = static_cast<double>(r.meta_values);
    state.counters["solved"] = r.found ? 1 : 0;
  })->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->Iterations(1);
}

}  // namespace sc::bench
