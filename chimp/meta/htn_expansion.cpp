// Applying an HTN meta-value: the network part of Alg. 5.1 (lines 9-16 and 20-23).
#include <algorithm>

#include "chimp/meta/htn_meta_constraint.hpp"

namespace sc::chimp::meta {
namespace {

using network::FluentId;
using network::Network;

// The default relations of docs/chimp-model.md §2, used when the schema relates an element to
// the task with no constraint of its own.
const TemporalRelation& default_relation(Relation relation) {
  static const TemporalRelation pre = make_relation(Relation::MeetsOrOverlapsOrFinishedByOrContains, {});
  static const TemporalRelation sub = make_relation(Relation::DuringOrEqualsOrStartsOrFinishes, {});
  static const TemporalRelation opens = make_relation(Relation::Overlaps, {});
  static const TemporalRelation closes = make_relation(Relation::OverlappedBy, {});
  switch (relation) {
    case Relation::MeetsOrOverlapsOrFinishedByOrContains: return pre;
    case Relation::DuringOrEqualsOrStartsOrFinishes: return sub;
    case Relation::Overlaps: return opens;
    default: return closes;
  }
}

struct Expansion {
  Network& net;
  const CompiledDomain& domain;
  const CompiledSchema& schema;
  FluentId task;
  std::span<const FluentId> pre;
  std::vector<VarId> vars;      // per schema variable, kNoVar until bound
  std::vector<FluentId> outs;   // created effects / subtasks

  // Binds `term` at the position holding network variable `x`.
  bool bind(const Term& term, VarId x) {
    if (term.kind == Term::Kind::Constant) {
      return net.restrict_to(x, std::span<const SymbolId>(&term.id, 1));
    }
    if (term.kind != Term::Kind::Variable) return true;  // integer arguments are not modelled
    VarId& v = vars[term.id];
    if (v == network::kNoVar) {
      v = x;
      return true;
    }
    return net.equal(v, x);
  }

  VarId term_var(const Term& term) {
    if (term.kind == Term::Kind::Constant) return net.constant(term.id);
    VarId& v = vars[term.id];
    if (v == network::kNoVar) v = net.new_variable();
    return v;
  }

  FluentId element(ElementRef ref) const {
    switch (ref.kind) {
      case ElementRef::Kind::Task: return task;
      case ElementRef::Kind::Precondition: return pre[ref.index];
      default: return outs[ref.index];
    }
  }

  // The bindings and constraints on the task's arguments and interval and those of the
  // preconditions `keep` accepts (all of them for a full expansion).
  template <typename Keep>
  bool bind_and_link(Keep keep) {
    const network::Fluent& t = net.fluent(task);
    vars.assign(schema.variables.size(), network::kNoVar);
    for (size_t i = 0; i < schema.head.size(); ++i) {
      if (!bind(schema.head[i], t.args[i])) return false;
    }
    for (size_t k = 0; k < schema.preconditions.size(); ++k) {
      if (!keep(k)) continue;
      const auto& args = schema.preconditions[k].args;
      const network::Fluent& f = net.fluent(pre[k]);
      for (size_t i = 0; i < args.size(); ++i) {
        if (!bind(args[i], f.args[i])) return false;
      }
    }
    for (size_t v = 0; v < schema.variables.size(); ++v) {
      const VariableRestriction& r = schema.variables[v];
      if (!r.allowed && r.excluded.empty()) continue;
      VarId x = term_var(Term{Term::Kind::Variable, static_cast<uint32_t>(v), 0});
      if (r.allowed && !net.restrict_to(x, *r.allowed)) return false;
      if (!r.excluded.empty() && !net.exclude(x, r.excluded)) return false;
    }
    for (auto [a, b] : schema.differences) {
      if (!net.different(term_var(Term{Term::Kind::Variable, a, 0}), term_var(Term{Term::Kind::Variable, b, 0}))) {
        return false;
      }
    }
    for (size_t k = 0; k < schema.preconditions.size(); ++k) {
      if (!keep(k)) continue;
      const CompiledElement& p = schema.preconditions[k];
      if (!p.has_explicit && !net.relate(default_relation(Relation::MeetsOrOverlapsOrFinishedByOrContains), pre[k], task)) {
        return false;
      }
      if (schema.is_operator && p.deleted && !p.has_explicit &&
          !net.relate(default_relation(Relation::OverlappedBy), task, pre[k])) {
        return false;
      }
    }
    return true;
  }

