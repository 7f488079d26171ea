// Each relation's STN encoding against its definition, on all small integer intervals.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "chimp/temporal/allen.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {

struct Iv {
  Time s;
  Time e;
};

// Allen's 13 basic relations of proper intervals (s < e), by their textbook definitions.
enum class Basic { b, m, o, fi, di, si, eq, s, d, f, oi, mi, a };

Basic basic_relation(Iv x, Iv y) {
  if (x.e < y.s) return Basic::b;
  if (x.e == y.s) return Basic::m;
  if (y.e < x.s) return Basic::a;
  if (y.e == x.s) return Basic::mi;
  if (x.s == y.s && x.e == y.e) return Basic::eq;
  if (x.s == y.s) return x.e < y.e ? Basic::s : Basic::si;
  if (x.e == y.e) return x.s > y.s ? Basic::f : Basic::fi;
  if (x.s < y.s) return x.e < y.e ? Basic::o : Basic::di;
  return x.e > y.e ? Basic::oi : Basic::d;
}

using B = Basic;
const std::map<Relation, std::set<Basic>>& basic_sets() {
  static const std::map<Relation, std::set<Basic>> sets{
      {Relation::Before, {B::b}},
      {Relation::Meets, {B::m}},
      {Relation::Overlaps, {B::o}},
      {Relation::FinishedBy, {B::fi}},
      {Relation::Contains, {B::di}},
      {Relation::StartedBy, {B::si}},
      {Relation::Equals, {B::eq}},
      {Relation::Starts, {B::s}},
      {Relation::During, {B::d}},
      {Relation::Finishes, {B::f}},
      {Relation::OverlappedBy, {B::oi}},
      {Relation::After, {B::a}},
      {Relation::MetBy, {B::mi}},
      {Relation::BeforeOrMeets, {B::b, B::m}},
      {Relation::MetByOrAfter, {B::mi, B::a}},
      {Relation::MetByOrOverlappedBy, {B::mi, B::oi}},
      {Relation::MetByOrOverlappedByOrAfter, {B::mi, B::oi, B::a}},
      {Relation::MetByOrOverlappedByOrIsFinishedByOrDuring, {B::mi, B::oi, B::f, B::d}},
      {Relation::MeetsOrOverlapsOrBefore, {B::m, B::o, B::b}},
      // The framework encodes the non-convex {d,=} by its convex hull.
      {Relation::DuringOrEquals, {B::d, B::eq, B::s, B::f}},
      {Relation::DuringOrEqualsOrStartsOrFinishes, {B::d, B::eq, B::s, B::f}},
      {Relation::MeetsOrOverlapsOrFinishedByOrContains, {B::m, B::o, B::fi, B::di}},
      {Relation::ContainsOrStartedByOrOverlappedByOrMetBy, {B::di, B::si, B::oi, B::mi}},
      {Relation::EndsDuring, {B::m, B::o, B::fi, B::s, B::d, B::f, B::eq}},
      {Relation::EndsOrEndedBy, {B::b, B::m, B::o, B::s, B::d, B::f, B::eq, B::fi}},
      {Relation::StartsOrStartedBy, {B::b, B::m, B::o, B::fi, B::di, B::s, B::si, B::eq}},
      {Relation::NotBeforeAndNotAfter,
       {B::m, B::o, B::fi, B::di, B::si, B::eq, B::s, B::d, B::f, B::oi, B::mi}},
  };
  return sets;
}

// Is the relation's encoding satisfiable with every endpoint fixed? Fixing before or after
// posting exercises propagation in both directions.
bool holds_in_stn(const TemporalRelation& r, Iv x, Iv y, Time horizon, bool relation_first) {
  Stn stn(horizon);
  const Interval a = add_interval(stn), b = add_interval(stn);
  const auto fix = [&](Interval i, Iv v) {
    return stn.add_constraint({kOrigin, i.start, v.s, v.s}) &&
           stn.add_constraint({kOrigin, i.end, v.e, v.e});
  };
  if (relation_first) return post(stn, r, a, b) && fix(a, x) && fix(b, y);
  return fix(a, x) && fix(b, y) && post(stn, r, a, b);
}

std::vector<Iv> intervals(Time max, bool proper) {
  std::vector<Iv> all;
  for (Time s = 0; s <= max; ++s)
    for (Time e = proper ? s + 1 : s; e <= max; ++e) all.push_back({s, e});
  return all;
}

TEST(Allen, EveryBinaryRelationMatchesItsBasicSet) {
  const auto all = intervals(6, true);
  for (const auto& [relation, set] : basic_sets()) {
    SCOPED_TRACE(std::string(relation_name(relation)));
    const TemporalRelation r = make_relation(relation, {});
    for (const Iv x : all) {
      for (const Iv y : all) {
        const bool expected = set.count(basic_relation(x, y)) != 0;
        for (const bool first : {true, false}) {
          ASSERT_EQ(holds_in_stn(r, x, y, 6, first), expected)
              << "A=[" << x.s << "," << x.e << "] B=[" << y.s << "," << y.e << "]";
        }
      }
    }
  }
}

