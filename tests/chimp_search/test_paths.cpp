#include "tests/chimp_search/test_paths.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "chimp/meta/move_duration.hpp"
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
  auto dir = std::filesystem::temp_directory_path() / "shopchimp_chimp_search";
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
  for (const plan::Action& a : chimp::search::export_plan(planner, false).actions) {
    out.actions.push_back(fmt::format("{} [[{}, {}], [{}, {}]]", plan::action_text(a), a.time->earliest_start,
                                      a.time->latest_start, a.time->earliest_end, a.time->latest_end));
  }
  return out;
}

}  // namespace sc::test
