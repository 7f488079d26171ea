// Symbolic network: hand-checked propagation, refusal, rollback, and random networks against
// brute-force enumeration of assignments.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "chimp/symbolic/symbolic_network.hpp"

namespace sc::chimp {
namespace {

using Values = std::vector<SymbolId>;

TEST(Symbolic, EqualityIntersectsDomains) {
  SymbolicNetwork net(100);
  const VarId x = *net.add_variable(Values{1, 2, 3, 70});
  const VarId y = *net.add_variable(Values{2, 3, 4, 70, 99});
  ASSERT_TRUE(net.add_equal(x, y));
  EXPECT_EQ(net.values(x), (Values{2, 3, 70}));
  EXPECT_EQ(net.values(y), (Values{2, 3, 70}));
  const VarId z = net.add_variable();
  EXPECT_EQ(net.domain_size(z), 100u);
  ASSERT_TRUE(net.add_equal(z, y));
  ASSERT_TRUE(net.restrict_to(z, Values{70, 5}));
  EXPECT_EQ(net.value(x), SymbolId{70});
}

TEST(Symbolic, DifferencePrunesSingletons) {
  SymbolicNetwork net(10);
  const VarId x = *net.add_variable(Values{1, 2});
  const VarId y = *net.add_variable(Values{1, 2});
  const VarId z = *net.add_variable(Values{1, 2, 3});
  ASSERT_TRUE(net.add_different(x, y));
  ASSERT_TRUE(net.add_different(y, z));
  EXPECT_EQ(net.domain_size(x), 2u);  // no singleton yet: nothing to prune
  ASSERT_TRUE(net.exclude(x, Values{2}));
  EXPECT_EQ(net.value(y), SymbolId{2});
  EXPECT_EQ(net.values(z), (Values{1, 3}));
  EXPECT_FALSE(net.add_equal(x, y));
  EXPECT_FALSE(net.add_different(x, x));
  EXPECT_TRUE(net.add_equal(x, x));
}

TEST(Symbolic, RefusedAdditionLeavesDomainsUnchanged) {
  SymbolicNetwork net(8);
  const VarId x = *net.add_variable(Values{1, 2});
  const VarId y = *net.add_variable(Values{1, 2, 3});
  const VarId z = *net.add_variable(Values{1});
  ASSERT_TRUE(net.add_equal(x, y));
  ASSERT_TRUE(net.add_different(y, z));  // y = 2, so x = 2
  EXPECT_EQ(net.value(x), SymbolId{2});
  EXPECT_FALSE(net.restrict_to(x, Values{1, 3}));
  EXPECT_FALSE(net.exclude(y, Values{2}));
  EXPECT_EQ(net.value(x), SymbolId{2});
  EXPECT_EQ(net.value(y), SymbolId{2});
  EXPECT_EQ(net.stats().failures, 2u);
  EXPECT_FALSE(net.add_variable(Values{}).has_value());
}

TEST(Symbolic, RollbackRestoresDomainsConstraintsAndVariables) {
  SymbolicNetwork net(130);  // three words per domain
  const VarId x = *net.add_variable(Values{0, 64, 128, 129});
  const VarId y = net.add_variable();
  const auto cp = net.checkpoint();
  ASSERT_TRUE(net.add_equal(x, y));
  const VarId z = *net.add_variable(Values{129});
  ASSERT_TRUE(net.add_different(z, y));
  EXPECT_EQ(net.values(y), (Values{0, 64, 128}));
  net.rollback(cp);
  EXPECT_EQ(net.variable_count(), 2u);
  EXPECT_EQ(net.values(x), (Values{0, 64, 128, 129}));
  EXPECT_EQ(net.domain_size(y), 130u);
  // The equality is gone: restricting y no longer touches x.
  ASSERT_TRUE(net.restrict_to(y, Values{5}));
  EXPECT_EQ(net.domain_size(x), 4u);
}

// The propagation fixpoint, computed naively: sweep all constraints until nothing changes.
struct Model {
  struct Binary {
    bool equal;
    VarId x, y;
  };
  std::vector<std::vector<bool>> domains;
  std::vector<Binary> binaries;

