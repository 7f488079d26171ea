// Each meta-constraint on hand-made networks: resource peaks, state variables, move
// durations, route planning and guess-ordering; the HTN meta-constraint's dead-task pruning on
// a small domain.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "chimp/meta/guess_ordering.hpp"
#include "chimp/meta/move_duration.hpp"
#include "chimp/meta/precedence.hpp"
#include "chimp/meta/resource_scheduler.hpp"
#include "chimp/meta/route_planning.hpp"
#include "chimp/meta/state_variable_scheduler.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/run_problem.hpp"
#include "support/diagnostic.hpp"
#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

using meta::Activity;
using meta::first_peak;
using network::FluentId;
using network::FluentKind;
using network::Network;

TEST(ResourcePeaks, NoPeakWithinCapacity) {
  std::vector<Activity> acts{{0, 0, 10, 1}, {1, 10, 20, 1}, {2, 5, 15, 1}};
  EXPECT_TRUE(first_peak(acts, 2).empty());
}

TEST(ResourcePeaks, ThreeOverlappingOnCapacityTwo) {
  // 0:[0,10) 1:[2,8) 2:[4,12): all three share [4,8) -> usage 3 > 2.
  std::vector<Activity> acts{{0, 0, 10, 1}, {1, 2, 8, 1}, {2, 4, 12, 1}};
  EXPECT_EQ(first_peak(acts, 2), (std::vector<FluentId>{0, 1, 2}));
}

TEST(ResourcePeaks, TouchingIntervalsDoNotOverlap) {
  std::vector<Activity> acts{{0, 0, 10, 1}, {1, 10, 20, 1}};
  EXPECT_TRUE(first_peak(acts, 1).empty());
}

TEST(ResourcePeaks, ZeroLengthActivitiesCountAtTheirInstant) {
  // 1 is a point at 5, inside 0's [0,10): on capacity 1 that is a peak; a point at 10, where
  // 0 has ended, is not.
  EXPECT_EQ(first_peak({{0, 0, 10, 1}, {1, 5, 5, 1}}, 1), (std::vector<FluentId>{0, 1}));
  EXPECT_TRUE(first_peak({{0, 0, 10, 1}, {1, 10, 10, 1}}, 1).empty());
}

TEST(ResourcePeaks, OrderedActivitiesAreNeverOnePeak) {
  std::vector<Activity> acts{{0, 0, 100, 1}, {1, 0, 100, 1}};
  EXPECT_EQ(first_peak(acts, 1), (std::vector<FluentId>{0, 1}));
  auto one_before_zero = [](FluentId a, FluentId b) { return a == 1 && b == 0; };
  EXPECT_TRUE(first_peak(acts, 1, one_before_zero).empty());
}

TEST(ResourcePeaks, PeakIsTheSampledIntersectionNotAnyOverlap) {
  // 0 overlaps 1 and 2, but 1 and 2 are disjoint: with capacity 2 there is no peak.
  std::vector<Activity> acts{{0, 0, 20, 1}, {1, 0, 5, 1}, {2, 10, 15, 1}};
  EXPECT_TRUE(first_peak(acts, 2).empty());
  // A heavy usage alone is a peak of one.
  std::vector<Activity> heavy{{7, 0, 5, 3}};
  EXPECT_EQ(first_peak(heavy, 2), (std::vector<FluentId>{7}));
}

