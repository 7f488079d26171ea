#include "chimp/temporal/stn_checker.hpp"

#include <algorithm>
#include <optional>

namespace sc::chimp {
namespace {

struct WeightedEdge {
  PointId from;
  PointId to;
  Time weight;
};

// Shortest distances from `source` over `edges`; nullopt when a value leaves [floor, ...),
// which in a network bounded by [0, H] can only happen through a negative cycle.
std::optional<std::vector<Time>> bellman_ford(size_t n, PointId source,
                                              const std::vector<WeightedEdge>& edges,
                                              Time floor) {
  std::vector<Time> dist(n, kInf);
  dist[source] = 0;
  for (size_t round = 0; round <= n; ++round) {
    bool changed = false;
    for (const WeightedEdge& e : edges) {
      if (dist[e.from] == kInf) continue;
      const Time candidate = dist[e.from] + e.weight;
      if (candidate < dist[e.to]) {
        if (candidate < floor || round == n) return std::nullopt;
        dist[e.to] = candidate;
        changed = true;
      }
    }
    if (!changed) return dist;
  }
  return std::nullopt;
}

}  // namespace

StnSolution solve_from_scratch(Time horizon, size_t point_count,
                               std::span<const DistanceConstraint> constraints) {
  // Weights beyond +-(H+1) act exactly like +-(H+1): larger ones are never on a shortest
  // path, smaller ones are unsatisfiable either way. Clamping keeps every sum in range.
  const auto clamp = [&](Time w) { return std::clamp(w, -(horizon + 1), horizon + 1); };
  std::vector<WeightedEdge> forward;
  for (PointId p = 1; p < point_count; ++p) {
    forward.push_back({kOrigin, p, horizon});
    forward.push_back({p, kOrigin, 0});
  }
  for (const DistanceConstraint& c : constraints) {
    if (c.hi != kInf) forward.push_back({c.from, c.to, clamp(c.hi)});
    if (c.lo != -kInf) forward.push_back({c.to, c.from, clamp(-c.lo)});
    if (c.lo == kInf || c.hi == -kInf) return {};
  }
  std::vector<WeightedEdge> backward;
  backward.reserve(forward.size());
  for (const WeightedEdge& e : forward) backward.push_back({e.to, e.from, e.weight});

  // In a consistent network 0 <= earliest <= latest <= H, i.e. d(origin, p) >= 0 and
  // d(p, origin) >= -H; a path shorter than that proves inconsistency.
  auto from_origin = bellman_ford(point_count, kOrigin, forward, 0);
  if (!from_origin) return {};
  auto to_origin = bellman_ford(point_count, kOrigin, backward, -horizon);
  if (!to_origin) return {};
  StnSolution solution;
  solution.consistent = true;
  solution.latest = std::move(*from_origin);
  solution.earliest.reserve(point_count);
  for (const Time d : *to_origin) solution.earliest.push_back(-d);
  return solution;
}

}  // namespace sc::chimp
