// The legacy RACE domain (../shared/oracle/shop3/race): every problem's translation plans
// with CHIMP, and the plan, mapped back to SHOP2 actions, is SHOP3's first plan and replays
// in the SHOP engine. Skipped when the oracle data is absent.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <unistd.h>

#include "generators/race_problem.hpp"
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
  for (bool parallel : {false, true}) {
    sc::testing::Translated t;
    sc::translators::TranslationOptions options;
    options.parallel = parallel;
    sc::testing::translate_files(t, {kRace + "/shop2_domain.lisp", kRace + "/race_problems_expanded.lisp"},
                                 GetParam(), options);
    // Every construct of the RACE domain is translated exactly (records, counters, fresh
    // names, negated joins per candidate, forall effects over state variables).
    EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
    auto plan = sc::testing::chimp_plan(t, 60, parallel);
    ASSERT_TRUE(plan.has_value()) << GetParam() << (parallel ? " --parallel" : "");
    if (parallel) {
      // Not SHOP's order, but every order the plan leaves open replays (the listed order
      // sorts by earliest start alone and may put a reader before a change at its instant).
      EXPECT_EQ(sc::testing::shop_replay_orders(t, *plan, 30, 1), "") << GetParam();
      continue;
    }
    EXPECT_EQ(sc::testing::shop_replay(t, *plan), "") << GetParam();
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

// Problems that are not in ../shared: seeded move_object problems of the generator, and
// variants SHOP2 cannot solve (the mug stands nowhere; the goal area is no placing area).
// SHOP2 and CHIMP must agree on whether a plan exists, and CHIMP's plans must replay.
std::string write_problem(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() / fmt::format("shopchimp-race-{}-{}.lisp", ::getpid(), name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(RaceGenerated, ShopAndChimpAgreeAndChimpPlansReplay) {
  if (!std::filesystem::exists(kRace + "/shop2_domain.lisp")) GTEST_SKIP() << "no oracle data at " << kRace;
  struct Case {
    std::string name, text;
    bool solvable;
  };
  std::vector<Case> cases;
  for (uint64_t seed : {3u, 5u}) {
    auto problem = sc::generators::generate_race(seed, 1);
    std::string text = sc::generators::race_shop2_problem(problem);
    cases.push_back({problem.name, text, true});
    // Without its On record the mug is nowhere to be picked up.
    std::string nowhere = text;
    for (const std::string& atom : {std::string("(Instance On on1)"), fmt::format("(HasArea on1 {})", problem.goals[0].from),
                                    fmt::format("(HasPhysicalEntity on1 {})", problem.goals[0].object)}) {
      ASSERT_NE(nowhere.find(atom), std::string::npos) << atom << " in " << text;
      nowhere.replace(nowhere.find(atom), atom.size(), "");
    }
    cases.push_back({problem.name + "-nowhere", nowhere, false});
  }
  for (const Case& c : cases) {
    for (bool parallel : {false, true}) {
      SCOPED_TRACE(c.name + (parallel ? " --parallel" : ""));
      sc::testing::Translated t;
      sc::translators::TranslationOptions options;
      options.parallel = parallel;
      const std::string file = write_problem(c.name, c.text);
      sc::testing::translate_files(t, {kRace + "/shop2_domain.lisp", file}, "", options);
      std::filesystem::remove(file);
      EXPECT_TRUE(t.result.report.exact()) << t.result.summary;
      auto shop = sc::testing::shop_plan_length(t);
      ASSERT_EQ(shop.has_value(), c.solvable);
      auto plan = sc::testing::chimp_plan(t, 60, true);
      ASSERT_EQ(plan.has_value(), c.solvable) << t.result.summary;
      if (plan) {
        EXPECT_EQ(sc::testing::shop_replay_orders(t, *plan, 30, 1), "");
      }
    }
  }
}

}  // namespace
