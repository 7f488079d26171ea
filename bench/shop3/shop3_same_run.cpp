// shop3_same_run: shopchimp's SHOP engine against the real SHOP3 (Lisp), both measured in the
// same run on the same machine. For each row of ../shared/oracle/shop3/results.tsv (rows
// SHOP3 never answered, `not-run`/`timeout`, are left out) it plans the problem with SHOP3
// through bench/shop3/shop3-driver.lisp and with our engine in process, checks that the first
// plans are identical (ignoring letter case) with equal cost, and prints per suite the rows,
// identical plans, and the median and worst speed ratio (SHOP3 CPU ms / ours).
//
// Rows sharing a domain are planned by SHOP3 in one SBCL process (at most 25 per process).
// Fair measurement: both sides time only the planning call (loading and domain compilation
// excluded), as CPU time, with the same repeat rule: a first call (its plan is compared); if
// under 1 s, repeats until they add up to --budget seconds (at least 3), median reported;
// 1-20 s: one warm repeat; longer: the first call. A repeat is a batch of consecutive calls
// taking about 2 ms, timed together, so that a clock reading (about a microsecond) is not
// charged to microsecond problems on either side.
//
// Needs SBCL on PATH and SHOP3_DIR (a SHOP3 source tree with shop3/shop3.asd; SHOP3_LISP_PATH
// may list further ASDF trees for its dependencies); without them it says so and exits 0.
// Helper files the oracle does not ship (Rovers) and openstacks' PDDL file are looked up in
// $SHOPCHIMP_FETCHED_DIR (default /work/fetched), as tests/shop_oracle does.
//
// Usage: shop3_same_run [--suites=a,b] [--budget=S] [--timeout=S] [--rows=N]
//   --suites  exact suite names (default all)   --budget  repeat budget per problem (1 s)
//   --timeout per side and problem (300 s)      --rows    at most N rows per suite
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "bench/repeat_timing.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"
#include "tests/shop3_diff/shop3_client.hpp"

