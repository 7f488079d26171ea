// The STN's explanations of refused additions (Stn::last_conflict), against brute force on
// small hand-made and random networks: the named constraints alone (with the horizon) must
// be inconsistent; on the hand-made ones dropping any one of them must leave a consistent
// set, on the random ones that holds for most (a cycle through the implied bounds is named
// without looking for a shorter explicit one).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "chimp/temporal/stn.hpp"

namespace sc::chimp {
namespace {

// True if the constraints fit together in a fresh network of `points` points.
bool consistent(const std::vector<DistanceConstraint>& constraints, size_t points, Time horizon) {
  Stn stn(horizon);
  while (stn.point_count() < points) stn.add_point();
  for (const DistanceConstraint& c : constraints) {
    if (!stn.add_constraint(c)) return false;
  }
  return true;
}

// The explanation of the refusal of `refused` after `held`, as constraints.
std::vector<DistanceConstraint> explanation(const Stn& stn, const std::vector<DistanceConstraint>& held,
                                            const DistanceConstraint& refused) {
  std::vector<DistanceConstraint> out;
  for (uint32_t i : stn.last_conflict()) out.push_back(i < held.size() ? held[i] : refused);
  return out;
}

// True if dropping any one constraint of `set` leaves a consistent set.
bool minimal(const std::vector<DistanceConstraint>& set, size_t points, Time horizon) {
  for (size_t drop = 0; drop < set.size(); ++drop) {
    std::vector<DistanceConstraint> rest = set;
    rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(drop));
    if (!consistent(rest, points, horizon)) return false;
  }
  return true;
}

void expect_minimal_inconsistent(const std::vector<DistanceConstraint>& set, size_t points, Time horizon) {
  EXPECT_FALSE(consistent(set, points, horizon));
  EXPECT_TRUE(minimal(set, points, horizon));
}

TEST(StnExplanation, NamesTheCycleAndNotTheRest) {
  // a -> b -> c by at least 10 each, c - a <= 15: refused; the a-d and d-b constraints are
  // consistent with everything and must not be named.
  Stn stn(1000);
  stn.set_explain(true);
  PointId a = stn.add_point(), b = stn.add_point(), c = stn.add_point(), d = stn.add_point();
  std::vector<DistanceConstraint> held{{a, b, 10, kInf}, {a, d, 0, 50}, {b, c, 10, kInf}, {d, b, -5, 5}};
  for (const auto& k : held) ASSERT_TRUE(stn.add_constraint(k));
  DistanceConstraint refused{a, c, 0, 15};
  ASSERT_FALSE(stn.add_constraint(refused));
  EXPECT_EQ(std::vector<uint32_t>(stn.last_conflict().begin(), stn.last_conflict().end()),
            (std::vector<uint32_t>{0, 2, 4}));
  expect_minimal_inconsistent(explanation(stn, held, refused), stn.point_count(), 1000);
}

TEST(StnExplanation, CycleThroughTheImpliedBounds) {
  // t_a >= 600 and t_b >= t_a + 500 pass the horizon 1000: no explicit cycle, the implied
  // t_b <= H closes it; only the two constraints are named.
  Stn stn(1000);
  stn.set_explain(true);
  PointId a = stn.add_point(), b = stn.add_point(), c = stn.add_point();
  std::vector<DistanceConstraint> held{{kOrigin, a, 600, kInf}, {a, c, 0, 10}};
  for (const auto& k : held) ASSERT_TRUE(stn.add_constraint(k));
  DistanceConstraint refused{a, b, 500, kInf};
  ASSERT_FALSE(stn.add_constraint(refused));
  EXPECT_EQ(std::vector<uint32_t>(stn.last_conflict().begin(), stn.last_conflict().end()),
            (std::vector<uint32_t>{0, 2}));
  expect_minimal_inconsistent(explanation(stn, held, refused), stn.point_count(), 1000);
}

TEST(StnExplanation, ConstraintInconsistentAlone) {
  Stn stn(100);
  stn.set_explain(true);
  PointId a = stn.add_point(), b = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({a, b, 0, 10}));
  ASSERT_FALSE(stn.add_constraint({a, b, 20, 10}));  // lo > hi
  EXPECT_EQ(std::vector<uint32_t>(stn.last_conflict().begin(), stn.last_conflict().end()),
            (std::vector<uint32_t>{1}));
}

TEST(StnExplanation, BatchNamesOffsetsOfTheRefusedCall) {
  Stn stn(1000);
  stn.set_explain(true);
  PointId a = stn.add_point(), b = stn.add_point(), c = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({a, b, 10, kInf}));
  std::vector<DistanceConstraint> batch{{b, c, 10, kInf}, {a, c, 0, 5}};
  ASSERT_FALSE(stn.add_constraints(batch));
  EXPECT_EQ(stn.constraints().size(), 1u);  // the batch is gone again
  EXPECT_EQ(std::vector<uint32_t>(stn.last_conflict().begin(), stn.last_conflict().end()),
            (std::vector<uint32_t>{0, 1, 2}));  // 1 and 2: the batch's first and second
}

TEST(StnExplanation, RandomNetworksAgainstBruteForce) {
  std::mt19937 rng(8);
  int refusals = 0;
  int minimal_ones = 0;
  for (int round = 0; round < 400; ++round) {
    const Time horizon = round % 2 == 0 ? 1000 : 60;  // small horizons let the bounds take part  // small horizons let the bounds take part
    Stn stn(horizon);
    stn.set_explain(true);
    const size_t points = 3 + rng() % 4;
    while (stn.point_count() < points) stn.add_point();
    std::vector<DistanceConstraint> held;
    for (int step = 0; step < 12; ++step) {
      auto from = static_cast<PointId>(rng() % points);
      auto to = static_cast<PointId>(rng() % points);
      Time lo = static_cast<Time>(rng() % 61) - 30;
      Time hi = lo + static_cast<Time>(rng() % 40);
      if (rng() % 4 == 0) hi = kInf;
      DistanceConstraint c{from, to, lo, hi};
      if (stn.add_constraint(c)) {
        held.push_back(c);
        continue;
      }
      ++refusals;
      std::vector<DistanceConstraint> why = explanation(stn, held, c);
      ASSERT_FALSE(why.empty());
      EXPECT_EQ(stn.last_conflict().back(), held.size()) << "the refused constraint is named";
      EXPECT_TRUE(consistent(held, points, horizon));
      EXPECT_FALSE(consistent(why, points, horizon));
      if (minimal(why, points, horizon)) ++minimal_ones;
    }
  }
  EXPECT_GT(refusals, 300);
  ::testing::Test::RecordProperty("minimal", minimal_ones);
  std::printf("%d of %d explanations minimal\n", minimal_ones, refusals);
  EXPECT_GE(minimal_ones * 10, refusals * 8);  // measured: 1920 of 2025
}

}  // namespace
}  // namespace sc::chimp
