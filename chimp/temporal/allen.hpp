#pragma once
// Intervals over an Stn and the CHIMP temporal relations as endpoint constraints.
//
// An interval is a pair of points with start <= end. The minimum duration is 0, as in the
// Meta-CSP framework (every AllenInterval carries Duration [0,INF]); CHIMP adds no other
// default, the 1 ms gaps come from the strict relations themselves (Overlaps, Before, ...).
//
// Every relation is convex and becomes at most four distance constraints between the four
// endpoints (or the origin, for the unary absolute relations). Metric bound groups follow the
// framework's AllenIntervalConstraint; with A the first and B the second argument, s/e the
// start/end, O the origin and H the horizon (the group's default in brackets, "=" fixed):
//
//   Before        [1,INF]  B.s - A.e                       After  [1,INF] A.s - B.e
//   Meets                  A.e = B.s                       MetBy          A.s = B.e
//   Overlaps      [1,INF]x3 B.s - A.s, A.e - B.s, B.e - A.e
//   OverlappedBy  [1,INF]x3 A.s - B.s, B.e - A.s, A.e - B.e
//   During        [1,INF]x2 A.s - B.s, B.e - A.e           Contains [1,INF]x2 B.s - A.s, A.e - B.e
//   Starts        [1,INF]  A.s = B.s, B.e - A.e            StartedBy [1,INF] A.s = B.s, A.e - B.e
//   Finishes      [1,INF]  A.e = B.e, A.s - B.s            FinishedBy [1,INF] A.e = B.e, B.s - A.s
//   Equals                 A.s = B.s, A.e = B.e
//   BeforeOrMeets [0,INF]  B.s - A.e                       MetByOrAfter [0,INF] A.s - B.e
//   MetByOrOverlappedBy [0,INF]  B.e - A.s; A.s - B.s >= 1, A.e - B.e >= 1
//   MetByOrOverlappedByOrAfter   A.s - B.s >= 1, A.e - B.e >= 1
//   MetByOrOverlappedByOrIsFinishedByOrDuring [0,INF]  B.e - A.s; A.s - B.s >= 1
//   MeetsOrOverlapsOrBefore      B.s - A.s >= 1, B.e - A.e >= 1
//   DuringOrEqualsOrStartsOrFinishes [0,INF]x2  A.s - B.s, B.e - A.e
//   DuringOrEquals   the same (the framework encodes {d,=} by its convex hull {d,s,f,=})
//   MeetsOrOverlapsOrFinishedByOrContains [0,INF]  A.e - B.s; B.s - A.s >= 1
//   ContainsOrStartedByOrOverlappedByOrMetBy [0,INF]  B.e - A.s; A.e - B.e >= 1
//   NotBeforeAndNotAfter         B.e - A.s >= 0, A.e - B.s >= 0
//   StartsOrStartedBy [0,INF]  B.s - A.s      EndsOrEndedBy [0,INF]  B.e - A.e   (framework)
//   EndsDuring                   A.e - B.s >= 0, B.e - A.e >= 0 (A ends inside B; the framework
//                                names it but gives no encoding, this is our reading)
//   Duration [0,INF] A.e - A.s   Release [l,u] A.s - O   Deadline [l,u] A.e - O
//   At [l,u] [l,u]  A.s - O, A.e - O        Forever  A.e = H
//
// Bound groups are given in file order; missing trailing groups take their defaults. Gap
// bounds of strict relations (default [1,INF]) must have lo >= 1 (the framework rejects 0), all
// other groups lo >= 0; lo <= hi and lo != INF always. INF as hi means "up to the horizon".
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "chimp/model/relation.hpp"
#include "chimp/temporal/stn.hpp"
#include "support/source.hpp"

namespace sc::chimp {

struct Interval {
  PointId start = kOrigin;
  PointId end = kOrigin;
  friend bool operator==(const Interval&, const Interval&) = default;
};

// Two new points constrained by start <= end. Never fails.
Interval add_interval(Stn& stn);

// Static facts about one relation, in one table shared with chimp/model/relation.hpp.
struct RelationSpec {
  Relation relation;
  std::string_view name;  // spelling in .ddl/.pdl files (case-sensitive)
  bool unary;
  uint8_t min_groups;
  uint8_t max_groups;
  std::array<Bounds, 3> defaults;   // of groups 0..max_groups-1
  std::array<Time, 3> least_lower;  // smallest admissible lo of each group
};

[[nodiscard]] const RelationSpec& relation_spec(Relation relation);
// The relation spelled `name`; throws sc::Error at `loc` naming the known relations if none is.
[[nodiscard]] Relation relation_named(std::string_view name, SourceLoc loc = {});

// A relation with its bound groups resolved (defaults filled in, validity checked).
struct TemporalRelation {
  Relation relation = Relation::Before;
  std::array<Bounds, 3> bounds{};
};

// Checks the groups against the relation (count and lo/hi rules above); throws sc::Error at
// `loc` saying what was expected and what was found.
[[nodiscard]] TemporalRelation make_relation(Relation relation, std::span<const Bounds> groups,
                                             SourceLoc loc = {});

// The endpoint constraints of `relation` from `a` to `b` (b is ignored for unary relations).
struct EndpointConstraints {
  std::array<DistanceConstraint, 4> items{};
  uint8_t count = 0;
  [[nodiscard]] std::span<const DistanceConstraint> view() const { return {items.data(), count}; }
};
[[nodiscard]] EndpointConstraints encode(const TemporalRelation& relation, Interval a, Interval b,
                                         Time horizon);

// Adds the encoding to `stn`, all or nothing; false if the network would become inconsistent.
bool post(Stn& stn, const TemporalRelation& relation, Interval a, Interval b);
inline bool post(Stn& stn, const TemporalRelation& relation, Interval a) {
  return post(stn, relation, a, a);
}

}  // namespace sc::chimp
