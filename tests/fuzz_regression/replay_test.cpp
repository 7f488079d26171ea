// Every input the fuzz targets ever reported (fuzz/regression/<target>/, one file each) goes
// through the same entry as the target again: it must be read, refused with an error or
// stopped by a limit, with no other exception, crash or sanitizer report. The suite runs
// this optimised and under ASan+UBSan, so a fixed finding that comes back fails the tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/fuzz_regression/targets.hpp"

namespace {

namespace fs = std::filesystem;
using fuzz_tests::targets;

const fs::path kRegression = fuzz_tests::kFuzzDir / "regression";

std::vector<std::string> inputs_of(const std::string& target) {
  std::vector<std::string> names;
  if (!fs::is_directory(kRegression / target)) return names;
  for (const auto& e : fs::directory_iterator(kRegression / target))
    if (e.is_regular_file() && e.path().filename().string().front() != '.') names.push_back(target + "/" + e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::string> all_inputs() {
  std::vector<std::string> names;
  for (const auto& [target, entry] : targets()) {
    const std::vector<std::string> of = inputs_of(target);
    names.insert(names.end(), of.begin(), of.end());
  }
  return names;
}

class FuzzRegression : public testing::TestWithParam<std::string> {};

TEST_P(FuzzRegression, InputIsReadOrRefused) {
  const std::string& name = GetParam();
  const std::string text = fuzz_tests::read_file(kRegression / name);
  ASSERT_FALSE(text.empty()) << name;
  const fuzz_tests::Entry entry = targets().at(name.substr(0, name.find('/')));
  EXPECT_NO_THROW(entry(text)) << name;
}

// Test names may hold letters, digits and '_' only.
std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string n = info.param;
  std::replace_if(n.begin(), n.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) == 0; }, '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Findings, FuzzRegression, testing::ValuesIn(all_inputs()), test_name);

// The findings are where the replay looks: every folder is a target's, and the targets that
// have had findings keep them (a misplaced or emptied folder would pass silently).
TEST(FuzzRegressionCorpus, FoldersBelongToTargetsAndKeepTheirFindings) {
  for (const auto& e : fs::directory_iterator(kRegression)) {
    EXPECT_EQ(targets().count(e.path().filename().string()), 1U) << e.path();
    EXPECT_FALSE(inputs_of(e.path().filename().string()).empty()) << e.path();
  }
  EXPECT_FALSE(inputs_of("shop_loader").empty());
  EXPECT_FALSE(inputs_of("chimp_reader").empty());
  EXPECT_FALSE(inputs_of("lisp_eval").empty());
}

}  // namespace