struct Fixture {
  std::shared_ptr<SymbolTable> symbols = std::make_shared<SymbolTable>();
  SymbolId at = symbols->intern("RobotAt");
  SymbolId hold = symbols->intern("Holding");
  SymbolId move_base = symbols->intern("!move_base");
  SymbolId grasp = symbols->intern("!grasp");
  SymbolId connected = symbols->intern("connected");
  SymbolId navigate = symbols->intern("navigate");
  SymbolId move = symbols->intern("!move");
  SymbolId r1 = symbols->intern("r1");
  SymbolId a = symbols->intern("a");
  SymbolId b = symbols->intern("b");
  SymbolId c = symbols->intern("c");
  SymbolId d = symbols->intern("d");
  SymbolId left = symbols->intern("left");
  SymbolId mug = symbols->intern("mug");
  SymbolId nothing = symbols->intern("nothing");
  Network net{symbols, {r1, a, b, c, d, left, mug, nothing}, 10'000};

  FluentId state(SymbolId predicate, std::vector<SymbolId> args, Time start, Time end) {
    std::vector<VarId> vars;
    for (SymbolId s : args) vars.push_back(net.constant(s));
    FluentId f = net.add_fluent(FluentKind::State, predicate, vars);
    Bounds at_start{start, start};
    Bounds at_end{end, end};
    EXPECT_TRUE(net.unary(Relation::Release, {&at_start, 1}, f));
    EXPECT_TRUE(net.unary(Relation::Deadline, {&at_end, 1}, f));
    return f;
  }

  // A task with the given duration bounds using one unit of resource 0.
  FluentId user(FluentKind kind, SymbolId name, Bounds duration) {
    FluentId t = net.add_fluent(kind, name, {});
    EXPECT_TRUE(net.unary(Relation::Duration, {&duration, 1}, t));
    net.add_usage({t, 0, 1, {}});
    return t;
  }
};

// The best-ranked of the two orderings the unit resource 0 offers for its one peak.
const meta::PrecedenceResolver* best_ordering(Network& net, std::optional<search::Resolvers>& resolvers) {
  resolvers = meta::ResourceScheduler("arm", 0, 1).conflict(net);
  EXPECT_TRUE(resolvers.has_value() && resolvers->size() == 2u);
  if (!resolvers || resolvers->empty()) return nullptr;
  return dynamic_cast<const meta::PrecedenceResolver*>(resolvers->front().get());
}

TEST(ResourceScheduler, OrdersTwoActivitiesOnAUnitResource) {
  Fixture f;
  Network& net = f.net;
  FluentId x = net.add_fluent(FluentKind::Primitive, f.grasp, {});
  FluentId y = net.add_fluent(FluentKind::Primitive, f.grasp, {});
  Bounds dur{10, 10};
  ASSERT_TRUE(net.unary(Relation::Duration, {&dur, 1}, x));
  ASSERT_TRUE(net.unary(Relation::Duration, {&dur, 1}, y));
  net.add_usage({x, 0, 1, {}});
  net.add_usage({y, 0, 1, {}});
  meta::ResourceScheduler scheduler("arm", 0, 1);
  auto resolvers = scheduler.conflict(net);
  ASSERT_TRUE(resolvers.has_value());
  ASSERT_EQ(resolvers->size(), 2u);
  auto mark = net.checkpoint();
  ASSERT_TRUE((*resolvers)[0]->apply(net));
  EXPECT_FALSE(scheduler.conflict(net).has_value());
  EXPECT_TRUE(net.est(y) >= net.eet(x) || net.est(x) >= net.eet(y));
  net.rollback(mark);
  EXPECT_TRUE(scheduler.conflict(net).has_value());
}

// A zero-length task whose latest end is the horizon is sampled up to the horizon, and so is
// the task ordered before it (its latest end is the other's latest start, the horizon too):
// before, their peak came back after the ordering was posted, the same resolver was applied
// again, about 9000 times, until the stack overflowed.
TEST(ResourceScheduler, AnOrderedPairReachingTheHorizonIsNoConflictAgain) {
  Fixture f;
  Network& net = f.net;
  FluentId point = f.user(FluentKind::Primitive, f.grasp, {0, 0});
  FluentId work = f.user(FluentKind::Primitive, f.grasp, {10, 10});
  Bounds late{50, kInf};  // the point starts at 50 or later
  ASSERT_TRUE(net.unary(Relation::Release, {&late, 1}, point));
  std::optional<search::Resolvers> resolvers;
  const meta::PrecedenceResolver* first = best_ordering(net, resolvers);
  ASSERT_NE(first, nullptr);
  // Most slack: work before point (the point's latest start is the horizon).
  ASSERT_EQ(first->first(), work);
  ASSERT_TRUE(first->apply(net));
  EXPECT_EQ(net.let(work), net.horizon());  // both still sampled up to the horizon
  EXPECT_EQ(net.let(point), net.horizon());
  EXPECT_FALSE(meta::ResourceScheduler("arm", 0, 1).conflict(net).has_value());
}

// A task whose decomposition is still open looks short (its earliest end counts only its own
// minimal duration), so slack alone would put it before the finished ones, in their past.
// Orderings that put an unfinished task before a finished one come last.
TEST(ResourceScheduler, UnfinishedTasksAreOrderedAfterFinishedOnesFirst) {
  for (bool fresh_planned : {false, true}) {
    Fixture f;
    Network& net = f.net;
    FluentId done = f.user(FluentKind::Compound, f.navigate, {100, 100});
    FluentId fresh = f.user(FluentKind::Compound, f.navigate, {10, kInf});
    Bounds by{0, 5000};
    ASSERT_TRUE(net.unary(Relation::Deadline, {&by, 1}, fresh));
    net.set_planned(done, network::PlannedBy::Schema, 0);  // no subtasks: finished
    if (fresh_planned) net.set_planned(fresh, network::PlannedBy::Schema, 0);
    std::optional<search::Resolvers> resolvers;
    const meta::PrecedenceResolver* first = best_ordering(net, resolvers);
    ASSERT_NE(first, nullptr);
    // Slack: fresh before done 9900 - 10, done before fresh 4990 - 100.
    EXPECT_EQ(first->first(), fresh_planned ? fresh : done) << fresh_planned;
  }
}

TEST(ResourceScheduler, ParamFilteredUsageAppliesOnlyToMatchingArguments) {
  Fixture f;
  Network& net = f.net;
  FluentId x = net.add_fluent(FluentKind::Primitive, f.grasp, {net.constant(f.mug), net.constant(f.left)});
  FluentId y = net.add_fluent(FluentKind::Primitive, f.grasp, {net.constant(f.mug), net.constant(f.nothing)});
  const VarId hand = net.new_variable();
  FluentId z = net.add_fluent(FluentKind::Primitive, f.grasp, {net.constant(f.mug), hand});
  const auto without_usages = net.checkpoint();
  net.add_usage({x, 0, 1, {ParamFilter{2, f.left, {}}}});
  net.add_usage({y, 0, 1, {ParamFilter{2, f.left, {}}}});
  net.add_usage({z, 0, 1, {ParamFilter{2, f.left, {}}}});
  // y's argument can never be `left`, so its usage is not kept; z's can, once bound.
  ASSERT_EQ(net.usages().size(), 2u);
  ASSERT_EQ(net.usages_of(0).size(), 2u);
  EXPECT_TRUE(net.usage_applies(net.usages()[0]));
  EXPECT_FALSE(net.usage_applies(net.usages()[1]));
  meta::ResourceScheduler scheduler("leftArm", 0, 1);
  EXPECT_FALSE(scheduler.conflict(net).has_value());
  const auto mark = net.checkpoint();
  const SymbolId left[] = {f.left};
  ASSERT_TRUE(net.restrict_to(hand, left));
  EXPECT_TRUE(net.usage_applies(net.usages()[1]));
  EXPECT_TRUE(scheduler.conflict(net).has_value()) << "two grasps with the left arm at once";
  net.rollback(mark);
  EXPECT_FALSE(scheduler.conflict(net).has_value());
  // A rollback past the usages takes them out of the resource's list too.
  net.rollback(without_usages);
  EXPECT_TRUE(net.usages_of(0).empty());
}

TEST(StateVariableScheduler, TwoValuesAtOnceConflict) {
  Fixture f;
  Network& net = f.net;
  FluentId x = f.state(f.hold, {f.left, f.mug}, 0, 100);
  FluentId y = f.state(f.hold, {f.left, f.nothing}, 50, 200);
  static_cast<void>(x);
  static_cast<void>(y);
  meta::StateVariableScheduler holding("Holding left", f.hold, 1, f.left, false);
  auto resolvers = holding.conflict(net);
  ASSERT_TRUE(resolvers.has_value());
  // Fixed intervals cannot be reordered: every resolver fails, the conflict is a dead end.
  for (const auto& r : *resolvers) {
    auto mark = net.checkpoint();
    EXPECT_FALSE(r->apply(net) && net.consistent());
    net.rollback(mark);
  }
}

TEST(StateVariableScheduler, SameValueMayOverlapAndPaddingSelectsAll) {
  Fixture f;
  Network& net = f.net;
  f.state(f.at, {f.a}, 0, 100);
  f.state(f.at, {f.a}, 50, 200);
  meta::StateVariableScheduler robot_at("RobotAt 2 n", f.at, 2, f.nothing, true);
  EXPECT_FALSE(robot_at.conflict(net).has_value());
  f.state(f.at, {f.b}, 60, 70);
  EXPECT_TRUE(robot_at.conflict(net).has_value());
}

TEST(MoveDuration, TableBoundsTheDriveAndMissingPairsFail) {
  Fixture f;
  Network& net = f.net;
  std::string path = test::write_temp("moves.tsv", "from\tto\tmin\tmax\n# comment\na\tb\t4000\tINF\n");
  meta::MoveDurationTable table = meta::MoveDurationTable::load(path);
  EXPECT_EQ(table.size(), 1u);
  FluentId from = f.state(f.at, {f.a}, 0, 10);
  FluentId drive = net.add_fluent(FluentKind::Primitive, f.move_base, {net.constant(f.b)});
  net.add_pre(from, drive);
  net.set_planned(drive, network::PlannedBy::Schema, 0);
  meta::MoveDurationMetaConstraint mc(table, f.move_base, f.at);
  auto resolvers = mc.conflict(net);
  ASSERT_TRUE(resolvers.has_value());
  ASSERT_EQ(resolvers->size(), 1u);
  ASSERT_TRUE((*resolvers)[0]->apply(net));
  EXPECT_GE(net.eet(drive) - net.est(drive), 4000);
  EXPECT_FALSE(mc.conflict(net).has_value());

  FluentId other = net.add_fluent(FluentKind::Primitive, f.move_base, {net.constant(f.c)});
  net.add_pre(from, other);
  net.set_planned(other, network::PlannedBy::Schema, 0);
  auto none = mc.conflict(net);
  ASSERT_TRUE(none.has_value());
  EXPECT_TRUE(none->empty());
}

TEST(MoveDuration, MalformedTableIsReportedWithItsLine) {
  std::string path = test::write_temp("bad_moves.tsv", "from\tto\tmin\tmax\na\tb\tfast\tINF\n");
  try {
    meta::MoveDurationTable::load(path);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":2:"), std::string::npos) << e.what();
  }
}