  bool fixpoint() {
    for (bool changed = true; changed;) {
      changed = false;
      for (const Binary& c : binaries) {
        auto& dx = domains[c.x];
        auto& dy = domains[c.y];
        for (size_t v = 0; v < dx.size(); ++v) {
          if (c.equal && dx[v] != dy[v] && (dx[v] || dy[v])) {
            dx[v] = dy[v] = false;
            changed = true;
          }
        }
        if (!c.equal) {
          for (auto [from, to] : {std::pair{&dx, &dy}, std::pair{&dy, &dx}}) {
            if (std::count(from->begin(), from->end(), true) != 1) continue;
            const auto v = static_cast<size_t>(std::find(from->begin(), from->end(), true) - from->begin());
            if ((*to)[v]) {
              (*to)[v] = false;
              changed = true;
            }
          }
        }
      }
    }
    for (const auto& d : domains)
      if (std::count(d.begin(), d.end(), true) == 0) return false;
    return true;
  }

  // Values that occur in at least one full solution, per variable; empty if none exists.
  std::vector<std::vector<bool>> supported() const {
    const size_t n = domains.size(), k = domains.empty() ? 0 : domains[0].size();
    std::vector<std::vector<bool>> seen(n, std::vector<bool>(k, false));
    std::vector<size_t> a(n, 0);
    bool any = false;
    const auto solve = [&](auto&& self, size_t i) -> void {
      if (i == n) {
        for (const Binary& c : binaries)
          if ((a[c.x] == a[c.y]) != c.equal) return;
        any = true;
        for (size_t j = 0; j < n; ++j) seen[j][a[j]] = true;
        return;
      }
      for (size_t v = 0; v < k; ++v) {
        if (!domains[i][v]) continue;
        a[i] = v;
        self(self, i + 1);
      }
    };
    solve(solve, 0);
    return any ? seen : std::vector<std::vector<bool>>{};
  }
};

std::vector<bool> domain_of(const SymbolicNetwork& net, VarId x) {
  std::vector<bool> d(net.universe(), false);
  for (const SymbolId v : net.values(x)) d[v] = true;
  return d;
}

TEST(Symbolic, RandomNetworksAgreeWithBruteForce) {
  std::mt19937 rng(2024);
  for (int round = 0; round < 3000; ++round) {
    SCOPED_TRACE(round);
    const size_t k = 2 + rng() % 4;
    const size_t n = 2 + rng() % 4;
    SymbolicNetwork net(k);
    Model model;
    for (size_t i = 0; i < n; ++i) {
      net.add_variable();
      model.domains.emplace_back(k, true);
    }
    std::vector<std::pair<SymbolicNetwork::Checkpoint, Model>> saved;
    for (int step = 0; step < 12; ++step) {
      const auto action = rng() % 10;
      if (action == 0) {
        saved.emplace_back(net.checkpoint(), model);
        continue;
      }
      if (action == 1 && !saved.empty()) {
        const size_t keep = rng() % saved.size();
        net.rollback(saved[keep].first);
        model = saved[keep].second;
        saved.resize(keep + 1);
      } else {
        Model next = model;
        const auto x = static_cast<VarId>(rng() % n), y = static_cast<VarId>(rng() % n);
        bool added = false;
        if (action < 6) {
          const bool equal = rng() % 2 == 0;
          if (x != y) next.binaries.push_back({equal, x, y});
          if (x == y && !equal) next.domains[x].assign(k, false);
          added = equal ? net.add_equal(x, y) : net.add_different(x, y);
        } else {
          Values set;
          for (SymbolId v = 0; v < k; ++v)
            if (rng() % 2 == 0) set.push_back(v);
          const bool keep_set = action < 8;
          for (SymbolId v = 0; v < k; ++v) {
            const bool listed = std::find(set.begin(), set.end(), v) != set.end();
            if (listed != keep_set) next.domains[x][v] = false;
          }
          added = keep_set ? net.restrict_to(x, set) : net.exclude(x, set);
        }
        const bool expected = next.fixpoint();
        ASSERT_EQ(added, expected);
        if (added) model = next;
      }
      for (VarId x = 0; x < n; ++x) ASSERT_EQ(domain_of(net, x), model.domains[x]) << "var " << x;
      // Soundness against enumeration: no solution value is ever pruned.
      const auto solutions = model.supported();
      for (VarId x = 0; x < n && !solutions.empty(); ++x)
        for (size_t v = 0; v < k; ++v)
          if (solutions[x][v]) {
            ASSERT_TRUE(net.contains(x, static_cast<SymbolId>(v)));
          }
      // When every domain is a singleton, the assignment is a solution.
      bool all_fixed = true;
      for (VarId x = 0; x < n; ++x) all_fixed = all_fixed && net.value(x).has_value();
      if (all_fixed) {
        ASSERT_FALSE(solutions.empty());
      }
    }
  }
}

}  // namespace
}  // namespace sc::chimp
