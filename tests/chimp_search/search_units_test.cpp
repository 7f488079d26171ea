// The network's checkpoints and the backtracking search, on hand-made networks.
#include <gtest/gtest.h>

#include <chrono>

#include "chimp/heuristics/value_ordering.hpp"
#include "chimp/search/search.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {

using network::FluentId;
using network::FluentKind;
using network::Network;

struct Fixture {
  std::shared_ptr<SymbolTable> symbols = std::make_shared<SymbolTable>();
  SymbolId p = symbols->intern("P");
  SymbolId task = symbols->intern("task");
  SymbolId a = symbols->intern("a");
  SymbolId b = symbols->intern("b");
  Network net{symbols, {a, b}, 1000};
};

TEST(NetworkCheckpoints, RollbackRestoresFluentsFieldsAndDomains) {
  Fixture f;
  Network& net = f.net;
  FluentId s = net.add_fluent(FluentKind::State, f.p, {net.new_variable()});
  FluentId t = net.add_fluent(FluentKind::Compound, f.task, {});
  auto mark = net.checkpoint();
  FluentId child = net.add_fluent(FluentKind::Primitive, f.task, {});
  net.add_dc(t, child);
  net.add_pre(s, t);
  net.add_closes(child, s);
  net.set_planned(t, network::PlannedBy::Schema, 3);
  ASSERT_TRUE(net.restrict_to(net.fluent(s).args[0], std::vector<SymbolId>{f.b}));
  ASSERT_TRUE(net.relate(Relation::Before, {}, s, child));
  EXPECT_EQ(net.fluent(child).depth, 1);
  EXPECT_GE(net.est(child), 1);
  EXPECT_EQ(net.value(net.fluent(s).args[0]), f.b);
  net.rollback(mark);
  EXPECT_EQ(net.fluent_count(), 2u);
  EXPECT_TRUE(net.fluent(t).children.empty());
  EXPECT_TRUE(net.fluent(t).preconditions.empty());
  EXPECT_EQ(net.fluent(s).closed_by, network::kNoFluent);
  EXPECT_FALSE(net.fluent(t).planned());
  EXPECT_EQ(net.fluent(t).schema, -1);
  EXPECT_FALSE(net.value(net.fluent(s).args[0]).has_value());
  EXPECT_TRUE(net.links().empty());
}

TEST(NetworkCheckpoints, FailureMarksInconsistentUntilRollback) {
  Fixture f;
  Network& net = f.net;
  FluentId x = net.add_fluent(FluentKind::State, f.p, {});
  FluentId y = net.add_fluent(FluentKind::State, f.p, {});
  auto mark = net.checkpoint();
  EXPECT_TRUE(net.relate(Relation::Before, {}, x, y));
  EXPECT_FALSE(net.relate(Relation::Before, {}, y, x));
  EXPECT_FALSE(net.consistent());
  net.rollback(mark);
  EXPECT_TRUE(net.consistent());
  EXPECT_TRUE(net.relate(Relation::Before, {}, y, x));
}

// A meta-constraint with a fixed number of decisions: decision i offers values 0..k-1 that
// record themselves; only the sequence `goal` succeeds at the end.
class Decisions : public search::MetaConstraint {
 public:
  Decisions(std::vector<int> goal, int k, std::vector<int>& trail) : goal_(std::move(goal)), k_(k), trail_(trail) {}
  std::string_view name() const override { return "decisions"; }
  std::optional<search::Resolvers> conflict(Network& net) override {
    size_t depth = net.fluent_count();  // one fluent per decision taken
    if (depth > goal_.size()) return std::nullopt;
    search::Resolvers out;
    if (depth == goal_.size()) {
      // Accept only if the path equals the goal: otherwise a dead end.
      bool ok = true;
      for (size_t i = 0; i < depth; ++i) ok &= net.fluent(static_cast<FluentId>(i)).schema == goal_[i];
      if (ok) out.push_back(std::make_unique<Choose>(-1, trail_));
      return out;
    }
    for (int v = 0; v < k_; ++v) out.push_back(std::make_unique<Choose>(v, trail_));
    return out;
  }

 private:
  class Choose : public search::Resolver {
   public:
    Choose(int value, std::vector<int>& trail) : value_(value), trail_(trail) {}
    bool apply(Network& net) const override {
      trail_.push_back(value_);
      FluentId f = net.add_fluent(FluentKind::Primitive, 0, {});
      net.set_planned(f, network::PlannedBy::Schema, value_);
      return true;
    }

   private:
    int value_;
    std::vector<int>& trail_;
  };
  std::vector<int> goal_;
  int k_;
  std::vector<int>& trail_;
};