TEST(RoutePlanning, ShortestHopPathBecomesAChainOfMoves) {
  Fixture f;
  Network& net = f.net;
  // a-b, b-c, c-d and a shortcut a-c.
  for (auto [x, y] : std::vector<std::pair<SymbolId, SymbolId>>{{f.a, f.b}, {f.b, f.c}, {f.c, f.d}, {f.a, f.c}}) {
    f.state(f.connected, {x, y}, 0, 10'000);
  }
  auto path = meta::RoutePlanningMetaConstraint::route(net, f.connected, f.a, f.d);
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(*path, (std::vector<std::pair<SymbolId, SymbolId>>{{f.a, f.c}, {f.c, f.d}}));
  EXPECT_FALSE(meta::RoutePlanningMetaConstraint::route(net, f.connected, f.d, f.a).has_value());

  FluentId nav = net.add_fluent(FluentKind::Compound, f.navigate,
                                {net.constant(f.r1), net.constant(f.a), net.constant(f.d)});
  meta::RoutePlanningMetaConstraint routes(f.navigate, f.connected, f.move);
  auto resolvers = routes.conflict(net);
  ASSERT_TRUE(resolvers.has_value());
  ASSERT_EQ(resolvers->size(), 1u);
  ASSERT_TRUE((*resolvers)[0]->apply(net));
  const auto& children = net.fluent(nav).children;
  ASSERT_EQ(children.size(), 2u);
  EXPECT_EQ(net.show(children[0]), "!move(r1 a c)");
  EXPECT_EQ(net.show(children[1]), "!move(r1 c d)");
  EXPECT_GE(net.est(children[1]), net.eet(children[0]) + 1);  // Before
  EXPECT_FALSE(routes.conflict(net).has_value());
}

TEST(GuessOrdering, EachReadySetIsGuessedOnOnceWithTheEmptyValueLast) {
  Fixture f;
  Network& net = f.net;
  FluentId t1 = net.add_fluent(FluentKind::Compound, f.navigate, {});
  FluentId t2 = net.add_fluent(FluentKind::Compound, f.navigate, {});
  FluentId t3 = net.add_fluent(FluentKind::Compound, f.navigate, {});
  meta::GuessOrderingMetaConstraint guess;
  auto resolvers = guess.conflict(net);
  ASSERT_TRUE(resolvers.has_value());
  ASSERT_EQ(resolvers->size(), 4u);
  auto mark = net.checkpoint();
  ASSERT_TRUE((*resolvers)[1]->apply(net));  // t2 first
  EXPECT_EQ(net.fluent(t1).predecessors, (std::vector<FluentId>{t2}));
  EXPECT_EQ(net.fluent(t3).predecessors, (std::vector<FluentId>{t2}));
  net.rollback(mark);
  ASSERT_TRUE((*resolvers)[3]->apply(net));  // the empty value
  EXPECT_TRUE(net.fluent(t1).predecessors.empty());
  EXPECT_FALSE(guess.conflict(net).has_value());  // the same set again: not guessed twice
}

// Trips over static roads: !go takes exactly 10 ms, a trip of more than one road at most
// `limit` ms. Two independent look tasks with 20 choices each come first in the ranking
// (fewer new fluents), so a search that notices the dead trip only when it is ready would try
// all 400 of their combinations.
std::string trips_domain(int limit) {
  return fmt::format(R"((HybridHTNDomain Trips)
(MaxArgs 2)
(PredicateSymbols road mark !go trip look)
(:operator
 (Head !go(?a ?b))
 (Pre p0 road(?a ?b))
 (Constraint Duration[10,10](task)))
(:method
 (Head trip(?a ?b))
 (Pre p0 road(?a ?b))
 (Sub s1 !go(?a ?b)))
(:method 5
 (Head trip(?a ?b))
 (Pre p0 road(?a ?c))
 (VarDifferent ?c ?b)
 (Sub s1 !go(?a ?c))
 (Sub s2 trip(?c ?b))
 (Constraint BeforeOrMeets(s1,s2))
 (Ordering s1 s2)
 (Constraint Duration[1,{}](task)))
(:method
 (Head look(?k))
 (Pre p0 mark(?k ?x)))
)",
                     limit);
}

