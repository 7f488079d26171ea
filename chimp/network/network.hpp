#pragma once
// The CHIMP constraint network (thesis Def. 5.2): fluents (state fluents and task fluents,
// Def. 5.1) whose arguments are finite-domain symbolic variables and whose intervals are
// pairs of time points in one STN, plus the causal constraints of §5.1.4 (dc, pre, opens,
// closes, planned, ordering, matches, moveduration) and resource usages.
//
// A causal constraint is a multi-constraint: posting it records the causal link and updates
// the fluents' planning state; the temporal and symbolic parts are posted separately by the
// meta-constraint that creates it, all between one checkpoint and the next. rollback()
// removes everything added since a checkpoint atomically: fluents and links are truncated,
// fluent fields changed since then are restored from a trail, and the temporal and symbolic
// networks roll back their own trails.
//
// Once a temporal or symbolic addition fails the network is marked inconsistent; the search
// then rolls back. Nothing is ever removed from the middle.
//
// Limits: the search installs its limit check with set_poll(); the STN runs it during
// propagation and meta-constraints tick() in their loops over fluents and candidates.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "chimp/model/domain.hpp"
#include "chimp/model/relation.hpp"
#include "chimp/symbolic/symbolic_network.hpp"
#include "chimp/temporal/allen.hpp"
#include "chimp/temporal/stn.hpp"

namespace sc::chimp::network {

using FluentId = int32_t;
using sc::chimp::VarId;
inline constexpr FluentId kNoFluent = -1;
inline constexpr VarId kNoVar = ~VarId{0};

enum class FluentKind : uint8_t { State, Primitive, Compound };

enum class Causal : uint8_t { Dc, Pre, Opens, Closes, Planned, Ordering, Matches, MoveDuration };
inline constexpr int kCausalKinds = 8;
[[nodiscard]] std::string_view causal_name(Causal kind);

// How a task fluent was planned.
enum class PlannedBy : uint8_t { Nothing, Schema, Unification, RoutePlanning };

struct Fluent {
  FluentKind kind = FluentKind::State;
  SymbolId predicate = 0;
  std::vector<VarId> args;
  PointId start = 0;
  PointId end = 0;
  // Planning state (tasks): changed only through Network, so that rollback restores it.
  PlannedBy planned_by = PlannedBy::Nothing;
  int32_t schema = -1;        // operator index (primitive) or method index (compound)
  int32_t depth = 0;          // 0 for goal tasks, parent's depth + 1 for subtasks
  FluentId parent = kNoFluent;      // dc: the task this one is a subtask of
  FluentId closed_by = kNoFluent;   // state fluents: the action that ends it
  FluentId opened_by = kNoFluent;   // state fluents: the action that created it
  FluentId matched = kNoFluent;     // matches: the planned task this one is unified with
  bool move_duration = false;       // moveduration posted
  std::vector<FluentId> predecessors;   // ordering: must be planned before this one
  std::vector<FluentId> successors;
  std::vector<FluentId> children;       // dc targets, in creation order
  std::vector<FluentId> preconditions;  // pre sources, in schema order

  [[nodiscard]] bool is_task() const { return kind != FluentKind::State; }
  [[nodiscard]] bool planned() const { return planned_by != PlannedBy::Nothing; }
};

struct CausalLink {
  Causal kind;
  FluentId from;
  FluentId to;
};

// A resource usage attached to a fluent; applies only while every Param filter holds.
struct Usage {
  FluentId fluent = kNoFluent;
  ResourceId resource = 0;
  int64_t amount = 0;
  std::vector<ParamFilter> params;
};

struct Checkpoint {
  size_t fluents = 0;
  size_t links = 0;
  size_t usages = 0;
  size_t trail = 0;
  size_t posted = 0;
  Stn::Checkpoint temporal;
  SymbolicNetwork::Checkpoint symbolic;
  bool consistent = true;
};

struct NetworkCounters {
  uint64_t temporal_constraints = 0;  // interval constraints posted
  uint64_t symbolic_constraints = 0;  // =, !=, in, not-in posted
  uint64_t failures = 0;              // additions refused
  uint64_t rollbacks = 0;
};

class Network {
 public:
  Network(std::shared_ptr<const SymbolTable> symbols, std::vector<SymbolId> universe, Time horizon);

  // --- symbolic variables -------------------------------------------------------------
  VarId new_variable();            // domain: the whole universe
  VarId constant(SymbolId symbol);  // a variable fixed to `symbol` (shared per symbol)
  bool restrict_to(VarId var, std::span<const SymbolId> symbols);
  bool exclude(VarId var, std::span<const SymbolId> symbols);
  bool equal(VarId a, VarId b);
  bool different(VarId a, VarId b);
  [[nodiscard]] const SymbolicNetwork& symbolic() const { return symbolic_; }
  // Same predicate, same arity and every pair of arguments can still be equal.
  [[nodiscard]] bool can_unify(FluentId a, FluentId b) const;
  [[nodiscard]] bool can_equal(VarId a, VarId b) const;
  [[nodiscard]] std::optional<SymbolId> value(VarId var) const;  // if the domain is a singleton
  [[nodiscard]] std::string show(VarId var) const;                 // the value, or "{a|b|...}"

  // --- fluents ------------------------------------------------------------------------
  FluentId add_fluent(FluentKind kind, SymbolId predicate, std::vector<VarId> args);
  [[nodiscard]] const Fluent& fluent(FluentId id) const { return fluents_[static_cast<size_t>(id)]; }
  [[nodiscard]] size_t fluent_count() const { return fluents_.size(); }
  [[nodiscard]] std::string show(FluentId id) const;  // P(a b ?{c|d})

