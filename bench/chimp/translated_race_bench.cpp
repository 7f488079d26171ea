// CHIMP on the translations of the legacy RACE domain's six problems
// (../shared/oracle/shop3/race, `translate` with its defaults, then `chimp` with its
// defaults): the planning side of the compare pipeline `chimp-translated`. A translated
// domain has thousands of schemas and, for its exclusions, one resource per excluded
// constant (1 311 on race-g4-s1), unlike the hand-written CHIMP domains the other CHIMP
// benches plan; the resource schedulers' cost was 59 % of such a search before they read only
// their own resource's usages. Each problem once in the default order and once --parallel.
// Timed as process CPU time (loading the translated text included, as `chimp` does).
// Counters: meta_values, solved (0 when the 20 s limit stopped the search).
//   translated_race_bench [--benchmark_filter=two-tasks]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "bench/chimp/register_run.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/value.hpp"
#include "shop/loader/loader.hpp"
#include "translators/shop_to_chimp.hpp"

namespace {

const std::string kRace = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3/race";

// The translation of one problem, written where run_problem can read it.
std::pair<std::string, std::string> write_translation(const sc::shop::Domain& domain, const sc::shop::Problem& problem,
                                                      bool parallel) {
  sc::translators::TranslationOptions options;
  options.parallel = parallel;
  const sc::translators::ChimpTranslation t = sc::translators::translate_shop_to_chimp(domain, problem, options);
  auto dir = std::filesystem::temp_directory_path() / "shopchimp_translated_race_bench";
  std::filesystem::create_directories(dir);
  const std::string stem =
      (dir / fmt::format("{}{}", sc::lisp::symbol_name(sc::lisp::Value::symbol(problem.name)), parallel ? "-parallel" : ""))
          .string();
  std::ofstream(stem + ".ddl", std::ios::binary) << t.domain_text;
  std::ofstream(stem + ".pdl", std::ios::binary) << t.problem_text;
  return {stem + ".ddl", stem + ".pdl"};
}

void register_benchmarks(const sc::shop::Loader& loader) {
  for (const sc::shop::Problem& problem : loader.problems()) {
    for (bool parallel : {false, true}) {
      auto [ddl, pdl] = write_translation(loader.domain_for(problem), problem, parallel);
      std::string name =
          fmt::format("{}/{}", sc::lisp::symbol_name(sc::lisp::Value::symbol(problem.name)), parallel ? "parallel" : "default");
      sc::bench::register_chimp_run(name, ddl, pdl, [] {
        sc::chimp::search::PlannerOptions options;
        options.limits.time_seconds = 20;
        return options;
      });
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (!std::filesystem::exists(kRace + "/shop2_domain.lisp")) {
    fmt::print("../shared absent: nothing to benchmark\n");
    return 0;
  }
  sc::lisp::Interpreter interpreter;
  sc::shop::Loader loader(&interpreter);
  loader.load_file(kRace + "/shop2_domain.lisp");
  loader.load_file(kRace + "/race_problems_expanded.lisp");
  register_benchmarks(loader);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