std::string trips_problem() {
  std::string marks;
  std::string fluents = "(Fluent r0 road(a b))\n(Fluent r1 road(b c))\n";
  for (int i = 0; i < 20; ++i) {
    marks += fmt::format(" x{}", i);
    fluents += fmt::format("(Fluent m{0} mark(k1 x{0}))\n(Fluent n{0} mark(k2 x{0}))\n", i);
  }
  return fmt::format("(Problem\n(ArgumentSymbols a b c k1 k2{})\n{}(Task t0 trip(a c))\n(Task t1 look(k1))\n"
                     "(Task t2 look(k2))\n)\n",
                     marks, fluents);
}

search::RunResult run_trips(int limit) {
  std::string ddl = test::write_temp(fmt::format("trips_{}.ddl", limit), trips_domain(limit));
  std::string pdl = test::write_temp("trips.pdl", trips_problem());
  search::PlannerOptions options;
  options.limits.time_seconds = 20;
  return search::run_problem(ddl, pdl, std::move(options), true);
}

TEST(HtnPruning, ATripThatCannotFitIsADeadEndBeforeAnyOtherTaskIsTried) {
  // a-b-c takes 20 ms; with 15 ms allowed the inner trip(b c) is dead as soon as it exists
  // (its !go already has its 10 ms), so trip(a c) has no usable application at all.
  search::RunResult r = run_trips(15);
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.limit_reached);
  EXPECT_LE(r.meta_values, 2u);
}

