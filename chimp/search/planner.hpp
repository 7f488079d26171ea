#pragma once
// The CHIMP planner: builds the initial network from a problem (ground state fluents, goal
// tasks, their constraints and orderings, fluent resource usages), assembles the
// meta-constraints in the configured order and runs the meta-CSP search. After a successful
// plan(), insert_task() adds a new goal task to the solved network and plan() continues from
// there (online task insertion, thesis §5.5): nothing planned so far is retracted unless the
// search has to backtrack into it.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "chimp/heuristics/value_ordering.hpp"
#include "chimp/meta/htn_schema.hpp"
#include "chimp/meta/move_duration.hpp"
#include "chimp/search/search.hpp"

namespace sc::chimp::search {

// Names of the meta-constraint groups, for PlannerOptions::order.
//   statevars  one state-variable scheduler per (StateVariable, value), declaration order
//   resources  one reusable-resource scheduler per Resource, declaration order
//   guess      guess-ordering (only with guess_ordering)
//   moveduration  move-duration (only with a table)
//   routes     DWR route planning (only with route_planning)
//   htn        HTN decomposition
std::vector<std::string> default_order();

struct PlannerOptions {
  bool htn_unification = false;
  bool guess_ordering = false;
  bool route_planning = false;
  std::optional<meta::MoveDurationTable> move_durations;
  heuristics::ValueOrdering ordering;
  Time horizon = 3'600'000;
  SearchLimits limits;
  std::vector<std::string> order = default_order();
  bool trace = false;  // every meta-value tried, to stderr
  // The HTN look-ahead (meta/htn_lookahead.hpp); off only to measure what it saves, since
  // it never changes the plan found.
  bool lookahead = true;
  // The HTN forward check (meta/htn_supply.hpp); like the look-ahead it never changes the plan.
  bool forward_check = true;
  // Branching on a ready task that can gain no meta-value first (meta/htn_meta_constraint.hpp);
  // needs the forward check. Off only to compare: it may change which plan is found first.
  bool fixed_task_first = true;
  // Interchangeable precondition supports merged (meta/htn_symmetry.hpp); never changes the plan.
  bool merge_supports = true;
  // The forward check's probe (meta/htn_meta_constraint.hpp HtnOptions::probe_limit); never changes the plan.
  size_t probe_limit = 4;
  // Leave out values whose support ended too early (HtnOptions::drop_ended_supports): they would be rejected.
  bool drop_ended_supports = true;
  // The search's refutation memo (search.hpp); it never changes the plan either.
  bool refutation_memo = true;
  // Conflict-directed backjumping (search.hpp); it may change the first plan found. Off by
  // default: it plans race-g4-s1 without guess-ordering (347 meta-values instead of a 10 s
  // timeout) but costs CPU in the thesis configuration (race-g8-s1 1.29 s against 1.03 s),
  // and the translated restaurant problem move-object-on-tray (--parallel) went from 10.7 s
  // to beyond 30 s.
  bool backjump = false;
  // Restarts (search.hpp): the unit of the runs' budgets of failed nodes (unit x Luby), 0 = no
  // restarts. On by default, with a first run of first_run_budget failed nodes: every CHIMP
  // oracle row and every thesis-configuration campaign problem plans within it (at most 137
  // failed nodes), so their plans are those of the search without restarts
  // (docs/evaluation/chimp-search-speed.md, "Restarts by default").
  uint64_t restart_unit = 16;
  // With restarts, every fourth run plans the top-level tasks one after another, in creation
  // order and then in seeded orders (search.hpp); off to compare with tie-break-only restarts.
  bool serial_goal_runs = true;
  // With restarts, the first run's budget of failed nodes when larger than restart_unit
  // (0: restart_unit, Luby's first term).
  uint64_t first_run_budget = 256;
};

class Planner {
 public:
  // Throws sc::Error for options that do not fit the domain (unknown order names).
  Planner(const Domain& domain, const Problem& problem, PlannerOptions options);
  bool plan();
  // Adds a goal task `name(args)` (ground, by symbol) to the network; plan() again to merge it.
  network::FluentId insert_task(SymbolId name, const std::vector<SymbolId>& args);
  // The same from text "name(a b c)"; throws sc::Error for unknown names.
  network::FluentId insert_task(const std::string& text);
  // Adds a second problem's fluents, tasks, constraints and orderings to the network (its
  // symbols must be symbols of the first problem); plan() again to merge them.
  void insert_problem(const Problem& extra);

  [[nodiscard]] const network::Network& network() const { return *net_; }
  [[nodiscard]] const MetaSearch& search() const { return *search_; }
  [[nodiscard]] const meta::CompiledDomain& compiled() const { return compiled_; }
  [[nodiscard]] const Domain& domain() const { return domain_; }
  [[nodiscard]] const Problem& problem() const { return problem_; }
  [[nodiscard]] double last_plan_seconds() const { return last_seconds_; }
  [[nodiscard]] bool initial_state_consistent() const { return initial_consistent_; }

 private:
  // Adds a problem's content; false if its constraints are inconsistent with the network.
  bool add_problem(const Problem& problem);
  void add_state_fluent_usages(network::FluentId f);
  std::vector<std::unique_ptr<MetaConstraint>> build_constraints();

  const Domain& domain_;
  const Problem& problem_;
  PlannerOptions options_;
  meta::CompiledDomain compiled_;
  std::unique_ptr<network::Network> net_;
  std::unique_ptr<MetaSearch> search_;
  bool initial_consistent_ = true;
  double last_seconds_ = 0;
};

}  // namespace sc::chimp::search
