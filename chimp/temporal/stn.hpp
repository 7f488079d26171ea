#pragma once
// Simple Temporal Network over integer time points (milliseconds), the temporal ground CSP of
// CHIMP.
//
// Model
// - Point 0 (kOrigin) is the origin, fixed at time 0. Every other point lies in [0, H], H being
//   the network's horizon.
// - A distance constraint lo <= t_to - t_from <= hi is stored as up to two weighted edges:
//   from -> to with weight hi and to -> from with weight -lo. kInf / -kInf mean "no bound".
// - Each point keeps its bounds relative to the origin: earliest(p) = -d(p, origin) and
//   latest(p) = d(origin, p), d being shortest-path distance.
//
// Propagation is incremental (in the spirit of Cesta & Oddi, settled Dijkstra-style): a new
// edge u -> v lowers latest bounds forwards from v and raises earliest bounds backwards from
// u. The old bounds are a fixpoint, so every old edge has a non-negative reduced cost and the
// changed bounds can be settled in order of their change, each exactly once; points whose
// bounds do not change are never touched. A negative cycle must run through the new edge, so
// it shows as the latest bound of u (or the earliest bound of v) changing, or as
// earliest > latest; either stops propagation at once.
//
// The network is therefore always consistent: an addition that would make it inconsistent is
// refused (returns false) and the network is left exactly as before the call.
//
// Undo: every bound change is recorded on a trail (point, side, old value); edges and points
// are kept in insertion order. rollback(checkpoint) restores old bounds from the trail and
// truncates edges, constraints and points, in time proportional to what changed since the
// checkpoint. No all-pairs matrix is kept and nothing is ever recomputed from scratch.
//
// Point ids are dense and reused after a rollback that removed them.
//
// Explanations (set_explain): when an addition is refused, last_conflict() names the given
// constraints whose edges form the negative cycle that refused it: the refused constraint and
// the shortest path, in the network as it was just before the refused edge, from the edge's
// head back to its tail (over explicit edges, or through the origin when an implied bound
// [0, H] closes the cycle; those bounds are not constraints and are not named). A simple
// negative cycle has no constraint to spare, so the set is minimal unless the horizon closes
// a second cycle through part of it. Finding it costs one Dijkstra run per refusal, so it is
// off unless asked for (conflict-directed backjumping in chimp/search asks).
//
// Limits: propagation and distance queries tick a Ticker per settled point (set_poll), so a
// search notices its time or memory limit inside one long propagation. A hook that throws
// leaves the bounds half propagated but trailed: rolling back to any checkpoint taken before
// the interrupted call restores the network exactly.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "chimp/model/relation.hpp"
#include "support/limits.hpp"

namespace sc::chimp {

using Time = int64_t;
using PointId = uint32_t;

inline constexpr PointId kOrigin = 0;
// Largest horizon accepted; keeps every sum of a bound and a clamped weight inside int64.
inline constexpr Time kMaxHorizon = Time{1} << 60;

// lo <= t_to - t_from <= hi. lo may be -kInf and hi may be kInf (unbounded).
struct DistanceConstraint {
  PointId from = kOrigin;
  PointId to = kOrigin;
  Time lo = -kInf;
  Time hi = kInf;
  friend bool operator==(const DistanceConstraint&, const DistanceConstraint&) = default;
};

// Counters for --stats. Monotonic: rollback does not decrease them.
struct StnStats {
  uint64_t constraints_added = 0;  // successful add_constraint calls
  uint64_t failures = 0;           // refused additions (inconsistent)
  uint64_t propagations = 0;       // edge insertions that started a propagation
  uint64_t bound_updates = 0;      // individual bound tightenings (trail records written)
  uint64_t rollbacks = 0;          // rollback() calls, including internal ones after failures
};

class Stn {
 public:
  // A position in the history of the network. Only valid for rolling back a network whose
  // state descends from the moment it was taken (rollbacks must nest like a stack).
  struct Checkpoint {
    size_t trail = 0;
    size_t edges = 0;
    size_t constraints = 0;
    size_t points = 0;
  };

  // Creates a network holding only the origin. Throws std::invalid_argument unless
  // 0 <= horizon <= kMaxHorizon.
  explicit Stn(Time horizon);

  [[nodiscard]] Time horizon() const { return horizon_; }
  [[nodiscard]] size_t point_count() const { return dist_[kFromOrigin].size(); }

  // A new point with bounds [0, H].
  PointId add_point();

  // Adds lo <= t_to - t_from <= hi and propagates. Returns false, leaving the network
  // unchanged, if the result would be inconsistent (also when lo > hi). Both points must exist.
  bool add_constraint(const DistanceConstraint& constraint);
  // All or nothing: on failure the constraints added by this call are removed again.
  bool add_constraints(std::span<const DistanceConstraint> constraints);

  // Bounds of a point relative to the origin. earliest(kOrigin) == latest(kOrigin) == 0.
  [[nodiscard]] Time earliest(PointId point) const { return -dist_[kToOrigin][point]; }
  [[nodiscard]] Time latest(PointId point) const { return dist_[kFromOrigin][point]; }