  // --- temporal -----------------------------------------------------------------------
  // relation(from, to) with the given bounds (empty = defaults); unary relations ignore `to`.
  bool relate(Relation relation, std::span<const Bounds> bounds, FluentId from, FluentId to);
  bool relate(const TemporalRelation& relation, FluentId from, FluentId to);
  bool unary(Relation relation, std::span<const Bounds> bounds, FluentId fluent) {
    return relate(relation, bounds, fluent, fluent);
  }
  [[nodiscard]] Interval interval(FluentId f) const { return {fluent(f).start, fluent(f).end}; }
  [[nodiscard]] Time est(FluentId f) const { return stn_.earliest(fluent(f).start); }
  [[nodiscard]] Time lst(FluentId f) const { return stn_.latest(fluent(f).start); }
  [[nodiscard]] Time eet(FluentId f) const { return stn_.earliest(fluent(f).end); }
  [[nodiscard]] Time let(FluentId f) const { return stn_.latest(fluent(f).end); }
  [[nodiscard]] Time horizon() const { return stn_.horizon(); }
  [[nodiscard]] const Stn& temporal() const { return stn_; }

  // --- causal constraints ---------------------------------------------------------------
  void add_dc(FluentId parent, FluentId child);
  void add_pre(FluentId state, FluentId task);
  void add_opens(FluentId action, FluentId state);
  void add_closes(FluentId action, FluentId state);
  void add_ordering(FluentId first, FluentId second);
  void add_matches(FluentId task, FluentId planned_task);
  void add_move_duration(FluentId action);
  void set_planned(FluentId task, PlannedBy how, int32_t schema);
  void add_usage(Usage usage);
  [[nodiscard]] std::span<const CausalLink> links() const { return links_; }
  [[nodiscard]] std::span<const Usage> usages() const { return usages_; }
  // Indices into usages() of the usages of one resource, in the order they were added: a
  // resource's scheduler reads only its own (a translated domain has thousands of
  // resources, one per excluded constant).
  [[nodiscard]] std::span<const uint32_t> usages_of(ResourceId resource) const;
  // True if every Param filter of `usage` holds (the filtered arguments are ground and equal).
  [[nodiscard]] bool usage_applies(const Usage& usage) const;

  // --- checkpoints ----------------------------------------------------------------------
  [[nodiscard]] Checkpoint checkpoint() const;
  void rollback(const Checkpoint& mark);
  [[nodiscard]] bool consistent() const { return consistent_; }
  // Why the network became inconsistent, when explanations are on (set_explain): the first
  // failure since the last consistent state. `temporal`: an STN refusal, `constraints` the
  // indices into temporal().constraints() of its negative cycle (Stn::last_conflict); otherwise
  // (a symbolic domain emptied) nothing finer than "everything" is known.
  struct Failure {
    bool temporal = false;
    std::vector<uint32_t> constraints;
  };
  void set_explain(bool on) {
    explain_ = on;
    stn_.set_explain(on);
  }
  [[nodiscard]] const Failure& failure() const { return failure_; }
  [[nodiscard]] const NetworkCounters& counters() const { return counters_; }
  // The hook (or none) runs every Ticker::kEvery ticks and every Ticker::kEvery points the
  // STN settles; it may throw, leaving the network valid for rollback to earlier checkpoints.
  void set_poll(const std::function<void()>& hook) {
    ticker_.set_hook(hook);
    stn_.set_poll(hook);
  }
  void tick() const { ticker_.tick(); }
  // Extra interval constraints posted since the start, as (relation, from, to) for output.
  struct PostedRelation {
    TemporalRelation relation;
    FluentId from;
    FluentId to;
  };
  [[nodiscard]] std::span<const PostedRelation> posted_relations() const { return posted_; }

  [[nodiscard]] const SymbolTable& symbols() const { return *symbols_; }
  [[nodiscard]] std::span<const SymbolId> universe() const { return universe_; }

 private:
  enum class Field : uint8_t { PlannedBy, Schema, ClosedBy, Matched, MoveDuration, Predecessors,
                               Successors, Children, Preconditions };
  struct TrailEntry {
    FluentId fluent;
    Field field;
    int32_t old_value;  // old value, or old size for vector fields
  };
  void record(FluentId f, Field field, int32_t old_value) { trail_.push_back({f, field, old_value}); }
  Fluent& mutable_fluent(FluentId id) { return fluents_[static_cast<size_t>(id)]; }
  bool fail();
  bool fail_temporal();  // fail() with the STN's explanation

  std::shared_ptr<const SymbolTable> symbols_;
  std::vector<SymbolId> universe_;  // symbols a fresh variable may take
  SymbolicNetwork symbolic_;
  Stn stn_;
  std::vector<Fluent> fluents_;
  std::vector<CausalLink> links_;
  std::vector<Usage> usages_;
  std::vector<std::vector<uint32_t>> usages_by_resource_;
  std::vector<TrailEntry> trail_;
  std::vector<PostedRelation> posted_;
  std::vector<VarId> constants_;    // per SymbolId, or kNoVar
  bool consistent_ = true;
  bool explain_ = false;
  Failure failure_;
  NetworkCounters counters_;
  mutable Ticker ticker_;
};

}  // namespace sc::chimp::network
