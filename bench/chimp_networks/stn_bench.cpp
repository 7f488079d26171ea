// Incremental STN (add one constraint, propagate, roll back) against recomputing the bounds
// from scratch with Bellman-Ford, on plan-shaped networks of 1000-5000 points.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "chimp/temporal/allen.hpp"
#include "chimp/temporal/stn.hpp"
#include "chimp/temporal/stn_checker.hpp"

namespace sc::chimp {
namespace {

constexpr Time kHorizon = 3'600'000;

// Intervals with durations, a release each, and precedences to a few later intervals: the
// shape of a CHIMP plan (actions ordered by causal and scheduling constraints).
struct PlanNetwork {
  Stn stn{kHorizon};
  std::vector<Interval> intervals;

  explicit PlanNetwork(size_t points) {
    std::mt19937 rng(42);
    while (stn.point_count() + 2 <= points) {
      const Interval iv = add_interval(stn);
      post(stn, make_relation(Relation::Duration, std::vector<Bounds>{{static_cast<Time>(100 + rng() % 900), kInf}}), iv);
      post(stn, make_relation(Relation::Release, std::vector<Bounds>{{0, kInf}}), iv);
      intervals.push_back(iv);
    }
    for (size_t i = 0; i + 1 < intervals.size(); ++i) {
      for (int k = 0; k < 2; ++k) {
        const size_t j = i + 1 + rng() % std::min<size_t>(20, intervals.size() - i - 1);
        post(stn, make_relation(Relation::BeforeOrMeets, {}), intervals[i], intervals[j]);
      }
    }
  }

  // The kind of constraint a meta-value posts: order two activities.
  std::vector<DistanceConstraint> random_precedences(size_t count) const {
    std::mt19937 rng(7);
    std::vector<DistanceConstraint> result;
    for (size_t n = 0; n < count; ++n) {
      const Interval a = intervals[rng() % intervals.size()];
      const Interval b = intervals[rng() % intervals.size()];
      result.push_back({a.end, b.start, 0, kInf});
    }
    return result;
  }
};

void BM_IncrementalAddRollback(benchmark::State& state) {
  PlanNetwork net(static_cast<size_t>(state.range(0)));
  const auto candidates = net.random_precedences(1024);
  size_t next = 0, accepted = 0;
  for (auto _ : state) {
    const Stn::Checkpoint cp = net.stn.checkpoint();
    accepted += net.stn.add_constraint(candidates[next++ % candidates.size()]) ? 1 : 0;
    net.stn.rollback(cp);
  }
  state.counters["accepted"] = benchmark::Counter(static_cast<double>(accepted) /
                                                  static_cast<double>(state.iterations()));
  state.counters["updates/op"] =
      benchmark::Counter(static_cast<double>(net.stn.stats().bound_updates),
                         benchmark::Counter::kAvgIterations);
}

void BM_FromScratchRecompute(benchmark::State& state) {
  PlanNetwork net(static_cast<size_t>(state.range(0)));
  const auto candidates = net.random_precedences(1024);
  std::vector<DistanceConstraint> all(net.stn.constraints().begin(), net.stn.constraints().end());
  all.emplace_back();
  size_t next = 0;
  for (auto _ : state) {
    all.back() = candidates[next++ % candidates.size()];
    benchmark::DoNotOptimize(solve_from_scratch(kHorizon, net.stn.point_count(), all));
  }
}

// A search branch: post 20 orderings one after another (as successive meta-values would),
// then backtrack to the root in one rollback.
void BM_BranchOf20ThenBacktrack(benchmark::State& state) {
  PlanNetwork net(static_cast<size_t>(state.range(0)));
  const auto candidates = net.random_precedences(1020);
  size_t next = 0;
  for (auto _ : state) {
    const Stn::Checkpoint root = net.stn.checkpoint();
    for (int depth = 0; depth < 20; ++depth) {
      benchmark::DoNotOptimize(net.stn.add_constraint(candidates[next++ % candidates.size()]));
    }
    net.stn.rollback(root);
  }
}

BENCHMARK(BM_BranchOf20ThenBacktrack)->Arg(1000)->Arg(5000);
BENCHMARK(BM_IncrementalAddRollback)->Arg(1000)->Arg(2000)->Arg(5000);
BENCHMARK(BM_FromScratchRecompute)->Arg(1000)->Arg(2000)->Arg(5000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sc::chimp
