// The refutation memo (chimp/search/search.hpp): a meta-value the network rejects at a node is
// not tried again below it. It skips only meta-values that would fail at once, so the search
// visits the same consistent nodes in the same order and finds the same first plan.
//
// Hand-made domain: wait() can only be planned during a key(?k) that lasts at least 50 ms;
// the problem's ten keys last 10 ms each, so each of wait()'s ten meta-values is rejected by
// temporal propagation wherever it is offered. chores() = look(k1), look(k2), then (in the
// "forge" variant) !forge(long), whose key(long) lasts as long as needed; each look has five
// choices. wait() is ready at every node, so without the memo its ten rejected values are
// tried again at each of them.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "chimp/search/run_problem.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const std::string kKeys = std::string(R"((HybridHTNDomain Keys)
(MaxArgs 2)
(PredicateSymbols mark key !forge look wait chores)
(:operator
 (Head !forge(?k))
 (Add e0 key(?k))
 (Constraint Duration[10,10](task)))
)") + test::kLookAndWaitMethods + R"((:method
 (Head chores())
 (Sub s1 look(?a))
 (Sub s2 look(?b))
 (Values ?a k1)
 (Values ?b k2)
 (Ordering s1 s2))
(:method
 (Head chores())
 (Sub s1 look(?a))
 (Sub s2 look(?b))
 (Sub s3 !forge(?l))
 (Values ?a k1)
 (Values ?b k2)
 (Values ?l long)
 (Ordering s1 s2)
 (Ordering s2 s3))
)";

constexpr int kShortKeys = 10;
constexpr int kMarks = 5;

// Ten short keys and the marks of both looks; whether a long key can be forged is the domain's.
std::string keys_problem() { return test::keys_problem(kShortKeys, kMarks, "(Task g1 wait())\n(Task g2 chores())\n"); }

using test::Outcome;

// The keys problem planned with and without the memo (20 s limit). wait() can gain no value
// and its values rank first, so fixed tasks first would branch on it alone and prove its
// failure once at the root, with or without the memo; off, to count what the memo saves.
test::OnOff memo_on_off(const std::string& ddl, const std::string& pdl) {
  search::PlannerOptions o;
  o.limits.time_seconds = 20;
  o.fixed_task_first = false;
  return test::solve_on_off(ddl, pdl, o, [](search::PlannerOptions& p, bool on) { p.refutation_memo = on; });
}

// Both runs visit the same consistent nodes: what the memo skips is exactly the rejections
// it saves, and each skipped value would have been rejected.
void expect_same_tree(const Outcome& on, const Outcome& off) {
  EXPECT_EQ(on.found, off.found);
  EXPECT_EQ(on.actions, off.actions);
  EXPECT_EQ(on.stats.meta_variables, off.stats.meta_variables);
  EXPECT_EQ(on.stats.backtracks, off.stats.backtracks);
  EXPECT_EQ(on.stats.dead_ends, off.stats.dead_ends);
  EXPECT_EQ(on.stats.meta_values + on.stats.refuted_skipped, off.stats.meta_values);
  EXPECT_EQ(on.stats.inconsistent + on.stats.refuted_skipped, off.stats.inconsistent);
  EXPECT_EQ(off.stats.refuted_skipped, 0u);
}

TEST(RefutationMemo, ARejectedValueIsNotRetriedBelow) {
  // Only the first chores() method: no long key, so no plan; all 25 pairs of looks are tried.
  std::string ddl_text = kKeys;
  ddl_text.erase(ddl_text.rfind("(:method"), std::string::npos);
  std::string ddl = test::write_temp("keys_noforge.ddl", ddl_text);
  std::string pdl = test::write_temp("keys.pdl", keys_problem());
  auto [on, off] = memo_on_off(ddl, pdl);
  EXPECT_FALSE(on.found);
  expect_same_tree(on, off);
  // wait() is ready at every node: the root, the node after chores' expansion (look(k1)
  // ready), its 5 look(k2) nodes and the 25 leaves, 32 nodes; at each its 10 values are
  // rejected, 320 rejections, the only ones in this search.
  EXPECT_EQ(off.stats.inconsistent, 32u * kShortKeys);
  // The root offers wait()'s values first (task creation order) and rejects them there: with
  // the memo they are never tried again.
  EXPECT_EQ(on.stats.inconsistent, static_cast<uint64_t>(kShortKeys));
  EXPECT_EQ(on.stats.refuted_skipped, 31u * kShortKeys);
}

