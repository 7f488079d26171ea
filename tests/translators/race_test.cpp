// The legacy RACE domain (../shared/oracle/shop3/race): every problem's translation plans
// with CHIMP, and the plan, mapped back to SHOP2 actions, is SHOP3's first plan and replays
// in the SHOP engine. Skipped when the oracle data is absent.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include "tests/translators/translation_harness.hpp"

namespace {

const std::string kRace = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3/race";

// SHOP3's plan file: one "(!OP ARGS) cost" per line after ';;' comments.
std::vector<std::string> oracle_plan(const std::string& problem) {
  std::string file = problem;
  for (char& c : file) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::ifstream in(kRace + "/plans/" + file + ".plan");
  std::vector<std::string> steps;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == ';') continue;
    steps.push_back(line.substr(0, line.rfind(')') + 1));
  }
  return steps;
}

class RaceTranslation : public ::testing::TestWithParam<std::string> {};

TEST_P(RaceTranslation, ChimpPlansSHOP2sFirstPlan) {
  if (!std::filesystem::exists(kRace + "/shop2_domain.lisp")) GTEST_SKIP() << "no oracle data at " << kRace;
  for (bool parallel : {false}) {
    sc::testing::Translated t;
    sc::translators::TranslationOptions options;
    options.parallel = parallel;
    sc::testing::translate_files(t, {kRace + "/shop2_domain.lisp", kRace + "/race_problems_expanded.lisp"},
                                 GetParam(), options);
    auto plan = sc::testing::chimp_plan(t, 60);
    ASSERT_TRUE(plan.has_value()) << GetParam() << (parallel ? " --parallel" : "");
    EXPECT_EQ(sc::testing::shop_replay(t, *plan), "") << GetParam();
    if (parallel) continue;  // a parallel plan's earliest-start order need not be SHOP's order
    std::vector<std::string> steps;
    for (const auto& a : plan->actions) {
      std::string s = "(" + a.name;
      for (const auto& arg : a.args) s += " " + arg;
      steps.push_back(s + ")");
    }
    EXPECT_EQ(steps, oracle_plan(GetParam()));
  }
}

INSTANTIATE_TEST_SUITE_P(Race, RaceTranslation,
                         ::testing::Values("RACE-SERVE-COFFEE-1", "RACE-MOVE-OBJECT-1", "RACE-MOVE-OBJECT-2",
                                           "RACE-SERVE-COFFEE-2", "RACE-CLEAR-TABLE-1", "RACE-TWO-TASKS-1"));

}  // namespace
