#include "plan/partial_order.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

namespace sc::plan {

Reachability::Reachability(size_t n, const Edges& edges) : n_(n), words_((n + 63) / 64), rows_(n * words_, 0) {
  std::vector<std::vector<int>> successors(n);
  for (auto [from, to] : edges) {
    if (from < 0 || to <= from || static_cast<size_t>(to) >= n)
      throw std::invalid_argument("a precedence must run forward in plan order");
    successors[static_cast<size_t>(from)].push_back(to);
  }
  // Index order is topological: a successor's row is complete before its predecessors'.
  for (size_t i = n; i-- > 0;) {
    uint64_t* row = &rows_[i * words_];
    for (int j : successors[i]) {
      const uint64_t* sub = &rows_[static_cast<size_t>(j) * words_];
      for (size_t w = 0; w < words_; ++w) row[w] |= sub[w];
      row[static_cast<size_t>(j) >> 6] |= uint64_t{1} << (j & 63);
    }
  }
}

// Only the direct predecessors of an action are candidates for its reduced edges; a
// candidate is implied when another candidate reaches it. Edges run forward, so only
// higher-numbered candidates can reach a candidate: they are searched first, and the search
// over the already reduced predecessors stops below the lowest candidate. No n x n table,
// so plans of hundreds of thousands of actions stay cheap.
Edges transitive_reduction(size_t n, const Edges& edges) {
  std::vector<std::vector<int>> predecessors(n);
  for (auto [from, to] : edges) {
    if (from < 0 || to <= from || static_cast<size_t>(to) >= n)
      throw std::invalid_argument("a precedence must run forward in plan order");
    predecessors[static_cast<size_t>(to)].push_back(from);
  }
  std::vector<std::vector<int>> reduced(n);
  std::vector<size_t> reached_by(n, n);  // stamp: the action whose candidates reached it
  std::vector<int> stack;
  for (size_t i = 0; i < n; ++i) {
    auto& candidates = predecessors[i];
    std::sort(candidates.begin(), candidates.end(), std::greater<>());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    if (candidates.empty()) continue;
    const int lowest = candidates.back();
    for (int candidate : candidates) {
      if (reached_by[static_cast<size_t>(candidate)] == i) continue;
      reduced[i].push_back(candidate);
      stack.assign(1, candidate);
      while (!stack.empty()) {
        int node = stack.back();
        stack.pop_back();
        for (int p : reduced[static_cast<size_t>(node)]) {
          if (p < lowest || reached_by[static_cast<size_t>(p)] == i) continue;
          reached_by[static_cast<size_t>(p)] = i;
          stack.push_back(p);
        }
      }
    }
  }
  Edges out;
  for (size_t i = 0; i < n; ++i)
    for (int p : reduced[i]) out.emplace_back(p, static_cast<int>(i));
  std::sort(out.begin(), out.end());
  return out;
}

size_t count_not_implied(const Edges& of, const Reachability& order) {
  return static_cast<size_t>(std::count_if(of.begin(), of.end(), [&](const auto& e) { return !order.before(e.first, e.second); }));
}

namespace {

struct Indegrees {
  std::vector<std::vector<int>> successors;
  std::vector<int> missing;  // predecessors not yet placed
  Indegrees(size_t n, const Edges& edges) : successors(n), missing(n, 0) {
    for (auto [from, to] : edges) {
      successors[static_cast<size_t>(from)].push_back(to);
      ++missing[static_cast<size_t>(to)];
    }
  }
};

}  // namespace

std::vector<int> random_linearisation(size_t n, const Edges& edges, std::mt19937_64& rng) {
  Indegrees g(n, edges);
  std::vector<int> ready, order;
  for (size_t i = 0; i < n; ++i)
    if (g.missing[i] == 0) ready.push_back(static_cast<int>(i));
  while (!ready.empty()) {
    std::uniform_int_distribution<size_t> pick(0, ready.size() - 1);
    size_t k = pick(rng);
    int a = ready[k];
    ready[k] = ready.back();
    ready.pop_back();
    order.push_back(a);
    for (int s : g.successors[static_cast<size_t>(a)])
      if (--g.missing[static_cast<size_t>(s)] == 0) ready.push_back(s);
  }
  return order;
}

size_t for_each_linearisation(size_t n, const Edges& edges, const std::function<bool(const std::vector<int>&)>& visit) {
  Indegrees g(n, edges);
  std::vector<int> order;
  std::vector<bool> placed(n, false);
  size_t visited = 0;
  bool stop = false;
  std::function<void()> extend = [&] {
    if (order.size() == n) {
      ++visited;
      stop = !visit(order);
      return;
    }
    for (size_t a = 0; a < n && !stop; ++a) {
      if (placed[a] || g.missing[a] != 0) continue;
      placed[a] = true;
      order.push_back(static_cast<int>(a));
      for (int s : g.successors[a]) --g.missing[static_cast<size_t>(s)];
      extend();
      for (int s : g.successors[a]) ++g.missing[static_cast<size_t>(s)];
      order.pop_back();
      placed[a] = false;
    }
  };
  extend();
  return visited;
}

}  // namespace sc::plan
