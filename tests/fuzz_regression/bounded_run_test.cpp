// A short fuzz run of every target inside the test suite (so ./scripts/test.sh runs each
// entry on a few hundred inputs, optimised and under ASan+UBSan, without clang): the
// bundled seeds and fuzz/seeds/<target>/, then deterministic random mutations of them
// (bytes replaced, ranges deleted or repeated, tokens of the input languages inserted, two
// seeds spliced), each through the target's entry, for at most kBudget per target. The
// coverage-guided campaigns are scripts/fuzz.sh (docs/fuzzing.md); this catches what the
// cheap mutations reach at every build, and a failure names the input's number so the run
// can be repeated.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "tests/fuzz_regression/targets.hpp"

namespace {

namespace fs = std::filesystem;
using fuzz_tests::read_file;

const fs::path kSource(SHOPCHIMP_SOURCE_DIR);
constexpr auto kBudget = std::chrono::seconds(3);
constexpr size_t kMaxInputs = 2000;

void add_dir(std::vector<std::string>& seeds, const fs::path& dir, const std::string& ext = "") {
  if (!fs::is_directory(dir)) return;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && (ext.empty() || e.path().extension() == ext)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) seeds.push_back(read_file(f));
}

std::string joined(const fs::path& first, const fs::path& second) { return read_file(first) + "\n%%\n" + read_file(second); }

// What the campaigns start from too (scripts/fuzz.sh adds ../shared).
std::vector<std::string> seeds_of(const std::string& target) {
  std::vector<std::string> seeds;
  add_dir(seeds, kSource / "fuzz/seeds" / target);
  add_dir(seeds, kSource / "fuzz/regression" / target);
  const fs::path restaurant = kSource / "domains/shop2/restaurant";
  std::vector<fs::path> expected;
  for (const auto& e : fs::directory_iterator(restaurant / "expected")) expected.push_back(e.path());
  std::sort(expected.begin(), expected.end());
  if (target == "shop_loader") {
    // One input is one text: the domain, its world and a problem together, so that the search runs.
    const std::string domain = read_file(restaurant / "restaurant.lisp") + read_file(restaurant / "world.lisp");
    for (const char* problem : {"move-object-1.lisp", "serve-coffee-1.lisp", "clear-table-1.lisp"})
      seeds.push_back(domain + read_file(restaurant / problem));
    seeds.push_back(read_file(kSource / "domains/shop2/dwr/dwr.lisp") + read_file(kSource / "domains/shop2/dwr/dwr-g4-s1.lisp"));
    add_dir(seeds, kSource / "tests/shop_cli/cases", ".lisp");
  } else if (target == "chimp_reader") {
    const fs::path chimp = kSource / "domains/chimp/restaurant";
    std::vector<fs::path> problems;
    for (const auto& e : fs::directory_iterator(chimp))
      if (e.path().extension() == ".pdl") problems.push_back(e.path());
    std::sort(problems.begin(), problems.end());
    for (const auto& p : problems) seeds.push_back(joined(chimp / "restaurant.ddl", p));
  } else if (target == "plan_reader") {
    for (const auto& p : expected) seeds.push_back(read_file(p));
  } else if (target == "execution_model") {
    for (const auto& p : expected) seeds.push_back(joined(restaurant / "restaurant.model", p));
    seeds.push_back(read_file(kSource / "domains/shop2/dwr/dwr.model"));
    seeds.push_back(read_file(kSource / "examples/race/pr2.model"));
  }
  return seeds;
}

// Pieces of the input languages (Lisp, SHOP plans, JSON, IPC, .ddl/.pdl, models) that
// single-byte changes rarely make.
constexpr std::array<const char*, 24> kTokens{"(", ")", "\n%%\n", "NIL", "\"", "#|", "|#", "-1", "99999999999999999999",
                                              "1/0", "1e309", "[", "]", "INF", "?x", "{", "}", "null", "\n==>\n", "\n<==\n",
                                              " -> ", "#.", ",@", "(Resource "};

std::string mutate(std::string text, const std::vector<std::string>& seeds, std::mt19937_64& rng) {
  auto pick = [&rng](size_t n) { return n == 0 ? size_t{0} : static_cast<size_t>(rng() % n); };
  const size_t steps = 1 + pick(4);
  for (size_t s = 0; s < steps; ++s) {
    const size_t at = pick(text.size() + 1);
    switch (pick(5)) {
      case 0:
        if (!text.empty()) text[pick(text.size())] = static_cast<char>(pick(256));
        break;
      case 1: text.erase(std::min(at, text.size()), 1 + pick(16)); break;
      case 2: {
        const size_t from = pick(text.size() + 1);
        text.insert(at, text.substr(from, 1 + pick(64)));
        break;
      }
      case 3: text.insert(at, kTokens[pick(kTokens.size())]); break;
      default: {
        const std::string& other = seeds[pick(seeds.size())];
        text = text.substr(0, at) + other.substr(pick(other.size() + 1));
      }
    }
  }
  return text;
}

class BoundedFuzzRun : public testing::TestWithParam<std::string> {};

TEST_P(BoundedFuzzRun, MutatedSeedsAreReadOrRefused) {
  const std::string& target = GetParam();
  const fuzz_tests::Entry entry = fuzz_tests::targets().at(target);
  const std::vector<std::string> seeds = seeds_of(target);
  ASSERT_FALSE(seeds.empty()) << target;
  std::mt19937_64 rng(20261217);
  const auto end = std::chrono::steady_clock::now() + kBudget;
  size_t runs = 0;
  for (; runs < kMaxInputs && std::chrono::steady_clock::now() < end; ++runs) {
    const std::string input = runs < seeds.size() ? seeds[runs] : mutate(seeds[runs % seeds.size()], seeds, rng);
    ASSERT_NO_THROW(entry(input)) << target << " input " << runs << ":\n" << input.substr(0, 2000);
  }
  RecordProperty("inputs", static_cast<int>(runs));
  std::printf("%s: %zu inputs (%zu seeds)\n", target.c_str(), runs, seeds.size());
  EXPECT_GE(runs, std::min<size_t>(seeds.size(), 3));
}

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const auto& [target, entry] : fuzz_tests::targets()) names.push_back(target);
  return names;
}

std::string target_test_name(const testing::TestParamInfo<std::string>& target) { return target.param; }

INSTANTIATE_TEST_SUITE_P(Targets, BoundedFuzzRun, testing::ValuesIn(target_names()), target_test_name);

}  // namespace
