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
    // The explanation is looked for in the network just before the refused edge (which holds
    // the constraint's other edge when that one went in first).
    auto edge = [&](PointId from, PointId to, Time weight) {
      const Checkpoint mid = checkpoint();
      if (insert_edge(from, to, weight)) return true;
      if (explain_) {
        rollback(mid);
        explain_refusal(from, to, weight);
      }
      return false;
    };
    if (!upper_implied) ok = edge(c.from, c.to, c.hi);
    if (ok && !lower_implied) ok = edge(c.to, c.from, -c.lo);
  } else if (explain_) {
    conflict_.assign(1, static_cast<uint32_t>(constraints_.size()));  // inconsistent alone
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

bool Stn::bounded_above_by_origin_only(PointId p) const {
  const std::vector<Edge>& in = adjacency_[kToOrigin][p];
  return std::all_of(in.begin(), in.end(), [](const Edge& e) { return e.other == kOrigin; });
}

bool Stn::insert_edge(PointId from, PointId to, Time weight) {
  const auto constraint = static_cast<uint32_t>(constraints_.size() - 1);
  adjacency_[kFromOrigin][from].push_back({to, weight, constraint});
  adjacency_[kToOrigin][to].push_back({from, weight, constraint});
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

// The refused edge u -> v (weight w) closes a negative cycle with a shortest path v ~> u of
// the network before it. That path either avoids the origin's implied edges (a Dijkstra run
// over reduced costs, which are >= 0 at the fixpoint, finds the shortest) or runs v ~> origin ~> u,
// whose two legs have the lengths of v's and u's bounds (bound_path walks them).
void Stn::explain_refusal(PointId u, PointId v, Time w) {
  conflict_.assign(1, static_cast<uint32_t>(constraints_.size() - 1));
  const std::vector<Time>& latest = dist_[kFromOrigin];
  const std::vector<Time>& to_origin = dist_[kToOrigin];
  // When the bounds close the cycle through the origin, that cycle is named (its legs stop as
  // soon as an implied bound suffices, usually a short chain) and no search is run: a search
  // for an explicit path would cross much of a large network at every refusal. Otherwise the
  // shortest explicit path: any shorter than -w, in reduced length.
  const bool through_origin = latest[u] + to_origin[v] + w < 0;
  const Time cutoff = -w + latest[v] - latest[u];
  // Scratch kept between refusals (a search refuses thousands of values); only the touched
  // entries are reset.
  std::vector<Time>& reduced = explain_reduced_;
  std::vector<std::pair<PointId, uint32_t>>& pred = explain_pred_;
  if (reduced.size() < point_count()) {
    reduced.resize(point_count(), kInf);
    pred.resize(point_count());
  }
  std::vector<PointId>& touched = explain_touched_;
  struct Reset {
    std::vector<Time>& reduced;
    std::vector<PointId>& touched;
    ~Reset() {
      for (const PointId p : touched) reduced[p] = kInf;
      touched.clear();
    }
  } reset{reduced, touched};
  std::vector<std::pair<Time, PointId>> heap{{0, v}};
  const auto later = std::greater<>{};
  reduced[v] = 0;
  touched.push_back(v);
  std::vector<uint32_t> direct;
  bool found_direct = false;
  while (!through_origin && !heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [d, x] = heap.back();
    heap.pop_back();
    if (d != reduced[x]) continue;
    if (d >= cutoff) break;
    if (x == u) {
      for (PointId y = u; y != v; y = pred[y].first) direct.push_back(pred[y].second);
      found_direct = true;
      break;
    }
    ticker_.tick();
    for (const Edge& e : adjacency_[kFromOrigin][x]) {
      const Time next = d + e.weight + latest[x] - latest[e.other];
      if (next >= reduced[e.other]) continue;
      if (reduced[e.other] == kInf) touched.push_back(e.other);
      reduced[e.other] = next;
      pred[e.other] = {x, e.constraint};
      heap.push_back({next, e.other});
      std::push_heap(heap.begin(), heap.end(), later);
    }
  }
  // Through the origin, when that closes the cycle too. Each leg may stop early at a point y whose implied edge (t_y >= 0 on
  // v's leg, t_y <= H on u's) already closes the cycle: a shorter explanation, often minimal.
  // Leg lengths: v ~> y ~> origin is to_origin[v] - to_origin[y] + 0, origin ~> y ~> u is
  // (y == origin ? 0 : H) + latest[u] - latest[y].
  std::vector<uint32_t> through;
  if (!through_origin) {
    if (found_direct) {
      conflict_.insert(conflict_.end(), direct.begin(), direct.end());
    } else {  // cannot happen at a fixpoint; naming everything keeps the answer true
      for (uint32_t i = 0; i + 1 < constraints_.size(); ++i) conflict_.push_back(i);
    }
    std::sort(conflict_.begin(), conflict_.end());
    conflict_.erase(std::unique(conflict_.begin(), conflict_.end()), conflict_.end());
    return;
  }
  const std::vector<std::pair<PointId, uint32_t>> v_leg = bound_path(v, kToOrigin);
  const std::vector<std::pair<PointId, uint32_t>> u_leg = bound_path(u, kFromOrigin);
  Time v_length = to_origin[v];
  size_t v_cut = v_leg.size();
  for (size_t i = 0; i <= v_leg.size(); ++i) {
    const PointId y = i == 0 ? v : v_leg[i - 1].first;
    if (to_origin[v] - to_origin[y] + latest[u] + w < 0) {
      v_length = to_origin[v] - to_origin[y];
      v_cut = i;
      break;
    }
  }
  size_t u_cut = u_leg.size();
  for (size_t i = 0; i <= u_leg.size(); ++i) {
    const PointId y = i == 0 ? u : u_leg[i - 1].first;
    if (v_length + (y == kOrigin ? 0 : horizon_) + latest[u] - latest[y] + w < 0) {
      u_cut = i;
      break;
    }
  }
  for (size_t i = 0; i < v_cut; ++i) through.push_back(v_leg[i].second);
  for (size_t i = 0; i < u_cut; ++i) through.push_back(u_leg[i].second);
  std::sort(through.begin(), through.end());
  through.erase(std::unique(through.begin(), through.end()), through.end());
  conflict_.insert(conflict_.end(), through.begin(), through.end());
  std::sort(conflict_.begin(), conflict_.end());
  conflict_.erase(std::unique(conflict_.begin(), conflict_.end()), conflict_.end());
  conflict_.erase(std::unique(conflict_.begin(), conflict_.end()), conflict_.end());
}

// From p over tight edges (dist[y] + weight == dist[x], y before x on `side`) to the origin or
// to a point whose bound is the implied one (latest H, earliest 0): at the fixpoint every
// bound is realised by such a path. Breadth-first, since tight edges may form zero cycles.
// Returns the steps from p outwards: (next point, constraint of the edge to it).
std::vector<std::pair<PointId, uint32_t>> Stn::bound_path(PointId p, Side side) const {
  const std::vector<Time>& dist = dist_[side];
  const Time implied = side == kToOrigin ? 0 : horizon_;
  std::vector<std::pair<PointId, uint32_t>>& pred = explain_bound_pred_;  // read only where set
  std::vector<uint8_t>& seen = explain_seen_;
  if (seen.size() < point_count()) {
    seen.resize(point_count(), 0);
    pred.resize(point_count());
  }
  std::vector<PointId> queue{p};
  struct Reset {
    std::vector<uint8_t>& seen;
    std::vector<PointId>& queue;
    ~Reset() {
      for (const PointId x : queue) seen[x] = 0;
    }
  } reset{seen, queue};
  seen[p] = 1;
  std::vector<std::pair<PointId, uint32_t>> steps;
  for (size_t head = 0; head < queue.size(); ++head) {
    const PointId x = queue[head];
    if (x == kOrigin || dist[x] == implied) {
      for (PointId y = x; y != p; y = pred[y].first) steps.push_back({y, pred[y].second});
      std::reverse(steps.begin(), steps.end());
      return steps;
    }
    ticker_.tick();
    // The edges into x on this side are the other side's lists of x.
    for (const Edge& e : adjacency_[1 - side][x]) {
      if (seen[e.other] || dist[e.other] + e.weight != dist[x]) continue;
      seen[e.other] = 1;
      pred[e.other] = {x, e.constraint};
      queue.push_back(e.other);
    }
  }
  return steps;  // unreachable at a fixpoint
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

bool Stn::distance_at_most(PointId a, PointId b, Time bound) const {
  if (a >= point_count() || b >= point_count()) {
    throw std::out_of_range("STN distance query names a point that does not exist");
  }
  if (a == b) return bound >= 0;
  if (latest(b) - earliest(a) <= bound) return true;
  // Reduced distances are settled in increasing order; b's real distance is at most `bound`
  // exactly when its reduced one is at most this cutoff.
  const Time cutoff = bound + latest(a) - latest(b);
  bool found = false;
  explore_from(a, [&](PointId x, Time reduced) {
    if (reduced > cutoff) return false;
    if (x != b) return true;
    found = true;
    return false;
  });
  return found;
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
