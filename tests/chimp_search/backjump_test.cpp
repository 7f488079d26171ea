// Conflict-directed backjumping (chimp/search/search.hpp) against chronological backtracking.
//
// Hand-made domain: chores() has two methods. The first has look(k1) and look(k2) (five
// choices each, none of which matters) and wait(), which must lie during a key that lasts
// 50 ms, while the problem's keys last 10 ms: its ten values are rejected by the STN for
// constraints the looks take no part in. The second method has the looks and two !tidy()
// (more subtasks, so the value ordering ranks it after the first). With `forge`,
// look(k1) has a third method, ranked last, whose !forge(long) creates a key long enough.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kChores = std::string(R"((HybridHTNDomain Chores)
(MaxArgs 2)
(PredicateSymbols mark key !forge !tidy look wait chores)
(:operator
 (Head !tidy())
 (Constraint Duration[1,1](task)))
(:operator
 (Head !forge(?k))
 (Add e0 key(?k))
 (Constraint Duration[60,60](task)))
)") + test::kLookAndWaitMethods + R"({forge}(:method
 (Head chores())
 (Sub s1 look(?a))
 (Sub s2 look(?b))
 (Sub s3 wait())
 (Values ?a k1)
 (Values ?b k2)
 (Ordering s1 s2))
{second})";

constexpr const char* kForgeMethod = R"((:method
 (Head look(?k))
 (Sub s1 !forge(?l))
 (Values ?k k1)
 (Values ?l long))
)";

constexpr const char* kSecondMethod = R"((:method
 (Head chores())
 (Sub s1 look(?a))
 (Sub s2 look(?b))
 (Sub s3 !tidy())
 (Sub s4 !tidy())
 (Values ?a k1)
 (Values ?b k2)
 (Ordering s1 s2))
)";

constexpr int kKeys = 10;
constexpr int kMarks = 5;

std::string chores_problem() { return test::keys_problem(kKeys, kMarks, "(Task g1 chores())\n"); }

test::OnOff jump_or_not(bool forge, bool second) {
  std::string ddl_text = kChores;
  ddl_text = test::replace_once(ddl_text, "{forge}", forge ? kForgeMethod : "");
  ddl_text = test::replace_once(ddl_text, "{second}", second ? kSecondMethod : "");
  std::string name = fmt::format("chores_{}_{}", forge, second);
  std::string ddl = test::write_temp(name + ".ddl", ddl_text);
  std::string pdl = test::write_temp("chores.pdl", chores_problem());
  search::PlannerOptions o;
  o.limits.time_seconds = 20;
  // The look-ahead would see at once that wait() can never be planned (no task forges a key)
  // and end the first method there: without it the failure is found by search, as in larger
  // problems where the look-ahead cannot tell.
  o.lookahead = false;
  o.forward_check = false;
  return test::solve_on_off(
      ddl, pdl, o, [](search::PlannerOptions& p, bool on) { p.backjump = on; }, true);
}

TEST(Backjump, JumpsOverChoicesTheFailureDoesNotDependOn) {
  auto [on, off] = jump_or_not(false, true);
  ASSERT_TRUE(on.found && off.found);
  // Both plan chores by its second method; the looks pick their first marks either way.
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(off.stats.backjumps, 0u);
  // With jumps: chores' first method, look(k1) x0, look(k2) x0, wait()'s ten values rejected
  // (their negative cycles: the key's duration, the problem's; wait()'s duration, posted when
  // the first method created it; During, wait()'s own), then back over both looks at once
  // to the root, which tries the second method, its two looks and two !tidy(): 18 values,
  // 2 jumps.
  EXPECT_EQ(on.stats.backjumps, 2u);
  EXPECT_EQ(on.stats.meta_values, 18u);
  EXPECT_EQ(on.stats.complete_reruns, 0u);
  // Chronologically every pair of looks is tried under the first method (5 x 5 leaves).
  EXPECT_GT(off.stats.meta_values, 5u * kMarks + kMarks);
}

TEST(Backjump, NoPlanIsOnlySaidBySearchThatLeftNothingOut) {
  // Without the second method there is no plan; the search that jumped reruns without jumps
  // before it says so.
  auto [on, off] = jump_or_not(false, false);
  EXPECT_FALSE(on.found);
  EXPECT_FALSE(off.found);
  EXPECT_EQ(on.stats.complete_reruns, 1u);
}

TEST(Backjump, TheRerunFindsThePlanAJumpLeftOut) {
  // look(k1)'s forge method, ranked after the marks, creates a key wait() fits in. The
  // conflict sets do not see that (wait()'s failures name only the problem's keys and the
  // chores decision), so the jump skips it and the only plan with the first chores method is
  // left out; there is no second method, so the search ends without a plan and the rerun
  // without jumps finds it: the same plan as chronological backtracking.
  auto [on, off] = jump_or_not(true, false);
  ASSERT_TRUE(off.found);
  ASSERT_TRUE(on.found);
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(on.stats.complete_reruns, 1u);
  ASSERT_EQ(on.actions.size(), 1u);
  EXPECT_NE(on.actions[0].find("!forge long"), std::string::npos) << on.actions[0];
}

// On generated RACE problems and the oracle samples: a plan whenever chronological search
// finds one, every plan passes the plan check (solve_on_off checks both).
TEST(Backjump, PlansWheneverChronologicalSearchDoes) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  auto set = [](search::PlannerOptions& p, bool on) { p.backjump = on; };
  for (auto [goals, seed, guess] : {std::tuple{2, 1, false}, std::tuple{2, 2, false}, std::tuple{3, 1, false},
                                     std::tuple{3, 2, true}, std::tuple{4, 3, true}, std::tuple{5, 1, true}}) {
    auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                        test::race_thesis_options(guess), set, true);
    EXPECT_TRUE(off.found) << goals << " goals, seed " << seed;
    EXPECT_EQ(on.found, off.found) << goals << " goals, seed " << seed;
  }
  for (test::OracleSample& c : test::oracle_samples()) {
    auto [on, off] = test::solve_on_off(c.domain, c.problem, c.options, set, true);
    EXPECT_TRUE(off.found) << c.name;
    EXPECT_EQ(on.found, off.found) << c.name;
  }
}

}  // namespace
}  // namespace sc::chimp