TEST(Allen, EveryBinaryRelationIsCovered) {
  for (int i = 0; i < kRelationCount; ++i) {
    const auto relation = static_cast<Relation>(i);
    if (!is_unary(relation)) {
      EXPECT_EQ(basic_sets().count(relation), 1u) << relation_name(relation);
    }
  }
}

// Metric semantics, written from the framework's documentation: each bound group bounds one
// endpoint difference; the qualitative remainder of the relation must hold as well.
using Groups = std::array<Bounds, 3>;
bool in(Time v, Bounds g) { return g.lo <= v && v <= g.hi; }
const std::map<Relation, std::function<bool(Iv, Iv, const Groups&)>>& metric_definitions() {
  static const std::map<Relation, std::function<bool(Iv, Iv, const Groups&)>> defs{
      {Relation::Before, [](Iv a, Iv b, const Groups& g) { return in(b.s - a.e, g[0]); }},
      {Relation::After, [](Iv a, Iv b, const Groups& g) { return in(a.s - b.e, g[0]); }},
      {Relation::Overlaps,
       [](Iv a, Iv b, const Groups& g) {
         return in(b.s - a.s, g[0]) && in(a.e - b.s, g[1]) && in(b.e - a.e, g[2]);
       }},
      {Relation::OverlappedBy,
       [](Iv a, Iv b, const Groups& g) {
         return in(a.s - b.s, g[0]) && in(b.e - a.s, g[1]) && in(a.e - b.e, g[2]);
       }},
      {Relation::During,
       [](Iv a, Iv b, const Groups& g) { return in(a.s - b.s, g[0]) && in(b.e - a.e, g[1]); }},
      {Relation::Contains,
       [](Iv a, Iv b, const Groups& g) { return in(b.s - a.s, g[0]) && in(a.e - b.e, g[1]); }},
      {Relation::Starts,
       [](Iv a, Iv b, const Groups& g) { return a.s == b.s && in(b.e - a.e, g[0]); }},
      {Relation::StartedBy,
       [](Iv a, Iv b, const Groups& g) { return a.s == b.s && in(a.e - b.e, g[0]); }},
      {Relation::Finishes,
       [](Iv a, Iv b, const Groups& g) { return a.e == b.e && in(a.s - b.s, g[0]); }},
      {Relation::FinishedBy,
       [](Iv a, Iv b, const Groups& g) { return a.e == b.e && in(b.s - a.s, g[0]); }},
      {Relation::BeforeOrMeets, [](Iv a, Iv b, const Groups& g) { return in(b.s - a.e, g[0]); }},
      {Relation::MetByOrAfter, [](Iv a, Iv b, const Groups& g) { return in(a.s - b.e, g[0]); }},
      {Relation::MetByOrOverlappedBy,
       [](Iv a, Iv b, const Groups& g) {
         return a.s > b.s && a.e > b.e && in(b.e - a.s, g[0]);
       }},
      {Relation::MetByOrOverlappedByOrIsFinishedByOrDuring,
       [](Iv a, Iv b, const Groups& g) { return a.s > b.s && in(b.e - a.s, g[0]); }},
      {Relation::DuringOrEquals,
       [](Iv a, Iv b, const Groups& g) { return in(a.s - b.s, g[0]) && in(b.e - a.e, g[1]); }},
      {Relation::DuringOrEqualsOrStartsOrFinishes,
       [](Iv a, Iv b, const Groups& g) { return in(a.s - b.s, g[0]) && in(b.e - a.e, g[1]); }},
      {Relation::MeetsOrOverlapsOrFinishedByOrContains,
       [](Iv a, Iv b, const Groups& g) { return a.s < b.s && in(a.e - b.s, g[0]); }},
      {Relation::ContainsOrStartedByOrOverlappedByOrMetBy,
       [](Iv a, Iv b, const Groups& g) { return a.e > b.e && in(b.e - a.s, g[0]); }},
      {Relation::EndsOrEndedBy, [](Iv a, Iv b, const Groups& g) { return in(b.e - a.e, g[0]); }},
      {Relation::StartsOrStartedBy,
       [](Iv a, Iv b, const Groups& g) { return in(b.s - a.s, g[0]); }},
  };
  return defs;
}

TEST(Allen, MetricBoundsMatchTheirDefinition) {
  std::mt19937 rng(7);
  const auto all = intervals(7, false);  // degenerate intervals included
  for (const auto& [relation, holds] : metric_definitions()) {
    const RelationSpec& spec = relation_spec(relation);
    SCOPED_TRACE(std::string(spec.name));
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<Bounds> groups;
      const auto count = static_cast<size_t>(rng() % (spec.max_groups + 1u));
      for (size_t i = 0; i < count; ++i) {
        const Time lo = spec.least_lower[i] + static_cast<Time>(rng() % 4);
        const Time hi = rng() % 4 == 0 ? kInf : lo + static_cast<Time>(rng() % 4);
        groups.push_back({lo, hi});
      }
      const TemporalRelation r = make_relation(relation, groups);
      for (size_t i = count; i < spec.max_groups; ++i) EXPECT_EQ(r.bounds[i], spec.defaults[i]);
      for (const Iv x : all) {
        for (const Iv y : all) {
          ASSERT_EQ(holds_in_stn(r, x, y, 7, trial % 2 == 0), holds(x, y, r.bounds))
              << "A=[" << x.s << "," << x.e << "] B=[" << y.s << "," << y.e << "] trial "
              << trial;
        }
      }
    }
  }
}

