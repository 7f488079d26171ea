#include "tests/chimp_search/test_paths.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "chimp/check/plan_check.hpp"
#include "chimp/meta/move_duration.hpp"
#include "generators/race_problem.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "plan/plan_text.hpp"
#include "chimp/search/run_problem.hpp"

namespace sc::test {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string write_temp(const std::string& name, const std::string& text) {
  // One directory per process: ctest runs the tests of this binary in parallel processes,
  // and two of them writing the same file name raced (Restarts.* both write choose.ddl).
  auto dir = std::filesystem::temp_directory_path() / ("shopchimp_chimp_search." + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  auto path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

chimp::search::PlannerOptions race_thesis_options(bool guess_ordering) {
  chimp::search::PlannerOptions o;
  o.htn_unification = true;
  o.guess_ordering = guess_ordering;
  o.move_durations = chimp::meta::MoveDurationTable::load(kOracle + "/move_duration_lookup.tsv");
  o.limits.time_seconds = 60;
  return o;
}

std::vector<OracleSample> oracle_samples() {
  struct Case {
    std::string domain, problem, config;
  };
  const std::vector<Case> cases = {
      {"ordered_domain.ddl", "test_m_serve_coffee_problem_1.pdl", "cli"},
      {"ordered_domain.ddl", "test_m_get_object_w_arm_2.pdl", "test"},
      {"ordered_domain.ddl", "test_m_merge_get_object.pdl", "test"},
      {"dwr/dwr_resources2.ddl", "dwr/comp_problems/dwr_problem_0.pdl", "evaldwr"},
  };
  std::vector<OracleSample> out;
  for (const Case& c : cases) {
    auto options = chimp::search::oracle_options(c.config, kOracle + "/move_duration_lookup.tsv");
    options.limits.time_seconds = 60;
    std::string pdl = c.problem.starts_with("dwr/") ? kInputs + "/domains/" + c.problem
                                                    : kInputs + "/problems/" + c.problem;
    out.push_back({kInputs + "/domains/" + c.domain, pdl, c.problem, std::move(options)});
  }
  return out;
}

Outcome solve(const std::string& ddl, const std::string& pdl, chimp::search::PlannerOptions options) {
  chimp::Domain domain = chimp::load_domain(ddl);
  chimp::Problem problem = chimp::load_problem(pdl, domain);
  chimp::search::Planner planner(domain, problem, std::move(options));
  Outcome out;
  out.found = planner.plan();
  out.stats = planner.search().stats();
  if (!out.found) return out;
  out.check_problems = chimp::check::check_plan(planner).problems;
  for (const plan::Action& a : chimp::search::export_plan(planner, false).actions) {
    out.actions.push_back(fmt::format("{} [[{}, {}], [{}, {}]]", plan::action_text(a), a.time->earliest_start,
                                      a.time->latest_start, a.time->earliest_end, a.time->latest_end));
  }
  return out;
}

OnOff solve_on_off(const std::string& ddl, const std::string& pdl, chimp::search::PlannerOptions options,
                   const std::function<void(chimp::search::PlannerOptions&, bool)>& set, bool backjump) {
  options.backjump = backjump;
  options.restart_unit = 0;  // restarts would abandon the two runs at different points
  chimp::search::PlannerOptions off = options;
  set(options, true);
  set(off, false);
  OnOff out{solve(ddl, pdl, std::move(options)), solve(ddl, pdl, std::move(off))};
  EXPECT_TRUE(out.on.check_problems.empty()) << out.on.check_problems.front();
  EXPECT_TRUE(out.off.check_problems.empty()) << out.off.check_problems.front();
  return out;
}

std::string keys_problem(int keys, int marks, const std::string& tasks) {
  std::string symbols;
  std::string fluents;
  for (int i = 0; i < marks; ++i) {
    symbols += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(k1 x{0}))\n(Fluent n{0} mark(k2 x{0}))\n", i);
  }
  for (int i = 0; i < keys; ++i) {
    symbols += fmt::format(" s{}", i);
    fluents += fmt::format("(Fluent key{0} key(s{0}))\n(Constraint Duration[10,10](key{0}))\n", i);
  }
  return fmt::format("(Problem\n(ArgumentSymbols k1 k2 long{})\n{}{})\n", symbols, fluents, tasks);
}

std::string race_problem_file(uint64_t seed, int goals) {
  auto problem = generators::generate_race(seed, goals);
  return write_temp(problem.name + ".pdl", generators::race_chimp_problem(problem));
}

}  // namespace sc::test
