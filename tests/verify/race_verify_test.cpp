// The decomposition check on generated RACE problems (the legacy SHOP2 RACE domain in
// ../shared, problems from `shopchimp generate race`): CHIMP's plan of the strict
// translation is a decomposition of the problem's :unordered goals, two neighbouring steps
// swapped or one argument changed make it none. The node limit is what makes the test able
// to fail: before the memo of failed situations (docs/validate.md) race-g6-s1's plan needed
// about 4 million verifier nodes, race-g6-s4's 170 000. Counts, not seconds.
// Also a small hand-made domain where the memo decides what the cuts cannot.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "plan/json_writer.hpp"
#include "plan/plan_file.hpp"
#include "tests/verify/race_cases.hpp"
#include "tests/verify/verify_cli.hpp"

namespace sc::test {
namespace {

namespace fs = std::filesystem;

bool has(const ToolRun& r, const std::string& text) { return r.out.find(text) != std::string::npos; }

ToolRun validate(const RaceCase& c, const std::string& plan) {
  return run_shopchimp("validate", {kRace + "/shop2_domain.lisp", c.problem, plan, "--node-limit", "300000", "--stats"});
}

class RaceVerify : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(RaceVerify, ChimpPlanIsADecompositionAndMutationsAreNot) {
  if (!fs::exists(kRace + "/shop2_domain.lisp")) GTEST_SKIP() << "no " << kRace;
  const RaceCase c = race_case(GetParam().first, GetParam().second);
  const ToolRun ok = validate(c, c.plan);
  EXPECT_EQ(ok.code, 0) << ok.out;
  EXPECT_TRUE(has(ok, "valid: a decomposition of the problem's tasks")) << ok.out;

  const plan::Plan original = plan::load_plan_file(c.plan);
  const std::vector<int> steps = real_steps(original);
  ASSERT_GT(steps.size(), 60u);
  // Two neighbouring steps of different operators swapped, at three places.
  for (size_t at : {steps.size() / 4, steps.size() / 2, 3 * steps.size() / 4}) {
    plan::Plan p = original;
    size_t k = at;
    while (k + 1 < steps.size() && p.actions[static_cast<size_t>(steps[k])].name == p.actions[static_cast<size_t>(steps[k + 1])].name) ++k;
    ASSERT_LT(k + 1, steps.size());
    plan::Action& a = p.actions[static_cast<size_t>(steps[k])];
    plan::Action& b = p.actions[static_cast<size_t>(steps[k + 1])];
    std::swap(a.name, b.name);
    std::swap(a.args, b.args);
    const std::string file = write_file(c.dir, "swap" + std::to_string(k) + ".json", plan::plan_json(p));
    const ToolRun r = validate(c, file);
    EXPECT_EQ(r.code, 1) << "steps " << k + 1 << " and " << k + 2 << " swapped\n" << r.out;
  }
  // The first !MOVE_BASE after the middle goes elsewhere: another area the problem names.
  plan::Plan p = original;
  auto it = std::find_if(steps.begin() + static_cast<long>(steps.size() / 2), steps.end(),
                         [&](int i) { return p.actions[static_cast<size_t>(i)].name == "!MOVE_BASE"; });
  ASSERT_NE(it, steps.end());
  std::string& area = p.actions[static_cast<size_t>(*it)].args.at(0);
  area = area == "PREMANIPULATIONAREAEASTTABLE2" ? "PREMANIPULATIONAREAWESTTABLE2" : "PREMANIPULATIONAREAEASTTABLE2";
  const ToolRun wrong = validate(c, write_file(c.dir, "wrong.json", plan::plan_json(p)));
  EXPECT_EQ(wrong.code, 1) << wrong.out;
}

INSTANTIATE_TEST_SUITE_P(Generated, RaceVerify,
                         ::testing::Values(std::make_pair(6, 1), std::make_pair(6, 4), std::make_pair(6, 2)),
                         [](const auto& p) {
                           return "g" + std::to_string(p.param.first) + "s" + std::to_string(p.param.second);
                         });

// N compound TICK tasks, each reduced to the same step (!say x), in any order (:unordered).
// A plan of N such steps and one more, (!say y), is no decomposition: every order of the
// ticks reproduces the N steps and then the network is empty before step N+1. The cuts
// cannot see it (the ticks are compound), so without the memo the search tries all N!
// orders; with it, the situation after k steps is the set of ticks left, and each of the
// 2^N sets fails once.
TEST(VerifyMemo, InterchangeableTasksAreSearchedOncePerSituation) {
  const int n = 8;
  std::string tasks = "(:unordered", plan;
  for (int i = 1; i <= n; ++i) {
    tasks += " (tick " + std::to_string(i) + ")";
    plan += "(!say x)\n";
  }
  tasks += ")";
  const auto dir = test_dir();
  const std::string domain = write_file(dir, "d.lisp", R"((defdomain ticks (
  (:operator (!say ?w) () () ())
  (:method (tick ?i) () ((!say x))))))");
  const std::string problem = write_file(dir, "p.lisp", "(defproblem p ticks () (" + tasks + "))\n");
  const ToolRun ok = run_shopchimp("validate", {domain, problem, write_file(dir, "ok.txt", plan), "--stats"});
  EXPECT_EQ(ok.code, 0) << ok.out;
  // One extra step: rejected, every situation searched once. Each of the 2^8 = 256 sets of
  // ticks left is a node, and each set with j ticks left is entered from at most j nodes
  // after a step and j after a reduction; 8! = 40320 orders would take far more than 5000.
  const ToolRun bad = run_shopchimp("validate", {domain, problem, write_file(dir, "bad.txt", plan + "(!say y)\n"), "--stats",
                                                 "--node-limit", "5000"});
  EXPECT_EQ(bad.code, 1) << bad.out;
  EXPECT_TRUE(has(bad, "the decomposition is complete after 8 steps, before step 9 (!SAY Y)")) << bad.out;
}

}  // namespace
}  // namespace sc::test