TEST(HtnPruning, AFittingTripIsStillPlanned) {
  search::RunResult r = run_trips(25);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.check.ok());
  EXPECT_EQ(r.operators, 2u);
  EXPECT_EQ(r.makespan, 21);  // two 10 ms moves, the first starting at 1 (after the origin)
}

TEST(HtnPruning, NewTasksCarryTheDurationAllTheirSchemasImply) {
  std::string ddl = test::write_temp("trips_25.ddl", trips_domain(25));
  std::string pdl = test::write_temp("go.pdl", "(Problem\n(ArgumentSymbols a b)\n(Fluent r0 road(a b))\n"
                                               "(Task t0 !go(a b))\n(Task t1 trip(a b))\n)\n");
  Domain domain = load_domain(ddl);
  Problem problem = load_problem(pdl, domain);
  search::Planner planner(domain, problem, {});
  const network::Network& net = planner.network();
  FluentId go = static_cast<FluentId>(net.fluent_count() - 2);
  FluentId trip = static_cast<FluentId>(net.fluent_count() - 1);
  ASSERT_EQ(net.show(go), "!go(a b)");
  EXPECT_EQ(net.eet(go) - net.est(go), 10);  // !go: exactly 10 ms, before it is planned
  EXPECT_EQ(net.eet(trip) - net.est(trip), 0);  // trip: one method has no duration bound
}

}  // namespace
}  // namespace sc::chimp
