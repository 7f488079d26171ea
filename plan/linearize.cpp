#include "plan/linearize.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <random>
#include <utility>

#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

// Predecessor lists: the precedences, and the pairs the time windows order.
std::vector<std::vector<int>> predecessors(const Plan& plan) {
  const size_t n = plan.actions.size();
  std::vector<std::vector<int>> before(n);
  for (const auto& [from, to] : plan.precedences) before[static_cast<size_t>(to)].push_back(from);
  for (size_t a = 0; a < n; ++a) {
    if (!plan.actions[a].time) continue;
    for (size_t b = 0; b < n; ++b) {
      if (a != b && plan.actions[b].time && plan.actions[a].time->latest_start < plan.actions[b].time->earliest_start)
        before[b].push_back(static_cast<int>(a));
    }
  }
  return before;
}

// Kahn's algorithm: `choose(ready)` picks the index of the next action among those whose
// predecessors are all placed; the pick is swapped to the back and removed, so the order of
// `ready` (and with it every seeded draw) is the same on every run.
template <typename Choose>
std::vector<int> consistent_order(const Plan& plan, const std::vector<std::vector<int>>& before, Choose choose) {
  const size_t n = plan.actions.size();
  std::vector<std::vector<int>> after(n);
  std::vector<size_t> waiting(n);
  for (size_t b = 0; b < n; ++b) {
    waiting[b] = before[b].size();
    for (int a : before[b]) after[static_cast<size_t>(a)].push_back(static_cast<int>(b));
  }
  std::vector<int> ready;
  for (size_t b = 0; b < n; ++b)
    if (waiting[b] == 0) ready.push_back(static_cast<int>(b));
  std::vector<int> order;
  while (!ready.empty()) {
    std::swap(ready[choose(ready)], ready.back());
    const int a = ready.back();
    ready.pop_back();
    order.push_back(a);
    for (int b : after[static_cast<size_t>(a)])
      if (--waiting[static_cast<size_t>(b)] == 0) ready.push_back(b);
  }
  if (order.size() != n) throw Error("the plan's precedences and time windows order its actions in a cycle");
  return order;
}

}  // namespace

std::vector<int> earliest_start_order(const Plan& plan) {
  // The ready action that starts first: equal earliest starts are common (actions of no
  // duration, a change and its reader meeting at one point), and sorting by start alone
  // could put the reader before the change it waits for. The ready actions are kept in a
  // heap on (earliest start, index), which is unique per action: the same order as taking
  // the least of the ready ones each time, without scanning them all at every step (that
  // scan made an untimed plan of n actions cost n^2 / 2 comparisons: Towers pfile_18's
  // 262 143 actions took minutes before the plan was checked at all).
  const size_t n = plan.actions.size();
  const auto before = predecessors(plan);
  std::vector<std::vector<int>> after(n);
  std::vector<size_t> waiting(n);
  for (size_t b = 0; b < n; ++b) {
    waiting[b] = before[b].size();
    for (int a : before[b]) after[static_cast<size_t>(a)].push_back(static_cast<int>(b));
  }
  using Key = std::pair<int64_t, int>;
  auto key = [&](int a) {
    const auto& t = plan.actions[static_cast<size_t>(a)].time;
    return Key{t ? t->earliest_start : 0, a};
  };
  std::priority_queue<Key, std::vector<Key>, std::greater<>> ready;
  for (size_t b = 0; b < n; ++b)
    if (waiting[b] == 0) ready.push(key(static_cast<int>(b)));
  std::vector<int> order;
  order.reserve(n);
  while (!ready.empty()) {
    const int a = ready.top().second;
    ready.pop();
    order.push_back(a);
    for (int b : after[static_cast<size_t>(a)])
      if (--waiting[static_cast<size_t>(b)] == 0) ready.push(key(b));
  }
  if (order.size() != n) throw Error("the plan's precedences and time windows order its actions in a cycle");
  return order;
}

std::vector<std::vector<int>> random_linearisations(const Plan& plan, size_t count, uint64_t seed) {
  const auto before = predecessors(plan);
  std::mt19937_64 rng(seed);  // fully specified by the standard: the same orders everywhere
  std::vector<std::vector<int>> orders;
  for (size_t k = 0; k < count; ++k) {
    // The modulo of a 64-bit draw: not exactly uniform, but portable (the distributions are not).
    orders.push_back(consistent_order(plan, before, [&](const std::vector<int>& ready) {
      return static_cast<size_t>(rng() % ready.size());
    }));
  }
  return orders;
}

}  // namespace sc::plan
