#include "chimp/network/network.hpp"

#include <fmt/format.h>

#include <array>

namespace sc::chimp::network {

std::string_view causal_name(Causal kind) {
  static constexpr std::array<std::string_view, kCausalKinds> kNames{
      "dc", "pre", "opens", "closes", "planned", "ordering", "matches", "moveduration"};
  return kNames[static_cast<size_t>(kind)];
}

Network::Network(std::shared_ptr<const SymbolTable> symbols, std::vector<SymbolId> universe, Time horizon)
    : symbols_(std::move(symbols)), universe_(std::move(universe)), symbolic_(symbols_->size()), stn_(horizon) {
  // Constants exist before the first checkpoint, so that no rollback can remove them.
  constants_.assign(symbols_->size(), kNoVar);
  for (SymbolId s : universe_) {
    if (constants_[s] == kNoVar) constants_[s] = *symbolic_.add_variable(std::span<const SymbolId>(&s, 1));
  }
}

VarId Network::new_variable() { return *symbolic_.add_variable(universe_); }

VarId Network::constant(SymbolId symbol) {
  if (symbol >= constants_.size() || constants_[symbol] == kNoVar) {
    throw std::logic_error(fmt::format("symbol '{}' is outside the planning universe", symbols_->name(symbol)));
  }
  return constants_[symbol];
}

bool Network::restrict_to(VarId var, std::span<const SymbolId> values) {
  ++counters_.symbolic_constraints;
  return symbolic_.restrict_to(var, values) || fail();
}

bool Network::exclude(VarId var, std::span<const SymbolId> values) {
  ++counters_.symbolic_constraints;
  return symbolic_.exclude(var, values) || fail();
}

bool Network::equal(VarId a, VarId b) {
  if (a == b) return true;
  ++counters_.symbolic_constraints;
  return symbolic_.add_equal(a, b) || fail();
}

bool Network::different(VarId a, VarId b) {
  ++counters_.symbolic_constraints;
  return (a != b && symbolic_.add_different(a, b)) || fail();
}

std::optional<SymbolId> Network::value(VarId var) const { return symbolic_.value(var); }

bool Network::can_equal(VarId a, VarId b) const {
  if (a == b) return true;
  if (auto v = symbolic_.value(a)) return symbolic_.contains(b, *v);
  if (auto v = symbolic_.value(b)) return symbolic_.contains(a, *v);
  for (SymbolId s : symbolic_.values(a)) {
    if (symbolic_.contains(b, s)) return true;
  }
  return false;
}

bool Network::can_unify(FluentId a, FluentId b) const {
  const Fluent& fa = fluent(a);
  const Fluent& fb = fluent(b);
  if (fa.predicate != fb.predicate || fa.args.size() != fb.args.size()) return false;
  for (size_t i = 0; i < fa.args.size(); ++i) {
    if (!can_equal(fa.args[i], fb.args[i])) return false;
  }
  return true;
}

std::string Network::show(VarId var) const {
  if (auto v = symbolic_.value(var)) return symbols_->name(*v);
  std::string out = "{";
  for (SymbolId s : symbolic_.values(var)) {
    if (out.size() > 1) out += '|';
    out += symbols_->name(s);
  }
  return out + "}";
}

FluentId Network::add_fluent(FluentKind kind, SymbolId predicate, std::vector<VarId> args) {
  Interval interval = add_interval(stn_);
  Fluent f;
  f.kind = kind;
  f.predicate = predicate;
  f.args = std::move(args);
  f.start = interval.start;
  f.end = interval.end;
  fluents_.push_back(std::move(f));
  return static_cast<FluentId>(fluents_.size() - 1);
}

std::string Network::show(FluentId id) const {
  const Fluent& f = fluent(id);
  std::string out = symbols_->name(f.predicate) + "(";
  for (size_t i = 0; i < f.args.size(); ++i) {
    if (i > 0) out += ' ';
    out += show(f.args[i]);
  }
  return out + ")";
}

bool Network::relate(Relation relation, std::span<const Bounds> bounds, FluentId from, FluentId to) {
  return relate(make_relation(relation, bounds), from, to);
}

bool Network::relate(const TemporalRelation& relation, FluentId from, FluentId to) {
  ++counters_.temporal_constraints;
  posted_.push_back({relation, from, to});
  return post(stn_, relation, interval(from), interval(to)) || fail_temporal();
}

void Network::add_dc(FluentId parent, FluentId child) {
  links_.push_back({Causal::Dc, parent, child});
  Fluent& c = mutable_fluent(child);
  c.parent = parent;
  c.depth = fluent(parent).depth + 1;
  record(parent, Field::Children, static_cast<int32_t>(fluent(parent).children.size()));
  mutable_fluent(parent).children.push_back(child);
}

void Network::add_pre(FluentId state, FluentId task) {
  links_.push_back({Causal::Pre, state, task});
  record(task, Field::Preconditions, static_cast<int32_t>(fluent(task).preconditions.size()));
  mutable_fluent(task).preconditions.push_back(state);
}

void Network::add_opens(FluentId action, FluentId state) {
  links_.push_back({Causal::Opens, action, state});
  mutable_fluent(state).opened_by = action;  // `state` is new: truncation undoes this
}

void Network::add_closes(FluentId action, FluentId state) {
  links_.push_back({Causal::Closes, action, state});
  record(state, Field::ClosedBy, fluent(state).closed_by);
  mutable_fluent(state).closed_by = action;
}

void Network::add_ordering(FluentId first, FluentId second) {
  links_.push_back({Causal::Ordering, first, second});
  record(first, Field::Successors, static_cast<int32_t>(fluent(first).successors.size()));
  mutable_fluent(first).successors.push_back(second);
  record(second, Field::Predecessors, static_cast<int32_t>(fluent(second).predecessors.size()));
  mutable_fluent(second).predecessors.push_back(first);
}

void Network::add_matches(FluentId task, FluentId planned_task) {
  links_.push_back({Causal::Matches, task, planned_task});
  record(task, Field::Matched, fluent(task).matched);
  mutable_fluent(task).matched = planned_task;
}

void Network::add_move_duration(FluentId action) {
  links_.push_back({Causal::MoveDuration, action, action});
  record(action, Field::MoveDuration, fluent(action).move_duration ? 1 : 0);
  mutable_fluent(action).move_duration = true;
}

void Network::set_planned(FluentId task, PlannedBy how, int32_t schema) {
  links_.push_back({Causal::Planned, task, task});
  record(task, Field::PlannedBy, static_cast<int32_t>(fluent(task).planned_by));
  record(task, Field::Schema, fluent(task).schema);
  Fluent& f = mutable_fluent(task);
  f.planned_by = how;
  f.schema = schema;
}

void Network::add_usage(Usage usage) {
  // A usage whose filter asks for a value its argument can no longer take never applies in
  // this branch (domains only shrink until a rollback, which removes the usage too); every
  // reader skips it anyway, so it is not stored.
  const Fluent& f = fluent(usage.fluent);
  for (const ParamFilter& p : usage.params)
    if (p.position == 0 || p.position > f.args.size() || !symbolic_.contains(f.args[p.position - 1], p.value)) return;
  if (usage.resource >= usages_by_resource_.size()) usages_by_resource_.resize(usage.resource + 1);
  usages_by_resource_[usage.resource].push_back(static_cast<uint32_t>(usages_.size()));
  usages_.push_back(std::move(usage));
}

std::span<const uint32_t> Network::usages_of(ResourceId resource) const {
  if (resource >= usages_by_resource_.size()) return {};
  return usages_by_resource_[resource];
}

bool Network::usage_applies(const Usage& usage) const {
  const Fluent& f = fluent(usage.fluent);
  for (const ParamFilter& p : usage.params) {
    if (p.position == 0 || p.position > f.args.size()) return false;
    std::optional<SymbolId> v = symbolic_.value(f.args[p.position - 1]);
    if (!v || *v != p.value) return false;
  }
  return true;
}

Checkpoint Network::checkpoint() const {
  return {fluents_.size(), links_.size(), usages_.size(), trail_.size(), posted_.size(),
          stn_.checkpoint(), symbolic_.checkpoint(), consistent_};
}

void Network::rollback(const Checkpoint& mark) {
  ++counters_.rollbacks;
  while (trail_.size() > mark.trail) {
    TrailEntry e = trail_.back();
    trail_.pop_back();
    Fluent& f = mutable_fluent(e.fluent);
    auto size = static_cast<size_t>(e.old_value);
    switch (e.field) {
      case Field::PlannedBy: f.planned_by = static_cast<PlannedBy>(e.old_value); break;
      case Field::Schema: f.schema = e.old_value; break;
      case Field::ClosedBy: f.closed_by = e.old_value; break;
      case Field::Matched: f.matched = e.old_value; break;
      case Field::MoveDuration: f.move_duration = e.old_value != 0; break;
      case Field::Predecessors: f.predecessors.resize(size); break;
      case Field::Successors: f.successors.resize(size); break;
      case Field::Children: f.children.resize(size); break;
      case Field::Preconditions: f.preconditions.resize(size); break;
    }
  }
  fluents_.resize(mark.fluents);
  links_.resize(mark.links);
  // Usages are added in order, so each removed one is the last of its resource's list.
  while (usages_.size() > mark.usages) {
    usages_by_resource_[usages_.back().resource].pop_back();
    usages_.pop_back();
  }
  posted_.resize(mark.posted);
  stn_.rollback(mark.temporal);
  symbolic_.rollback(mark.symbolic);
  consistent_ = mark.consistent;
}

bool Network::fail() {
  if (consistent_ && explain_) failure_ = {};
  consistent_ = false;
  ++counters_.failures;
  return false;
}

bool Network::fail_temporal() {
  if (consistent_ && explain_) {
    std::span<const uint32_t> cycle = stn_.last_conflict();
    failure_ = {true, {cycle.begin(), cycle.end()}};
    consistent_ = false;
    ++counters_.failures;
    return false;
  }
  return fail();
}

}  // namespace sc::chimp::network
