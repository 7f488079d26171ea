// Endpoint encodings of the temporal relations (semantics table in allen.hpp).
#include "chimp/temporal/allen.hpp"

namespace sc::chimp {
namespace {

constexpr Bounds kSame{0, 0};
constexpr Bounds kStrict{1, kInf};
constexpr Bounds kWeak{0, kInf};

class Builder {
 public:
  // lo <= to - from <= hi
  Builder& diff(PointId from, PointId to, Bounds b) {
    out_.items[out_.count++] = {from, to, b.lo, b.hi};
    return *this;
  }
  [[nodiscard]] EndpointConstraints done() const { return out_; }

 private:
  EndpointConstraints out_;
};

}  // namespace

Interval add_interval(Stn& stn) {
  const Interval interval{stn.add_point(), stn.add_point()};
  stn.add_constraint({interval.start, interval.end, 0, kInf});
  return interval;
}

EndpointConstraints encode(const TemporalRelation& relation, Interval a, Interval b,
                           Time horizon) {
  const auto& g = relation.bounds;
  const PointId as = a.start, ae = a.end, bs = b.start, be = b.end;
  Builder r;
  switch (relation.relation) {
    case Relation::Before: r.diff(ae, bs, g[0]); break;
    case Relation::Meets: r.diff(ae, bs, kSame); break;
    case Relation::Overlaps: r.diff(as, bs, g[0]).diff(bs, ae, g[1]).diff(ae, be, g[2]); break;
    case Relation::FinishedBy: r.diff(as, bs, g[0]).diff(ae, be, kSame); break;
    case Relation::Contains: r.diff(as, bs, g[0]).diff(be, ae, g[1]); break;
    case Relation::StartedBy: r.diff(as, bs, kSame).diff(be, ae, g[0]); break;
    case Relation::Equals: r.diff(as, bs, kSame).diff(ae, be, kSame); break;
    case Relation::Starts: r.diff(as, bs, kSame).diff(ae, be, g[0]); break;
    case Relation::During: r.diff(bs, as, g[0]).diff(ae, be, g[1]); break;
    case Relation::Finishes: r.diff(bs, as, g[0]).diff(ae, be, kSame); break;
    case Relation::OverlappedBy:
      r.diff(bs, as, g[0]).diff(as, be, g[1]).diff(be, ae, g[2]);
      break;
    case Relation::After: r.diff(be, as, g[0]); break;
    case Relation::MetBy: r.diff(be, as, kSame); break;
    case Relation::BeforeOrMeets: r.diff(ae, bs, g[0]); break;
    case Relation::MetByOrAfter: r.diff(be, as, g[0]); break;
    case Relation::MetByOrOverlappedBy:
      r.diff(bs, as, kStrict).diff(as, be, g[0]).diff(be, ae, kStrict);
      break;
    case Relation::MetByOrOverlappedByOrAfter: r.diff(bs, as, kStrict).diff(be, ae, kStrict); break;
    case Relation::MetByOrOverlappedByOrIsFinishedByOrDuring:
      r.diff(bs, as, kStrict).diff(as, be, g[0]);
      break;
    case Relation::MeetsOrOverlapsOrBefore: r.diff(as, bs, kStrict).diff(ae, be, kStrict); break;
    case Relation::DuringOrEquals:
    case Relation::DuringOrEqualsOrStartsOrFinishes: r.diff(bs, as, g[0]).diff(ae, be, g[1]); break;
    case Relation::MeetsOrOverlapsOrFinishedByOrContains:
      r.diff(as, bs, kStrict).diff(bs, ae, g[0]);
      break;
    case Relation::ContainsOrStartedByOrOverlappedByOrMetBy:
      r.diff(be, ae, kStrict).diff(as, be, g[0]);
      break;
    case Relation::EndsDuring: r.diff(bs, ae, kWeak).diff(ae, be, kWeak); break;
    case Relation::EndsOrEndedBy: r.diff(ae, be, g[0]); break;
    case Relation::StartsOrStartedBy: r.diff(as, bs, g[0]); break;
    case Relation::NotBeforeAndNotAfter: r.diff(as, be, kWeak).diff(bs, ae, kWeak); break;
    case Relation::Duration: r.diff(as, ae, g[0]); break;
    case Relation::Release: r.diff(kOrigin, as, g[0]); break;
    case Relation::Deadline: r.diff(kOrigin, ae, g[0]); break;
    case Relation::At: r.diff(kOrigin, as, g[0]).diff(kOrigin, ae, g[1]); break;
    case Relation::Forever: r.diff(kOrigin, ae, {horizon, horizon}); break;
  }
  return r.done();
}

bool post(Stn& stn, const TemporalRelation& relation, Interval a, Interval b) {
  const EndpointConstraints edges = encode(relation, a, b, stn.horizon());
  return stn.add_constraints(edges.view());
}

}  // namespace sc::chimp
