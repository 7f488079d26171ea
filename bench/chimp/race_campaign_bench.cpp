// CHIMP on the generated RACE campaign (docs/evaluation/campaigns.md: 34 problems, 2-10
// unordered move_object goals), thesis configuration, each problem with every search
// technique (/all) and without one of them, in the same run: /no_forward_check (the HTN
// forward check, chimp/meta/htn_supply.hpp) and /no_refutation_memo (chimp/search/search.hpp).
// Timed as process CPU time so that other load on the machine counts less. Counters:
// meta_values and solved (0 when the 10 s limit stopped the search). A technique's ratio on
// a problem is the CPU time of the case without it over the /all case.
//   race_campaign_bench [--benchmark_filter=g4]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "chimp/meta/move_duration.hpp"
#include "bench/chimp/register_run.hpp"
#include "generators/race_problem.hpp"

namespace {

const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/chimp";

// Table C.2's sizes: goals and how many seeds of each.
constexpr std::pair<int, int> kSizes[] = {{2, 9}, {3, 3}, {4, 3}, {5, 2}, {6, 6}, {8, 8}, {10, 3}};

std::string write_problem(const sc::generators::RaceProblem& problem) {
  auto dir = std::filesystem::temp_directory_path() / "shopchimp_race_campaign_bench";
  std::filesystem::create_directories(dir);
  std::string path = (dir / (problem.name + ".pdl")).string();
  std::ofstream(path, std::ios::binary) << sc::generators::race_chimp_problem(problem);
  return path;
}

void register_benchmarks() {
  for (auto [goals, seeds] : kSizes) {
    for (int seed = 1; seed <= seeds; ++seed) {
      auto problem = sc::generators::generate_race(static_cast<uint64_t>(seed), goals);
      std::string pdl = write_problem(problem);
      for (std::string variant : {"all", "no_forward_check", "no_refutation_memo"}) {
        std::string name = fmt::format("{}/{}", problem.name, variant);
        sc::bench::register_chimp_run(name, kOracle + "/inputs/domains/ordered_domain.ddl", pdl, [variant] {
          sc::chimp::search::PlannerOptions options;
          options.htn_unification = true;
          options.guess_ordering = true;
          options.move_durations = sc::chimp::meta::MoveDurationTable::load(kOracle + "/move_duration_lookup.tsv");
          options.forward_check = variant != "no_forward_check";
          options.refutation_memo = variant != "no_refutation_memo";
          options.limits.time_seconds = 10;
          return options;
        });
      }
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::filesystem::exists(kOracle + "/results.tsv")) {
    fmt::print("../shared absent: nothing to benchmark\n");
    return 0;
  }
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