TEST(RefutationMemo, SamePlanWhenALaterSupporterComes) {
  std::string ddl = test::write_temp("keys.ddl", kKeys);
  std::string pdl = test::write_temp("keys.pdl", keys_problem());
  auto [on, off] = memo_on_off(ddl, pdl);
  ASSERT_TRUE(on.found);
  expect_same_tree(on, off);
  // The 25 pairs of looks of the first chores() method fail, with wait() rejected at the
  // same 32 nodes as above (the looks rank first below the root, so wait() is reached at a
  // node only once its looks have failed); under the second method every first value
  // succeeds (the forged key ranks before the short ones), so wait() is never rejected there.
  EXPECT_EQ(off.stats.inconsistent, 32u * kShortKeys);
  EXPECT_EQ(on.stats.inconsistent, static_cast<uint64_t>(kShortKeys));
  ASSERT_EQ(on.actions.size(), 1u);  // !forge(long); wait() is planned during its key
  EXPECT_NE(on.actions[0].find("!forge long"), std::string::npos) << on.actions[0];
}

// wait() reads a mark as well: its meta-values are the 10 keys times the 10 marks. The first
// combination with a short key is rejected, and so is its part "wait() during that key"
// alone, so the other nine combinations with that key are skipped without being tried.
TEST(RefutationMemo, ThePartToBlameRejectsEveryCombinationWithIt) {
  std::string ddl_text = kKeys;
  ddl_text.erase(ddl_text.rfind("(:method"), std::string::npos);
  ddl_text = test::replace_once(ddl_text, "(Pre p0 key(?k))", "(Pre p0 key(?k))\n (Pre p1 mark(?m ?y))");
  std::string ddl = test::write_temp("keys_marks.ddl", ddl_text);
  std::string pdl = test::write_temp("keys.pdl", keys_problem());
  auto [on, off] = memo_on_off(ddl, pdl);
  EXPECT_FALSE(on.found);
  expect_same_tree(on, off);
  EXPECT_EQ(off.stats.inconsistent, 32u * kShortKeys * 2 * kMarks);
  EXPECT_EQ(on.stats.inconsistent, static_cast<uint64_t>(kShortKeys));
}

// On generated RACE problems, with and without guess-ordering, and on a problem of the CHIMP
// oracle: the same plan, the same tree, fewer meta-values tried.
TEST(RefutationMemo, SamePlanFewerMetaValuesOnGeneratedRaceProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  const std::string ddl = test::kInputs + "/domains/ordered_domain.ddl";
  for (auto [goals, seed, guess] : {std::tuple{2, 1, false}, std::tuple{2, 2, false}, std::tuple{3, 2, true},
                                     std::tuple{4, 3, true}}) {
    auto [on, off] = test::solve_on_off(ddl, test::race_problem_file(static_cast<uint64_t>(seed), goals),
                                        test::race_thesis_options(guess),
                                        [](search::PlannerOptions& o, bool memo) { o.refutation_memo = memo; });
    ASSERT_TRUE(on.found) << goals << " goals, seed " << seed;
    expect_same_tree(on, off);
  }
}

// Problems of the CHIMP oracle in their recorded configurations: the same plan and tree.
TEST(RefutationMemo, SamePlanOnOracleProblems) {
  if (!test::have_shared()) GTEST_SKIP() << "../shared absent";
  for (test::OracleSample& c : test::oracle_samples()) {
    auto [on, off] = test::solve_on_off(c.domain, c.problem, c.options,
                                        [](search::PlannerOptions& o, bool memo) { o.refutation_memo = memo; });
    EXPECT_TRUE(on.found) << c.name;
    SCOPED_TRACE(c.name);
    expect_same_tree(on, off);
  }
}

}  // namespace
}  // namespace sc::chimp
