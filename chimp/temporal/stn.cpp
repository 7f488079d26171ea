#include "chimp/temporal/stn.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>
#include <utility>

namespace sc::chimp {

Stn::Stn(Time horizon) : horizon_(horizon) {
  if (horizon < 0 || horizon > kMaxHorizon) {
    throw std::invalid_argument("STN horizon must lie in [0, 2^60]");
  }
  add_point();
  dist_[kFromOrigin][kOrigin] = 0;
}

PointId Stn::add_point() {
  const auto id = static_cast<PointId>(point_count());
  dist_[kFromOrigin].push_back(horizon_);
  dist_[kToOrigin].push_back(0);
  adjacency_[kFromOrigin].emplace_back();
  adjacency_[kToOrigin].emplace_back();
  settled_.push_back(0);
  return id;
}

bool Stn::add_constraint(const DistanceConstraint& c) {
  if (c.from >= point_count() || c.to >= point_count()) {
    throw std::out_of_range("STN constraint names a point that does not exist");
  }
  // Every point lies in [0, H], so |t_to - t_from| <= H: bounds beyond +-H are either
  // redundant (no edge) or unsatisfiable (refused before anything changes). Against the
  // origin, t_p >= 0 is implied too: no edge for it either.
  bool ok = c.lo <= c.hi && c.lo <= horizon_ && c.hi >= -horizon_ &&
            (c.from != c.to || (c.lo <= 0 && c.hi >= 0));
  const bool upper_implied = c.from == c.to || c.hi >= horizon_ || (c.to == kOrigin && c.hi >= 0);
  const bool lower_implied =
      c.from == c.to || c.lo <= -horizon_ || (c.from == kOrigin && c.lo <= 0);
  const Checkpoint before = checkpoint();
  if (ok) {
    constraints_.push_back(c);
    if (!upper_implied) ok = insert_edge(c.from, c.to, c.hi);
    if (ok && !lower_implied) ok = insert_edge(c.to, c.from, -c.lo);
  }
  if (ok) {
    ++stats_.constraints_added;
  } else {
    rollback(before);
    ++stats_.failures;
  }
  return ok;
}

bool Stn::add_constraints(std::span<const DistanceConstraint> constraints) {
  const Checkpoint before = checkpoint();
  for (const DistanceConstraint& c : constraints) {
    if (!add_constraint(c)) {
      rollback(before);
      return false;
    }
  }
  return true;
}

bool Stn::insert_edge(PointId from, PointId to, Time weight) {
  adjacency_[kFromOrigin][from].push_back({to, weight});
  adjacency_[kToOrigin][to].push_back({from, weight});
  edges_.push_back({from, to});
  return propagate(kFromOrigin, from, to, weight) && propagate(kToOrigin, to, from, weight);
}

// Dijkstra from the head v of the new edge u -> v. Before the edge, `dist` is a fixpoint, so
// every old edge has a reduced cost dist[x] + w - dist[y] >= 0 and the amount by which a
// point's distance drops can be settled in increasing order, each point exactly once.
// Without a negative cycle no shortest path to u uses the new edge (it leaves u), so reaching
// u proves a cycle; so does a point whose two bounds cross (earliest > latest).
bool Stn::propagate(Side side, PointId u, PointId v, Time w) {
  std::vector<Time>& dist = dist_[side];
  const std::vector<Time>& opposite = dist_[1 - side];
  const Time first = dist[u] + w;
  if (first >= dist[v]) return true;
  ++stats_.propagations;
  const auto later = std::greater<>{};
  heap_.push_back({first - dist[v], v});
  // The scratch is left clean also when the poll throws.
  struct Cleanup {
    Stn& stn;
    ~Cleanup() {
      stn.heap_.clear();
      for (const PointId p : stn.touched_) stn.settled_[p] = 0;
      stn.touched_.clear();
    }
  } cleanup{*this};
  bool ok = true;
  while (ok && !heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [drop, x] = heap_.back();
    heap_.pop_back();
    if (settled_[x]) continue;
    ticker_.tick();
    settled_[x] = 1;
    touched_.push_back(x);
    const Time value = dist[x] + drop;
    ok = x != u && value + opposite[x] >= 0;
    if (!ok) break;
    set_distance(side, x, value);
    for (const Edge& e : adjacency_[side][x]) {
      const Time candidate = value + e.weight;
      if (settled_[e.other] || candidate >= dist[e.other]) continue;
      heap_.push_back({candidate - dist[e.other], e.other});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  return ok;
}

void Stn::set_distance(Side side, PointId point, Time value) {
  trail_.push_back({point * 2u + side, dist_[side][point]});
  dist_[side][point] = value;
  ++stats_.bound_updates;
}

Stn::Checkpoint Stn::checkpoint() const {
  return {trail_.size(), edges_.size(), constraints_.size(), point_count()};
}

void Stn::rollback(const Checkpoint& cp) {
  if (cp.trail > trail_.size() || cp.edges > edges_.size() ||
      cp.constraints > constraints_.size() || cp.points > point_count() || cp.points == 0) {
    throw std::logic_error("STN rollback to a checkpoint that is not in the current history");
  }
  ++stats_.rollbacks;
  while (trail_.size() > cp.trail) {
    const TrailEntry& t = trail_.back();
    dist_[t.point_and_side & 1u][t.point_and_side / 2u] = t.old_value;
    trail_.pop_back();
  }
  // Edges were appended in global order, so each is the last one of its two lists.
  while (edges_.size() > cp.edges) {
    const EdgeRecord& e = edges_.back();
    adjacency_[kFromOrigin][e.from].pop_back();
    adjacency_[kToOrigin][e.to].pop_back();
    edges_.pop_back();
  }
  constraints_.resize(cp.constraints);
  for (int side = 0; side < 2; ++side) {
    dist_[side].resize(cp.points);
    adjacency_[side].resize(cp.points);
  }
  settled_.resize(cp.points);
}

// Dijkstra from `a` over the explicit edges with reduced costs w + latest[x] - latest[y] >= 0
// (latest is a feasible potential because propagation reached a fixpoint). Calls
// settle(x, reduced distance) in settling order, i.e. by increasing reduced distance; the real
// distance is reduced - latest[a] + latest[x]. Stops early when settle returns false. Paths
// through the origin's implicit edges (p -> origin weight 0, origin -> p weight H) are left
// to the callers, which know them as latest[b] - earliest[a].
template <class Settle>
void Stn::explore_from(PointId a, Settle settle) const {
  const std::vector<Time>& latest = dist_[kFromOrigin];
  if (query_reduced_.size() < point_count()) query_reduced_.resize(point_count(), kInf);
  const auto later = std::greater<>{};
  query_reduced_[a] = 0;
  query_touched_.push_back(a);
  query_heap_.push_back({0, a});
  struct Cleanup {
    const Stn& stn;
    ~Cleanup() {
      for (const PointId p : stn.query_touched_) stn.query_reduced_[p] = kInf;
      stn.query_touched_.clear();
      stn.query_heap_.clear();
    }
  } cleanup{*this};
  while (!query_heap_.empty()) {
    std::pop_heap(query_heap_.begin(), query_heap_.end(), later);
    const auto [d, x] = query_heap_.back();
    query_heap_.pop_back();
    if (d != query_reduced_[x]) continue;
    ticker_.tick();
    if (!settle(x, d)) break;
    for (const Edge& e : adjacency_[kFromOrigin][x]) {
      const Time next = d + e.weight + latest[x] - latest[e.other];
      if (next >= query_reduced_[e.other]) continue;
      if (query_reduced_[e.other] == kInf) query_touched_.push_back(e.other);
      query_reduced_[e.other] = next;
      query_heap_.push_back({next, e.other});
      std::push_heap(query_heap_.begin(), query_heap_.end(), later);
    }
  }
}

Time Stn::max_distance(PointId a, PointId b) const {
  if (a >= point_count() || b >= point_count()) {
    throw std::out_of_range("STN distance query names a point that does not exist");
  }
  if (a == b) return 0;
  Time best = latest(b) - earliest(a);
  // For the target alone reduced and real distance differ by a constant, so the search stops
  // once b is settled or the reduced distances pass that of best.
  const Time cutoff = best + latest(a) - latest(b);
  explore_from(a, [&](PointId x, Time reduced) {
    if (reduced >= cutoff) return false;
    if (x != b) return true;
    best = reduced - latest(a) + latest(b);
    return false;
  });
  return best;
}

std::vector<Time> Stn::max_distances_from(PointId a) const {
  if (a >= point_count()) throw std::out_of_range("STN distance query names a point that does not exist");
  std::vector<Time> result(point_count());
  for (PointId b = 0; b < point_count(); ++b) result[b] = latest(b) - earliest(a);
  result[a] = 0;
  explore_from(a, [&](PointId x, Time reduced) {
    result[x] = std::min(result[x], reduced - latest(a) + latest(x));
    return true;
  });
  return result;
}

}  // namespace sc::chimp
