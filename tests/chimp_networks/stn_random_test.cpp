// The incremental STN against from-scratch Bellman-Ford (and Floyd-Warshall for pairwise
// distances) on thousands of random networks with random checkpoints and rollbacks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "chimp/temporal/stn.hpp"
#include "chimp/temporal/stn_checker.hpp"

namespace sc::chimp {
namespace {

struct Snapshot {
  std::vector<Time> earliest;
  std::vector<Time> latest;
  std::vector<DistanceConstraint> constraints;
  friend bool operator==(const Snapshot&, const Snapshot&) = default;
};

Snapshot snapshot(const Stn& stn) {
  Snapshot s;
  for (PointId p = 0; p < stn.point_count(); ++p) {
    s.earliest.push_back(stn.earliest(p));
    s.latest.push_back(stn.latest(p));
  }
  s.constraints.assign(stn.constraints().begin(), stn.constraints().end());
  return s;
}

// All-pairs max distances of a consistent network, implicit 0 <= t <= H included.
std::vector<std::vector<Time>> floyd_warshall(const Stn& stn) {
  const size_t n = stn.point_count();
  const Time h = stn.horizon();
  std::vector<std::vector<Time>> d(n, std::vector<Time>(n, kInf));
  const auto relax = [&](size_t i, size_t j, Time w) { d[i][j] = std::min(d[i][j], w); };
  for (size_t i = 0; i < n; ++i) {
    relax(i, i, 0);
    relax(0, i, h);
    relax(i, 0, 0);
  }
  for (const DistanceConstraint& c : stn.constraints()) {
    if (c.hi != kInf) relax(c.from, c.to, std::min(c.hi, h + 1));
    if (c.lo != -kInf) relax(c.to, c.from, std::min(-c.lo, h + 1));
  }
  for (size_t k = 0; k < n; ++k)
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j)
        if (d[i][k] != kInf && d[k][j] != kInf) relax(i, j, d[i][k] + d[k][j]);
  return d;
}

class RandomStn {
 public:
  explicit RandomStn(unsigned seed) : rng_(seed) {}

  void run() {
    const Time horizon = pick(0, 40);
    Stn stn(horizon);
    const int initial_points = static_cast<int>(pick(1, 8));
    for (int i = 0; i < initial_points; ++i) stn.add_point();
    std::vector<std::pair<Stn::Checkpoint, Snapshot>> saved;
    const int steps = static_cast<int>(pick(5, 40));
    for (int step = 0; step < steps; ++step) {
      const Time action = pick(0, 99);
      if (action < 8) {
        saved.emplace_back(stn.checkpoint(), snapshot(stn));
      } else if (action < 14 && !saved.empty()) {
        const auto keep = static_cast<size_t>(pick(0, static_cast<Time>(saved.size()) - 1));
        stn.rollback(saved[keep].first);
        ASSERT_EQ(snapshot(stn), saved[keep].second) << "rollback did not restore the state";
        saved.resize(keep + 1);
      } else if (action < 18) {
        stn.add_point();
      } else {
        add_random_constraint(stn);
      }
      if (testing::Test::HasFatalFailure()) return;
    }
    check_distances(stn);
  }

 private:
  Time pick(Time lo, Time hi) { return std::uniform_int_distribution<Time>(lo, hi)(rng_); }

  Time random_bound(Time horizon) {
    const Time r = pick(0, 9);
    if (r == 0) return kInf;
    if (r == 1) return pick(-3 * horizon - 3, 3 * horizon + 3);
    return pick(-horizon / 2 - 2, horizon / 2 + 2);
  }

  void add_random_constraint(Stn& stn) {
    const auto n = static_cast<Time>(stn.point_count());
    DistanceConstraint c{static_cast<PointId>(pick(0, n - 1)), static_cast<PointId>(pick(0, n - 1)),
                         0, 0};
    c.lo = random_bound(stn.horizon());
    c.hi = random_bound(stn.horizon());
    if (c.lo == kInf) c.lo = -kInf;
    if (pick(0, 3) == 0 && c.lo != -kInf && c.hi != kInf && c.lo > c.hi) std::swap(c.lo, c.hi);
    const Snapshot before = snapshot(stn);
    std::vector<DistanceConstraint> all = before.constraints;
    all.push_back(c);
    const StnSolution expected = solve_from_scratch(stn.horizon(), stn.point_count(), all);
    const bool added = stn.add_constraint(c);
    ASSERT_EQ(added, expected.consistent) << "constraint " << c.from << "->" << c.to << " ["
                                          << c.lo << "," << c.hi << "]";
    if (!added) {
      ASSERT_EQ(snapshot(stn), before) << "refused constraint changed the network";
      return;
    }
    const Snapshot after = snapshot(stn);
    ASSERT_EQ(after.earliest, expected.earliest);
    ASSERT_EQ(after.latest, expected.latest);
  }

  void check_distances(const Stn& stn) {
    const auto d = floyd_warshall(stn);
    for (PointId a = 0; a < stn.point_count(); ++a) {
      for (PointId b = 0; b < stn.point_count(); ++b) {
        ASSERT_EQ(stn.max_distance(a, b), d[a][b]) << a << " -> " << b;
      }
      ASSERT_EQ(stn.max_distances_from(a), d[a]) << "from " << a;
    }
  }

  std::mt19937 rng_;
};

TEST(StnRandom, IncrementalMatchesFromScratch) {
  for (unsigned seed = 1; seed <= 4000; ++seed) {
    SCOPED_TRACE(seed);
    RandomStn(seed).run();
    if (HasFatalFailure()) return;
  }
}

// Larger, denser networks exercise long propagation chains and deep rollbacks.
TEST(StnRandom, LargerNetworks) {
  std::mt19937 rng(99);
  for (int round = 0; round < 40; ++round) {
    const Time h = 1000;
    Stn stn(h);
    for (int i = 0; i < 60; ++i) stn.add_point();
    std::vector<Stn::Checkpoint> stack;
    std::vector<Snapshot> snaps;
    for (int step = 0; step < 400; ++step) {
      if (step % 50 == 0) {
        stack.push_back(stn.checkpoint());
        snaps.push_back(snapshot(stn));
      }
      const auto a = static_cast<PointId>(rng() % 61), b = static_cast<PointId>(rng() % 61);
      const Time lo = static_cast<Time>(rng() % 60) - 20;
      const Time hi = lo + static_cast<Time>(rng() % 80);
      stn.add_constraint({a, b, lo, hi});
      const StnSolution s = solve_from_scratch(stn);
      ASSERT_TRUE(s.consistent);
      ASSERT_EQ(snapshot(stn).earliest, s.earliest);
      ASSERT_EQ(snapshot(stn).latest, s.latest);
    }
    while (!stack.empty()) {
      stn.rollback(stack.back());
      ASSERT_EQ(snapshot(stn), snaps.back());
      stack.pop_back();
      snaps.pop_back();
    }
  }
}

}  // namespace
}  // namespace sc::chimp
