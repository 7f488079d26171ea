// Orders of partially ordered plans (plan/linearize.hpp), checked against a brute-force
// enumeration of the permutations that respect the same constraints.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "plan/linearize.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {
namespace {

Action timed(int64_t es, int64_t ls) {
  Action a;
  a.name = "!a";
  a.time = TimeWindow{es, ls, es + 1, ls + 1};
  return a;
}

bool consistent(const Plan& plan, const std::vector<int>& order) {
  std::vector<size_t> at(order.size());
  for (size_t i = 0; i < order.size(); ++i) at[static_cast<size_t>(order[i])] = i;
  for (const auto& [from, to] : plan.precedences)
    if (at[static_cast<size_t>(from)] > at[static_cast<size_t>(to)]) return false;
  for (size_t a = 0; a < order.size(); ++a)
    for (size_t b = 0; b < order.size(); ++b)
      if (plan.actions[a].time->latest_start < plan.actions[b].time->earliest_start && at[a] > at[b]) return false;
  return true;
}

TEST(Linearize, EarliestStartOrderKeepsTiesInListedOrder) {
  Plan plan;
  plan.actions = {timed(5, 9), timed(0, 9), timed(5, 5), timed(1, 1)};
  EXPECT_EQ(earliest_start_order(plan), (std::vector<int>{1, 3, 0, 2}));
}

TEST(Linearize, EarliestStartOrderBreaksTiesByPrecedence) {
  // A change and its reader both start at 5 (the change takes no time): listed reader first,
  // the precedence puts the change first. Sorting by start alone would keep the listed order.
  Plan plan;
  plan.actions = {timed(5, 9), timed(5, 9), timed(2, 9)};
  plan.precedences = {{1, 0}};
  const std::vector<int> order = earliest_start_order(plan);
  EXPECT_EQ(order, (std::vector<int>{2, 1, 0}));
  EXPECT_TRUE(consistent(plan, order));
}

// The definition of earliest_start_order, step by step: of the actions whose predecessors are
// all placed, the least (earliest start, index).
std::vector<int> least_ready_first(const Plan& plan) {
  const size_t n = plan.actions.size();
  std::vector<bool> placed(n, false);
  std::vector<int> order;
  auto ready = [&](size_t b) {
    if (placed[b]) return false;
    for (const auto& [from, to] : plan.precedences)
      if (static_cast<size_t>(to) == b && !placed[static_cast<size_t>(from)]) return false;
    for (size_t a = 0; a < n; ++a)
      if (!placed[a] && plan.actions[a].time->latest_start < plan.actions[b].time->earliest_start) return false;
    return true;
  };
  while (order.size() < n) {
    size_t best = n;
    for (size_t b = 0; b < n; ++b)
      if (ready(b) && (best == n || plan.actions[b].time->earliest_start < plan.actions[best].time->earliest_start)) best = b;
    placed[best] = true;
    order.push_back(static_cast<int>(best));
  }
  return order;
}

TEST(Linearize, EarliestStartOrderIsTheLeastReadyActionAtEachStep) {
  std::mt19937 rng(11);
  for (int round = 0; round < 40; ++round) {
    Plan plan;
    const int n = 2 + static_cast<int>(rng() % 12);
    for (int i = 0; i < n; ++i) {
      const int64_t es = static_cast<int64_t>(rng() % 6);
      plan.actions.push_back(timed(es, es + static_cast<int64_t>(rng() % 4)));
    }
    for (int k = 0; k < n / 2; ++k) {
      const int a = static_cast<int>(rng() % static_cast<unsigned>(n)), b = static_cast<int>(rng() % static_cast<unsigned>(n));
      // Forward in index and not backward in start: with the windows' orders (which go to a
      // strictly later start) no cycle.
      const auto& ta = plan.actions[static_cast<size_t>(a)].time;
      const auto& tb = plan.actions[static_cast<size_t>(b)].time;
      if (a < b && ta->earliest_start <= tb->earliest_start) plan.precedences.push_back({a, b});
    }
    const std::vector<int> order = earliest_start_order(plan);
    EXPECT_EQ(order, least_ready_first(plan)) << "round " << round;
    EXPECT_TRUE(consistent(plan, order)) << "round " << round;
  }
}

TEST(Linearize, EarliestStartOrderOfALongUntimedPlanIsTheListedOrder) {
  // 300 000 actions without times or precedences (Towers pfile_18 has 262 143): the listed
  // order, without comparing every ready action at every step (4.5e10 comparisons before).
  Plan plan;
  plan.actions.resize(300000);
  const std::vector<int> order = earliest_start_order(plan);
  ASSERT_EQ(order.size(), plan.actions.size());
  for (size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], static_cast<int>(i));
}

TEST(Linearize, RandomOrdersAreTheConsistentPermutations) {
  // 0 before 2 by a precedence, 3 before 1 by the windows (3 must start by 2, 1 not before 4).
  Plan plan;
  plan.actions = {timed(0, 10), timed(4, 10), timed(0, 10), timed(0, 2)};
  plan.precedences = {{0, 2}};
  std::set<std::vector<int>> expected;
  std::vector<int> perm(4);
  std::iota(perm.begin(), perm.end(), 0);
  do
    if (consistent(plan, perm)) expected.insert(perm);
  while (std::next_permutation(perm.begin(), perm.end()));
  ASSERT_EQ(expected.size(), 6u);  // 4!/(2*2): two independent pairs
  const auto orders = random_linearisations(plan, 200, 7);
  ASSERT_EQ(orders.size(), 200u);
  std::set<std::vector<int>> drawn(orders.begin(), orders.end());
  EXPECT_EQ(drawn, expected);
  EXPECT_EQ(random_linearisations(plan, 200, 7), orders);  // deterministic
  EXPECT_NE(random_linearisations(plan, 200, 8), orders);
}

TEST(Linearize, ACycleIsAnError) {
  Plan plan;
  plan.actions = {timed(0, 10), timed(0, 10)};
  plan.precedences = {{0, 1}, {1, 0}};
  EXPECT_THROW(random_linearisations(plan, 1, 1), Error);
}

}  // namespace
}  // namespace sc::plan