namespace {

namespace fs = std::filesystem;
using sc::test::lowercase;
const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";

struct Options {
  std::vector<std::string> suites;
  double budget = 1.0;
  int timeout = 300;
  size_t rows_per_suite = 0;
};

// What one side produced for one problem.
struct Outcome {
  std::string status;  // ok | noplan | error
  std::vector<std::string> steps;
  std::string cost;
  double cpu_ms = 0;
  std::string error;
};

Outcome run_ours(const std::vector<std::string>& files, const std::string& problem_name, const Options& opt) {
  using namespace sc;
  Outcome o;
  try {
    lisp::Interpreter interpreter;
    shop::Loader loader{&interpreter};
    for (const auto& f : files) loader.load_file(f);
    const shop::Problem* problem = loader.find_problem(shop::Loader::read_symbol(problem_name));
    if (problem == nullptr) throw Error("no problem named " + problem_name);
    shop::Planner planner(loader.domain_for(*problem), interpreter);
    shop::PlanOptions options;
    options.limits.time_seconds = opt.timeout;
    shop::PlanResult result;
    auto plan_batch = [&](int calls) {
      const double start = sc::bench::process_cpu_ms();
      for (int i = 0; i < calls; ++i) result = planner.plan(*problem, options);
      return (sc::bench::process_cpu_ms() - start) / calls;
    };
    const double first = plan_batch(1);
    const shop::PlanResult first_result = result;
    o.cpu_ms = sc::bench::repeat_median_ms(first, opt.budget * 1000, 200, plan_batch);
    if (first_result.plans.empty()) {
      o.status = "noplan";
    } else {
      o.status = "ok";
      for (const auto& s : first_result.plans[0].steps) o.steps.push_back(lisp::print(s.action));
      o.cost = lisp::print(first_result.plans[0].total_cost);
    }
  } catch (const LimitReached& e) {
    o.status = "error";
    o.error = std::string("limit: ") + e.what();
  } catch (const Error& e) {
    o.status = "error";
    o.error = e.render();
  } catch (const std::exception& e) {
    o.status = "error";
    o.error = e.what();
  }
  return o;
}

Outcome outcome_of(const sc::test::Shop3Report& r) {
  Outcome o;
  o.status = r.status;
  o.error = r.error;
  o.cpu_ms = r.cpu_ms;
  o.cost = r.cost;
  for (const auto& s : r.steps) o.steps.push_back(s.action);
  return o;
}

// A row to run: the row and its files in load order.
struct Job {
  sc::test::OracleRow row;
  std::vector<std::string> files;
};

// SHOP3's outcomes for a batch of rows sharing one domain, planned in one SBCL process (its
// start and SHOP3's loading would otherwise dominate small rows). Rows the batch process did
// not answer (it died or timed out) are run again alone.
std::vector<Outcome> run_theirs(const sc::test::Shop3Setup& setup, const std::vector<Job>& batch, const Options& opt,
                                std::string& sbcl_version) {
  auto run = [&](const std::vector<const Job*>& jobs) {
    sc::test::Shop3Request request;
    for (const Job* job : jobs) {
      for (const auto& f : job->files)
        if (std::find(request.files.begin(), request.files.end(), f) == request.files.end()) request.files.push_back(f);
      request.problems.push_back(job->row.problem);
    }
    request.budget_seconds = opt.budget;
    request.include_dir = sc::test::fetched_dir() + "/openstacks-adl";
    request.timeout_seconds = 60 + (opt.timeout + 30) * static_cast<int>(jobs.size());
    const sc::test::Shop3Run result = sc::test::run_shop3(setup, request);
    if (!result.sbcl_version.empty()) sbcl_version = result.sbcl_version;
    return result;
  };
  std::vector<const Job*> all;
  for (const Job& j : batch) all.push_back(&j);
  const sc::test::Shop3Run together = run(all);
  std::vector<Outcome> out;
  for (size_t i = 0; i < batch.size(); ++i) {
    if (i < together.reports.size() && together.reports[i].status != "") {
      out.push_back(outcome_of(together.reports[i]));
      continue;
    }
    const sc::test::Shop3Run alone = batch.size() > 1 ? run({&batch[i]}) : together;
    if (!alone.reports.empty()) out.push_back(outcome_of(alone.reports.front()));
    else out.push_back({"error", {}, "", 0, alone.error.empty() ? "no report" : alone.error});
  }
  return out;
}

// Consecutive jobs with the same domain files and distinct problem names, at most 25.
std::vector<std::vector<Job>> batches_of(const std::vector<Job>& jobs) {
  std::vector<std::vector<Job>> batches;
  for (const Job& job : jobs) {
    const bool fits = !batches.empty() && batches.back().size() < 25 &&
                      batches.back().front().row.domain_file == job.row.domain_file &&
                      std::none_of(batches.back().begin(), batches.back().end(),
                                   [&job](const Job& other) { return lowercase(other.row.problem) == lowercase(job.row.problem); });
    if (!fits) batches.emplace_back();
    batches.back().push_back(job);
  }
  return batches;
}

// Empty when both sides agree, else what differs.
std::string difference(const Outcome& ours, const Outcome& theirs) {
  if (ours.status != theirs.status)
    return fmt::format("status: ours {} {}, SHOP3 {} {}", ours.status, ours.error, theirs.status, theirs.error);
  if (ours.status == "error") return "";
  for (size_t i = 0; i < std::min(ours.steps.size(), theirs.steps.size()); ++i)
    if (lowercase(ours.steps[i]) != lowercase(theirs.steps[i]))
      return fmt::format("step {}: ours {}, SHOP3 {}", i + 1, ours.steps[i], theirs.steps[i]);
  if (ours.steps.size() != theirs.steps.size())
    return fmt::format("length: ours {}, SHOP3 {}", ours.steps.size(), theirs.steps.size());
  if (lowercase(ours.cost) != lowercase(theirs.cost)) return fmt::format("cost: ours {}, SHOP3 {}", ours.cost, theirs.cost);
  return "";
}

struct SuiteTally {
  int rows = 0, identical = 0;
  std::vector<double> ratios;  // SHOP3 ms / our ms, rows where both answered
  std::vector<std::string> mismatches;
};

std::vector<std::string> split_commas(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&a](const char* flag) { return a.substr(std::string(flag).size()); };
    if (a.rfind("--suites=", 0) == 0) o.suites = split_commas(value("--suites="));
    else if (a.rfind("--budget=", 0) == 0) o.budget = std::stod(value("--budget="));
    else if (a.rfind("--timeout=", 0) == 0) o.timeout = std::stoi(value("--timeout="));
    else if (a.rfind("--rows=", 0) == 0) o.rows_per_suite = std::stoul(value("--rows="));
    else throw std::runtime_error("unknown argument " + a + " (expected --suites= --budget= --timeout= --rows=)");
  }
  return o;
}