  bool run() {
    if (!bind_and_link([](size_t) { return true; })) return false;
    net.set_planned(task, network::PlannedBy::Schema, schema.index);
    for (size_t k = 0; k < schema.preconditions.size(); ++k) {
      net.add_pre(pre[k], task);
      if (schema.is_operator && schema.preconditions[k].deleted) net.add_closes(task, pre[k]);
    }
    return schema.is_operator ? add_effects() : add_subtasks();
  }

  // The part of run() that concerns only the task and precondition `only` (none if it is
  // past the last): its bindings, default relations and the explicit relations among the
  // two. Every constraint it posts, run() posts too (on fresh variables where run() would
  // reuse one bound by another precondition), so whatever rejects the part rejects run().
  bool run_part(size_t only) {
    if (!bind_and_link([only](size_t k) { return k == only; })) return false;
    auto inside = [only](ElementRef ref) {
      return ref.kind == ElementRef::Kind::Task || (ref.kind == ElementRef::Kind::Precondition && ref.index == only);
    };
    for (const LocalRelation& r : schema.relations) {
      if (inside(r.from) && inside(r.to) && !net.relate(r.relation, element(r.from), element(r.to))) return false;
    }
    return true;
  }

  std::vector<VarId> output_args(const CompiledElement& e) {
    std::vector<VarId> args;
    args.reserve(e.args.size());
    for (const Term& term : e.args) args.push_back(term_var(term));
    return args;
  }

  bool add_effects() {
    for (const CompiledElement& e : schema.outputs) {
      FluentId f = net.add_fluent(network::FluentKind::State, e.predicate, output_args(e));
      outs.push_back(f);
      net.add_opens(task, f);
      for (const FluentResourceUsage& u : domain.domain->fluent_resource_usages) {
        if (u.predicate == e.predicate) net.add_usage({f, u.resource, u.amount, u.params});
      }
      if (!e.has_explicit && !net.relate(default_relation(Relation::Overlaps), task, f)) return false;
    }
    return finish();
  }

  bool add_subtasks() {
    for (const CompiledElement& e : schema.outputs) {
      auto kind = e.primitive ? network::FluentKind::Primitive : network::FluentKind::Compound;
      FluentId s = net.add_fluent(kind, e.predicate, output_args(e));
      outs.push_back(s);
      net.add_dc(task, s);
      if (!e.has_explicit && !net.relate(default_relation(Relation::DuringOrEqualsOrStartsOrFinishes), s, task)) {
        return false;
      }
      if (!constrain_new_task(net, domain, s)) return false;
    }
    std::vector<bool> has_successor(outs.size(), false);
    for (auto [a, b] : schema.orderings) {
      net.add_ordering(outs[a], outs[b]);
      has_successor[a] = true;
    }
    // The new subtasks inherit the task's outgoing ordering constraints.
    std::vector<FluentId> successors = net.fluent(task).successors;
    for (size_t j = 0; j < outs.size(); ++j) {
      if (has_successor[j]) continue;
      for (FluentId succ : successors) net.add_ordering(outs[j], succ);
    }
    return finish();
  }

  bool finish() {
    for (const LocalRelation& r : schema.relations) {
      if (!net.relate(r.relation, element(r.from), element(r.to))) return false;
    }
    for (const ResourceUsage& u : schema.usages) net.add_usage({task, u.resource, u.amount, u.params});
    return true;
  }
};

}  // namespace

bool expand_task(Network& net, const CompiledDomain& domain, const CompiledSchema& schema, FluentId task,
                 std::span<const FluentId> preconditions) {
  Expansion e{net, domain, schema, task, preconditions, {}, {}};
  return e.run();
}

bool expand_task_part(Network& net, const CompiledDomain& domain, const CompiledSchema& schema, FluentId task,
                      std::span<const FluentId> preconditions, size_t only) {
  Expansion e{net, domain, schema, task, preconditions, {}, {}};
  return e.run_part(only);
}

bool constrain_new_task(Network& net, const CompiledDomain& domain, FluentId task) {
  SymbolId name = net.fluent(task).predicate;
  if (name >= domain.implied_duration_by_task.size() || !domain.implied_duration_by_task[name]) return true;
  return net.relate(*domain.implied_duration_by_task[name], task, task);
}

bool unify_task(Network& net, FluentId task, FluentId target) {
  net.add_matches(task, target);
  net.set_planned(task, network::PlannedBy::Unification, -1);
  const auto& a = net.fluent(task).args;
  const auto& b = net.fluent(target).args;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!net.equal(a[i], b[i])) return false;
  }
  return net.relate(Relation::Equals, {}, task, target);
}

}  // namespace sc::chimp::meta