TEST(MetaSearch, KeepsTryingRemainingValuesAfterAFailedSubtree) {
  Fixture f;
  Network net{f.symbols, {f.a}, 100};
  std::vector<int> trail;
  std::vector<std::unique_ptr<search::MetaConstraint>> mcs;
  mcs.push_back(std::make_unique<Decisions>(std::vector<int>{2, 1}, 3, trail));
  search::MetaSearch search(std::move(mcs), {});
  ASSERT_TRUE(search.solve(net));
  // Depth-first: 0 (all three below fail), 1 (likewise), 2 then 0 (fails), 1 (goal), accept.
  EXPECT_EQ(trail, (std::vector<int>{0, 0, 1, 2, 1, 0, 1, 2, 2, 0, 1, -1}));
  EXPECT_EQ(net.fluent_count(), 3u);  // the solution stays in the network
  EXPECT_EQ(search.stats().dead_ends, 7u);
}

TEST(MetaSearch, NodeLimitStopsTheSearch) {
  Fixture f;
  Network net{f.symbols, {f.a}, 100};
  std::vector<int> trail;
  std::vector<std::unique_ptr<search::MetaConstraint>> mcs;
  mcs.push_back(std::make_unique<Decisions>(std::vector<int>{9, 9, 9}, 3, trail));  // unreachable
  SearchLimits limits;
  limits.nodes = 5;
  search::MetaSearch search(std::move(mcs), limits);
  EXPECT_THROW(search.solve(net), LimitReached);
}

// Work inside one node (a conflict() that weighs many candidates) ticks the network; the
// search's limits are checked there, not only between nodes.
class EndlessConflict : public search::MetaConstraint {
 public:
  std::string_view name() const override { return "endless"; }
  std::optional<search::Resolvers> conflict(Network& net) override {
    for (;;) net.tick();
  }
};

TEST(MetaSearch, TimeLimitHoldsInsideOneNode) {
  Fixture f;
  std::vector<std::unique_ptr<search::MetaConstraint>> mcs;
  mcs.push_back(std::make_unique<EndlessConflict>());
  SearchLimits limits;
  limits.time_seconds = 0.2;
  search::MetaSearch search(std::move(mcs), limits);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(search.solve(f.net), LimitReached);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 0.2 + 0.1);
  // The hook went with the search: ticking past the limit no longer throws.
  EXPECT_NO_THROW(for (uint32_t i = 0; i < 2 * Ticker::kEvery; ++i) f.net.tick());
}

TEST(ValueOrdering, DefaultIsUnifyDeepestWeightNewest) {
  heuristics::ValueOrdering ordering;
  EXPECT_EQ(ordering.describe(), "unify,deepest,weight,newest");
  heuristics::ValueKeys unify{.unification = true};
  heuristics::ValueKeys deep{.depth = 3};
  heuristics::ValueKeys heavy{.depth = 3, .weight = 10};
  heuristics::ValueKeys newer{.precondition_start_sum = 50, .depth = 3, .weight = 10};
  EXPECT_TRUE(ordering.prefers(unify, heavy));
  EXPECT_TRUE(ordering.prefers(heavy, deep));
  EXPECT_TRUE(ordering.prefers(newer, heavy));
  EXPECT_FALSE(ordering.prefers(deep, heavy));
}

TEST(ValueOrdering, ParsesNamesAndDigitsInTheGivenOrder) {
  auto ordering = heuristics::ValueOrdering::parse("fewestsubs, 5 ,oldest");
  EXPECT_EQ(ordering.describe(), "fewestsubs,deepest,oldest");
  heuristics::ValueKeys few{.subtasks = 1, .depth = 0};
  heuristics::ValueKeys deep{.subtasks = 2, .depth = 5};
  EXPECT_TRUE(ordering.prefers(few, deep));
  heuristics::ValueKeys old_bindings{.precondition_start_sum = 1};
  heuristics::ValueKeys new_bindings{.precondition_start_sum = 9};
  EXPECT_TRUE(ordering.prefers(old_bindings, new_bindings));
  EXPECT_THROW(heuristics::ValueOrdering::parse("deepest,cheapest"), Error);
}

TEST(ValueOrdering, TiesAvoidDetoursThenPreferLeastCommitment) {
  heuristics::ValueOrdering ordering;
  heuristics::ValueKeys detour{.subtasks = 2, .task_latest_start = 5, .repeats_ancestor = true, .new_fluents = 2};
  heuristics::ValueKeys onward{.subtasks = 2, .task_latest_start = 500, .new_fluents = 2};
  heuristics::ValueKeys nothing{.task_latest_start = 500};
  EXPECT_TRUE(ordering.prefers(onward, detour));   // before urgency
  EXPECT_TRUE(ordering.prefers(nothing, onward));  // fewer new fluents
  EXPECT_TRUE(ordering.prefers(nothing, detour));
  heuristics::ValueKeys heavy_detour = detour;
  heavy_detour.weight = 1;
  EXPECT_TRUE(ordering.prefers(heavy_detour, onward));  // the configured criteria come first
}

TEST(ValueOrdering, TiesGoToTheMostUrgentTask) {
  heuristics::ValueOrdering ordering;
  heuristics::ValueKeys urgent{.task_latest_start = 5};
  heuristics::ValueKeys relaxed{.task_latest_start = 500};
  EXPECT_TRUE(ordering.prefers(urgent, relaxed));
  EXPECT_EQ(ordering.compare(urgent, urgent), 0);
}

}  // namespace
}  // namespace sc::chimp