void print_table(const std::map<std::string, SuiteTally>& tallies, const std::string& sbcl_version) {
  fmt::print("\nSHOP3 vs shopchimp, same run (SBCL {}); ratio = SHOP3 CPU ms / ours\n", sbcl_version);
  fmt::print("{:<42} {:>5} {:>10} {:>9} {:>9}\n", "suite", "rows", "identical", "median x", "worst x");
  int rows = 0, identical = 0;
  for (const auto& [suite, t] : tallies) {
    std::vector<double> r = t.ratios;
    std::sort(r.begin(), r.end());
    const std::string median = r.empty() ? "-" : fmt::format("{:.1f}", r[r.size() / 2]);
    const std::string worst = r.empty() ? "-" : fmt::format("{:.2f}", r.front());
    fmt::print("{:<42} {:>5} {:>10} {:>9} {:>9}\n", suite, t.rows, t.identical, median, worst);
    rows += t.rows, identical += t.identical;
  }
  fmt::print("{:<42} {:>5} {:>10}\n", "TOTAL", rows, identical);
  for (const auto& [suite, t] : tallies)
    for (const auto& m : t.mismatches) fmt::print("mismatch {}: {}\n", suite, m);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    opt = parse_options(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  std::string why;
  const auto setup = sc::test::find_shop3(why);
  if (!setup) {
    fmt::print("shop3_same_run: skipped, SHOP3 is not available: {}\n", why);
    return 0;
  }
  if (!fs::exists(kOracle + "/results.tsv")) {
    fmt::print("shop3_same_run: skipped, no oracle data at {}\n", kOracle);
    return 0;
  }
  if (std::getenv("SHOPCHIMP_INCLUDE_PATH") == nullptr)
    setenv("SHOPCHIMP_INCLUDE_PATH", (sc::test::fetched_dir() + "/openstacks-adl").c_str(), 0);
  std::vector<Job> jobs;
  std::map<std::string, size_t> per_suite;
  for (const auto& row : sc::test::read_oracle_rows(kOracle + "/results.tsv")) {
    if (row.status == "not-run" || row.status == "timeout") continue;
    if (!opt.suites.empty() && std::find(opt.suites.begin(), opt.suites.end(), row.suite) == opt.suites.end()) continue;
    if (opt.rows_per_suite > 0 && per_suite[row.suite] >= opt.rows_per_suite) continue;
    auto files = sc::test::row_files(row, kOracle);
    if (files.empty()) continue;  // a helper file is not available here
    ++per_suite[row.suite];
    jobs.push_back({row, std::move(files)});
  }
  std::map<std::string, SuiteTally> tallies;
  std::string sbcl_version = "?";
  for (const auto& batch : batches_of(jobs)) {
    const std::vector<Outcome> theirs = run_theirs(*setup, batch, opt, sbcl_version);
    for (size_t i = 0; i < batch.size(); ++i) {
      const auto& row = batch[i].row;
      const Outcome ours = run_ours(batch[i].files, row.problem, opt);
      const std::string diff = difference(ours, theirs[i]);
      SuiteTally& t = tallies[row.suite];
      ++t.rows;
      if (diff.empty()) ++t.identical;
      else t.mismatches.push_back(row.problem_file + " " + row.problem + ": " + diff);
      const bool both_answered = ours.status != "error" && theirs[i].status != "error" && ours.cpu_ms > 0;
      if (both_answered) t.ratios.push_back(theirs[i].cpu_ms / ours.cpu_ms);
      fmt::print("{:<42} {:<44} {:<9} SHOP3 {:>11.4f} ms  ours {:>11.4f} ms  x{:.1f}\n", row.suite,
                 row.problem_file + ":" + row.problem, diff.empty() ? "identical" : "DIFFERENT", theirs[i].cpu_ms,
                 ours.cpu_ms, both_answered ? theirs[i].cpu_ms / ours.cpu_ms : 0.0);
      std::fflush(stdout);
    }
  }
  print_table(tallies, sbcl_version);
  return 0;
}
