// The fixed, per-problem part of planning an HDDL problem in process, phase by phase, on the
// first problem of each domain of ../shared/oracle/ipc (the small ones, where that part is
// most of the time: docs/hddl.md, "Start-up and fixed cost"). Each phase is a benchmark of its
// own, with the earlier phases done once beforehand:
//   read       read_domain_file + read_problem_file (the SourceManager keeps every copy read)
//   compile    shop::hddl::compile (types, pull-up, settled goals ... into a SHOP domain)
//   planner    the Lisp interpreter, the evaluator and the Planner (compiles the SHOP domain)
//   search     Planner::plan with the plan tree recorded, as `--format ipc` does
//   output     the plan in the HDDL vocabulary and its IPC text
//   all        everything above, as `shopchimp shop D P --format ipc` does in process
// Each benchmark checks that a plan is found (all first problems of the benchmark have one
// within the benchmark's limits, except Freecell's, which is left out).
// Usage: hddl_bench [--domains=Hiking,Depots,...] [google-benchmark flags]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "lisp/interpreter.hpp"
#include "parsers/hddl/reader.hpp"
#include "plan/ipc_writer.hpp"
#include "shop/engine/planner.hpp"
#include "shop/hddl/compile.hpp"
#include "shop/hddl/plan_vocabulary.hpp"
#include "shop/hddl/state_key.hpp"

namespace {

namespace fs = std::filesystem;
using namespace sc;

struct Input {
  std::string domain_name, domain_file, problem_file;
};

struct Loaded {
  parsers::hddl::Domain domain;
  parsers::hddl::Problem problem;
};

Loaded read(const Input& in) {
  Loaded l;
  l.domain = parsers::hddl::read_domain_file(in.domain_file);
  l.problem = parsers::hddl::read_problem_file(in.problem_file, l.domain);
  return l;
}

shop::PlanResult search(const shop::hddl::Compiled& model) {
  lisp::Interpreter interpreter;
  auto evaluator = shop::hddl::make_evaluator(interpreter);
  shop::Planner planner(model.domain, *evaluator);
  shop::PlanOptions options;
  options.record_tree = true;
  options.limits.time_seconds = 10;
  return planner.plan(model.problem, options);
}

void run_phase(benchmark::State& state, const Input& in, const std::string& phase) {
  const Loaded loaded = read(in);
  const shop::hddl::Compiled model = shop::hddl::compile(loaded.domain, loaded.problem);
  shop::PlanResult first = search(model);
  if (first.plans.empty()) {
    state.SkipWithError("no plan");
    return;
  }
  size_t out_bytes = 0;
  for (auto _ : state) {
    if (phase == "read") {
      benchmark::DoNotOptimize(read(in));
    } else if (phase == "compile") {
      benchmark::DoNotOptimize(shop::hddl::compile(loaded.domain, loaded.problem));
    } else if (phase == "planner") {
      lisp::Interpreter interpreter;
      auto evaluator = shop::hddl::make_evaluator(interpreter);
      shop::Planner planner(model.domain, *evaluator);
      benchmark::DoNotOptimize(&planner);
    } else if (phase == "search") {
      benchmark::DoNotOptimize(search(model));
    } else if (phase == "output") {
      out_bytes = plan::ipc_plan(shop::hddl::hddl_plan(first.plans[0], model)).size();
    } else {  // all
      const Loaded l = read(in);
      const shop::hddl::Compiled m = shop::hddl::compile(l.domain, l.problem);
      shop::PlanResult r = search(m);
      if (r.plans.empty()) state.SkipWithError("no plan");
      else out_bytes = plan::ipc_plan(shop::hddl::hddl_plan(r.plans[0], m)).size();
    }
  }
  state.counters["expansions"] = static_cast<double>(first.stats.expansions);
  if (out_bytes > 0) state.counters["ipc_bytes"] = static_cast<double>(out_bytes);
}

std::vector<Input> inputs(const std::vector<std::string>& only) {
  std::vector<Input> out;
  const fs::path root = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle" / "ipc";
  if (!fs::exists(root)) return out;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(root))
    if (fs::exists(e.path() / "hddl" / "domain.hddl")) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const auto& d : dirs) {
    const std::string name = d.filename().string();
    if (name.starts_with("Freecell")) continue;  // no planner solves it
    if (!only.empty() && std::find(only.begin(), only.end(), name) == only.end()) continue;
    std::vector<fs::path> problems;
    for (const auto& e : fs::directory_iterator(d / "hddl"))
      if (e.path().extension() == ".hddl" && e.path().filename() != "domain.hddl") problems.push_back(e.path());
    if (problems.empty()) continue;
    std::sort(problems.begin(), problems.end());
    out.push_back({name, (d / "hddl" / "domain.hddl").string(), problems.front().string()});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> only;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--domains=", 10) == 0) {
      std::stringstream list(argv[i] + 10);
      for (std::string d; std::getline(list, d, ',');) only.push_back(d);
    } else {
      rest.push_back(argv[i]);
    }
  }
  const std::vector<Input> all = inputs(only);
  if (all.empty()) std::fprintf(stderr, "hddl_bench: no problems under %s/oracle/ipc\n", SHOPCHIMP_SHARED_DIR);
  for (const char* phase : {"read", "compile", "planner", "search", "output", "all"})
    for (const Input& in : all)
      benchmark::RegisterBenchmark((std::string(phase) + "/" + in.domain_name).c_str(),
                                   [in, phase = std::string(phase)](benchmark::State& s) { run_phase(s, in, phase); })
          ->Unit(benchmark::kMicrosecond);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
