// Hand-checked STN cases: bounds, refusal of inconsistent additions, rollback, distances.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "chimp/temporal/stn.hpp"
#include "chimp/temporal/stn_checker.hpp"

namespace sc::chimp {
namespace {

TEST(Stn, NewPointsSpanTheHorizon) {
  Stn stn(100);
  const PointId p = stn.add_point();
  EXPECT_EQ(stn.earliest(kOrigin), 0);
  EXPECT_EQ(stn.latest(kOrigin), 0);
  EXPECT_EQ(stn.earliest(p), 0);
  EXPECT_EQ(stn.latest(p), 100);
}

TEST(Stn, ChainPropagatesBothBounds) {
  Stn stn(100);
  const PointId a = stn.add_point(), b = stn.add_point(), c = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({a, b, 10, 20}));
  ASSERT_TRUE(stn.add_constraint({b, c, 5, kInf}));
  EXPECT_EQ(stn.earliest(b), 10);
  EXPECT_EQ(stn.earliest(c), 15);
  EXPECT_EQ(stn.latest(c), 100);
  EXPECT_EQ(stn.latest(b), 95);
  EXPECT_EQ(stn.latest(a), 85);
  ASSERT_TRUE(stn.add_constraint({kOrigin, c, 0, 40}));  // deadline on c
  EXPECT_EQ(stn.latest(b), 35);
  EXPECT_EQ(stn.latest(a), 25);
  EXPECT_EQ(stn.max_distance(a, c), 40);  // c - a <= latest(c) - earliest(a)
  EXPECT_EQ(stn.max_distance(c, a), -15);  // a - c <= -(10 + 5)
}

TEST(Stn, NegativeCycleIsRefusedAndLeavesNetworkUnchanged) {
  Stn stn(1000);
  const PointId a = stn.add_point(), b = stn.add_point(), c = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({a, b, 1, 5}));
  ASSERT_TRUE(stn.add_constraint({b, c, 1, 5}));
  const std::vector<Time> before{stn.earliest(a), stn.latest(a), stn.earliest(c), stn.latest(c)};
  // c - a >= 2 is implied; demanding c - a <= 1 closes a negative cycle.
  EXPECT_FALSE(stn.add_constraint({a, c, -kInf, 1}));
  EXPECT_EQ((std::vector<Time>{stn.earliest(a), stn.latest(a), stn.earliest(c), stn.latest(c)}),
            before);
  EXPECT_EQ(stn.constraints().size(), 2u);
  EXPECT_EQ(stn.stats().failures, 1u);
  EXPECT_TRUE(stn.add_constraint({a, c, -kInf, 2}));
}

TEST(Stn, BoundsBeyondTheHorizon) {
  Stn stn(50);
  const PointId a = stn.add_point(), b = stn.add_point();
  EXPECT_FALSE(stn.add_constraint({a, b, 51, kInf}));  // gap longer than the horizon
  EXPECT_FALSE(stn.add_constraint({a, b, -kInf, -51}));
  EXPECT_FALSE(stn.add_constraint({a, b, 5, 4}));       // empty bound
  EXPECT_FALSE(stn.add_constraint({a, a, 1, 2}));       // a - a = 0
  EXPECT_TRUE(stn.add_constraint({a, a, -1, 2}));
  EXPECT_TRUE(stn.add_constraint({a, b, 50, 500}));
  EXPECT_EQ(stn.latest(a), 0);
  EXPECT_EQ(stn.earliest(b), 50);
}

TEST(Stn, RollbackRemovesConstraintsAndPoints) {
  Stn stn(100);
  const PointId a = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({kOrigin, a, 10, 20}));
  const Stn::Checkpoint cp = stn.checkpoint();
  const PointId b = stn.add_point();
  ASSERT_TRUE(stn.add_constraint({a, b, 30, 30}));
  ASSERT_TRUE(stn.add_constraint({kOrigin, b, 0, 45}));
  EXPECT_EQ(stn.latest(a), 15);
  stn.rollback(cp);
  EXPECT_EQ(stn.point_count(), 2u);
  EXPECT_EQ(stn.earliest(a), 10);
  EXPECT_EQ(stn.latest(a), 20);
  EXPECT_EQ(stn.constraints().size(), 1u);
  // The id of the removed point is handed out again, with fresh bounds.
  EXPECT_EQ(stn.add_point(), b);
  EXPECT_EQ(stn.latest(b), 100);
}