TEST(Allen, UnaryRelations) {
  const Time h = 6;
  const auto all = intervals(h, false);
  const auto check = [&](Relation relation, std::vector<Bounds> groups,
                         const std::function<bool(Iv)>& expected) {
    SCOPED_TRACE(std::string(relation_name(relation)));
    const TemporalRelation r = make_relation(relation, groups);
    for (const Iv x : all) {
      for (const bool first : {true, false}) {
        ASSERT_EQ(holds_in_stn(r, x, x, h, first), expected(x)) << "[" << x.s << "," << x.e << "]";
      }
    }
  };
  check(Relation::Duration, {{2, 3}}, [](Iv x) { return x.e - x.s >= 2 && x.e - x.s <= 3; });
  check(Relation::Duration, {{1, kInf}}, [](Iv x) { return x.e > x.s; });
  check(Relation::Release, {{1, 2}}, [](Iv x) { return x.s >= 1 && x.s <= 2; });
  check(Relation::Release, {{4, kInf}}, [](Iv x) { return x.s >= 4; });
  check(Relation::Deadline, {{0, 3}}, [](Iv x) { return x.e <= 3; });
  check(Relation::At, {{1, 1}, {3, 5}}, [](Iv x) { return x.s == 1 && x.e >= 3 && x.e <= 5; });
  check(Relation::Forever, {}, [&](Iv x) { return x.e == h; });
}

TEST(Allen, IntervalsMayBeInstants) {
  Stn stn(10);
  const Interval a = add_interval(stn);
  EXPECT_TRUE(stn.add_constraint({kOrigin, a.start, 4, 4}));
  EXPECT_TRUE(stn.add_constraint({kOrigin, a.end, 4, 4}));
  EXPECT_FALSE(stn.add_constraint({kOrigin, a.end, 3, 3}));
}

TEST(Allen, DefaultsMatchTheFramework) {
  EXPECT_EQ(make_relation(Relation::Before, {}).bounds[0], (Bounds{1, kInf}));
  EXPECT_EQ(make_relation(Relation::BeforeOrMeets, {}).bounds[0], (Bounds{0, kInf}));
  EXPECT_EQ(make_relation(Relation::Overlaps, {}).bounds[2], (Bounds{1, kInf}));
  EXPECT_EQ(make_relation(Relation::Overlaps, std::vector<Bounds>{{2, 9}}).bounds[1],
            (Bounds{1, kInf}));
  EXPECT_EQ(encode(make_relation(Relation::Meets, {}), {1, 2}, {3, 4}, 10).count, 1u);
}

TEST(Allen, MalformedBoundsAreReportedWithLocation) {
  const SourceLoc loc{1, 12, 5};
  const auto message = [&](Relation relation, std::vector<Bounds> groups) -> std::string {
    try {
      (void)make_relation(relation, groups, loc);
    } catch (const Error& e) {
      EXPECT_EQ(e.where().line, 12u);
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message(Relation::Before, {{0, 5}}),
            "Before: bound group 1 [0,5] needs a lower bound of at least 1");
  EXPECT_EQ(message(Relation::Duration, {}), "Duration takes exactly 1 [lo,hi] bound group(s), found 0");
  EXPECT_EQ(message(Relation::During, {{1, 2}, {1, 2}, {1, 2}}),
            "During takes 0 to 2 [lo,hi] bound group(s), found 3");
  EXPECT_EQ(message(Relation::Release, {{5, 2}}),
            "Release: bound group 1 [5,2] has lower bound above upper bound");
  EXPECT_EQ(message(Relation::Deadline, {{kInf, kInf}}),
            "Deadline: bound group 1 [INF,INF] has lower bound INF; expected a number");
  EXPECT_EQ(message(Relation::Meets, {{0, 0}}), "Meets takes exactly 0 [lo,hi] bound group(s), found 1");
}

TEST(Allen, LookupByName) {
  EXPECT_EQ(relation_named("MeetsOrOverlapsOrFinishedByOrContains"),
            Relation::MeetsOrOverlapsOrFinishedByOrContains);
  EXPECT_EQ(relation_named("Forever"), Relation::Forever);
  for (int i = 0; i < kRelationCount; ++i) {
    const auto relation = static_cast<Relation>(i);
    EXPECT_EQ(relation_named(relation_name(relation)), relation);
  }
  EXPECT_FALSE(relation_from_name("before").has_value());  // names are case-sensitive
  try {
    (void)relation_named("Befor", SourceLoc{1, 3, 4});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().column, 4u);
    EXPECT_NE(std::string(e.what()).find("unknown temporal relation 'Befor'; expected one of: Before, Meets"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace sc::chimp
