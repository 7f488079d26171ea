#include "tests/chimp_search/test_paths.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "chimp/meta/move_duration.hpp"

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

}  // namespace sc::test