TEST(Stn, AddConstraintsIsAllOrNothing) {
  Stn stn(100);
  const PointId a = stn.add_point(), b = stn.add_point();
  const std::vector<DistanceConstraint> batch{{a, b, 10, 10}, {kOrigin, a, 50, 50},
                                              {kOrigin, b, 0, 55}};
  EXPECT_FALSE(stn.add_constraints(batch));
  EXPECT_TRUE(stn.constraints().empty());
  EXPECT_EQ(stn.latest(a), 100);
  EXPECT_TRUE(stn.add_constraints(std::span(batch).first(2)));
  EXPECT_EQ(stn.earliest(b), 60);
}

TEST(Stn, RejectsBadHorizonAndUnknownPoints) {
  EXPECT_THROW(Stn(-1), std::invalid_argument);
  Stn stn(10);
  EXPECT_THROW(stn.add_constraint({0, 7, 0, 1}), std::out_of_range);
}

TEST(StnChecker, AgreesOnHandExample) {
  const std::vector<DistanceConstraint> cs{{1, 2, 3, 3}, {0, 2, 0, 7}};
  const StnSolution s = solve_from_scratch(10, 3, cs);
  ASSERT_TRUE(s.consistent);
  EXPECT_EQ(s.latest, (std::vector<Time>{0, 4, 7}));
  EXPECT_EQ(s.earliest, (std::vector<Time>{0, 0, 3}));
  const std::vector<DistanceConstraint> bad{{1, 2, 3, 3}, {2, 1, 0, kInf}};
  EXPECT_FALSE(solve_from_scratch(10, 3, bad).consistent);
}

// One addition that moves the bounds of a whole chain runs the poll hook as it goes; a hook
// that throws (a limit) leaves a network that rolls back exactly.
TEST(Stn, PropagationPollsAndRollsBackAfterAPollThrows) {
  constexpr int kPoints = 1500;
  Stn stn(1'000'000);
  std::vector<PointId> chain{stn.add_point()};
  for (int i = 1; i < kPoints; ++i) {
    chain.push_back(stn.add_point());
    ASSERT_TRUE(stn.add_constraint({chain[chain.size() - 2], chain.back(), 1, kInf}));
  }
  auto bounds = [&] {
    std::vector<Time> out;
    for (PointId p : chain) out.insert(out.end(), {stn.earliest(p), stn.latest(p)});
    return out;
  };
  const std::vector<Time> before = bounds();
  const Stn::Checkpoint cp = stn.checkpoint();
  int polls = 0;
  stn.set_poll([&] {
    if (++polls == 2) throw std::runtime_error("limit");
  });
  // A deadline on the last point lowers the latest bound of every point of the chain.
  EXPECT_THROW(stn.add_constraint({kOrigin, chain.back(), 0, 500'000}), std::runtime_error);
  EXPECT_EQ(polls, 2);
  EXPECT_NE(bounds(), before);  // interrupted halfway
  stn.rollback(cp);
  EXPECT_EQ(bounds(), before);
  stn.set_poll(nullptr);
  ASSERT_TRUE(stn.add_constraint({kOrigin, chain.back(), 0, 500'000}));
  EXPECT_EQ(stn.latest(chain.front()), 500'000 - (kPoints - 1));
  EXPECT_EQ(stn.latest(chain[kPoints / 2]), 500'000 - (kPoints - 1 - kPoints / 2));
  // The scratch buffers were left clean: queries and further additions work.
  EXPECT_EQ(stn.max_distance(chain.back(), chain.front()), -(kPoints - 1));
  EXPECT_TRUE(stn.add_constraint({chain.front(), chain.back(), kPoints - 1, kPoints - 1}));
  EXPECT_EQ(stn.earliest(chain.back()), kPoints - 1);
}

}  // namespace
}  // namespace sc::chimp