  // The tightest implied upper bound on t_b - t_a (shortest path a -> b), by a Dijkstra run
  // over reduced costs that stops at b: O(E log V) at worst, usually far less. The implied
  // lower bound on t_b - t_a is -max_distance(b, a). Uses internal scratch buffers: not safe
  // to call concurrently on one network.
  [[nodiscard]] Time max_distance(PointId a, PointId b) const;
  // max_distance(a, b) for every point b, with one Dijkstra run (for pairwise loops).
  [[nodiscard]] std::vector<Time> max_distances_from(PointId a) const;
  // max_distance(a, b) <= bound, with a search that stops as soon as distances pass the
  // bound (cheaper than max_distance when the answer is no).
  [[nodiscard]] bool distance_at_most(PointId a, PointId b, Time bound) const;

  // True if no edge enters `p` except from the origin: no constraint bounds t_p from above
  // relative to another point (only its latest time, and lower bounds, constrain it).
  [[nodiscard]] bool bounded_above_by_origin_only(PointId p) const;
  // Always true: inconsistent additions are refused. Kept for readability at call sites.
  [[nodiscard]] static constexpr bool consistent() { return true; }

  [[nodiscard]] Checkpoint checkpoint() const;
  void rollback(const Checkpoint& checkpoint);

  // The constraints as given, in insertion order (for checkers and printing).
  [[nodiscard]] std::span<const DistanceConstraint> constraints() const { return constraints_; }
  [[nodiscard]] const StnStats& stats() const { return stats_; }
  // Explain refused additions from now on (see the header comment).
  void set_explain(bool on) { explain_ = on; }
  // Indices into constraints() of the negative cycle behind the last refused addition,
  // ascending. An index >= the number of constraints held when the refusing call returned
  // names a constraint of that call (rolled back with it): for add_constraint the refused
  // constraint itself, for add_constraints the one at that offset from the call's start.
  // Empty when explanations are off.
  [[nodiscard]] std::span<const uint32_t> last_conflict() const { return conflict_; }
  // Runs `hook` every Ticker::kEvery points settled by propagation or distance queries.
  void set_poll(std::function<void()> hook) { ticker_.set_hook(std::move(hook)); }

 private:
  // Both bounds are shortest-path distances: latest(p) = d(origin, p) over the edges,
  // -earliest(p) = d(p, origin), i.e. d(origin, p) over the reversed edges. One propagation
  // routine serves both sides.
  enum Side : uint8_t { kFromOrigin = 0, kToOrigin = 1 };
  struct Edge {
    PointId other;  // target in the forward lists, source in the reversed ones
    Time weight;
    uint32_t constraint;  // index into constraints_ of the constraint that gave the edge
  };
  struct EdgeRecord {
    PointId from;
    PointId to;
  };
  struct TrailEntry {
    uint32_t point_and_side;  // point * 2 + side
    Time old_value;
  };

  bool insert_edge(PointId from, PointId to, Time weight);
  // After the edge u -> v of weight w was refused (network back to just before it): the
  // constraints of a shortest path v ~> u, into conflict_ (with the refused constraint).
  void explain_refusal(PointId u, PointId v, Time w);
  // A path realising p's bound on `side` over tight edges (stn.cpp).
  [[nodiscard]] std::vector<std::pair<PointId, uint32_t>> bound_path(PointId p, Side side) const;
  // Relaxes `side` from the new edge u -> v (as seen on that side) with weight w.
  bool propagate(Side side, PointId u, PointId v, Time w);
  void set_distance(Side side, PointId point, Time value);
  template <class Settle>
  void explore_from(PointId a, Settle settle) const;

  Time horizon_;
  std::vector<Time> dist_[2];
  std::vector<std::vector<Edge>> adjacency_[2];  // forward lists, reversed lists
  std::vector<EdgeRecord> edges_;
  std::vector<DistanceConstraint> constraints_;
  // The longest structure of a deep search (one entry per bound change): a deque grows by
  // blocks, where a vector's doubling briefly holds the old and the new copy (a 32 MB
  // trail briefly needed 64 MB), past the memory limit between two polls.
  std::deque<TrailEntry> trail_;
  StnStats stats_;
  bool explain_ = false;
  std::vector<uint32_t> conflict_;
  // Explanation scratch (stn.cpp), kept between refusals.
  std::vector<Time> explain_reduced_;
  std::vector<std::pair<PointId, uint32_t>> explain_pred_;
  std::vector<PointId> explain_touched_;
  mutable std::vector<uint8_t> explain_seen_;
  mutable std::vector<std::pair<PointId, uint32_t>> explain_bound_pred_;
  mutable Ticker ticker_;
  // Propagation scratch, kept between calls to avoid reallocation.
  std::vector<std::pair<Time, PointId>> heap_;  // (drop of distance, point), min-heap
  std::vector<PointId> touched_;
  std::vector<uint8_t> settled_;
  // Distance-query scratch: reduced distances (kInf when untouched), touched points, heap.
  mutable std::vector<Time> query_reduced_;
  mutable std::vector<PointId> query_touched_;
  mutable std::vector<std::pair<Time, PointId>> query_heap_;
};

}  // namespace sc::chimp
