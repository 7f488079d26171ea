// Every input the fuzz targets ever reported (fuzz/regression/<target>/, one file each) goes
// through the same entry as the target again: it must be read, refused with an error or
// stopped by a limit, with no other exception, crash or sanitizer report. The suite runs
// this optimised and under ASan+UBSan, so a fixed finding that comes back fails the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/inputs.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRegression = fs::path(SHOPCHIMP_SOURCE_DIR) / "fuzz/regression";

std::vector<std::string> inputs_of(const std::string& target) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kRegression / target))
    if (e.is_regular_file() && e.path().filename().string().front() != '.') names.push_back(target + "/" + e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> all_inputs() {
  std::vector<std::string> names = inputs_of("shop_loader");
  const std::vector<std::string> chimp = inputs_of("chimp_reader");
  names.insert(names.end(), chimp.begin(), chimp.end());
  return names;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class FuzzRegression : public testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, InputIsReadOrRefused) {
  const std::string& name = GetParam();
  const std::string text = read(kRegression / name);
  ASSERT_FALSE(text.empty()) << name;
  if (name.rfind("shop_loader/", 0) == 0) EXPECT_NO_THROW(sc::fuzz::shop_loader_input(text)) << name;
  else EXPECT_NO_THROW(sc::fuzz::chimp_reader_input(text)) << name;
}

// Test names may hold letters, digits and '_' only.
std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace_if(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Findings, FuzzRegression, testing::ValuesIn(all_inputs()), test_name);

// Each target has findings to replay (an empty or misplaced folder would pass silently).
TEST(FuzzRegressionCorpus, EachTargetHasInputs) {
  EXPECT_FALSE(inputs_of("shop_loader").empty());
  EXPECT_FALSE(inputs_of("chimp_reader").empty());
}

}  // namespace
