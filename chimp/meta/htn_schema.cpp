#include "chimp/meta/htn_schema.hpp"

#include <algorithm>
#include <set>

namespace sc::chimp::meta {
namespace {

std::vector<SymbolId> sorted_unique(std::vector<SymbolId> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::vector<SymbolId> intersect(const std::vector<SymbolId>& a, const std::vector<SymbolId>& b) {
  std::vector<SymbolId> out;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

std::vector<SymbolId> restriction_symbols(const ValueRestriction& r, const Problem& problem) {
  if (!r.by_type()) return sorted_unique(r.symbols);
  std::vector<SymbolId> out;
  for (SymbolId type : r.symbols) {
    const auto& inst = problem.instances_of(type);
    out.insert(out.end(), inst.begin(), inst.end());
  }
  return sorted_unique(std::move(out));
}

CompiledElement compile_element(const LocalFluent& local, const Schema& schema, ElementRef ref,
                                const Domain& domain) {
  CompiledElement e;
  e.predicate = local.fluent.predicate;
  e.args = local.fluent.args;
  e.has_explicit = std::any_of(schema.temporal.begin(), schema.temporal.end(), [&](const TemporalConstraint& c) {
    return c.from != c.to && ((c.from == ref && c.to.kind == ElementRef::Kind::Task) ||
                              (c.to == ref && c.from.kind == ElementRef::Kind::Task));
  });
  e.primitive = domain.is_operator_name(e.predicate);
  return e;
}

CompiledSchema compile_schema(const Schema& schema, int32_t index, const Domain& domain, const Problem& problem) {
  CompiledSchema c;
  c.source = &schema;
  c.is_operator = schema.is_operator;
  c.index = index;
  c.weight = schema.weight;
  c.task = schema.head.predicate;
  c.head = schema.head.args;
  c.variables.resize(schema.variables.size());
  for (const ValueRestriction& r : schema.restrictions) {
    VariableRestriction& v = c.variables.at(r.variable);
    std::vector<SymbolId> symbols = restriction_symbols(r, problem);
    if (r.negated()) {
      v.excluded = sorted_unique([&] {
        auto all = v.excluded;
        all.insert(all.end(), symbols.begin(), symbols.end());
        return all;
      }());
    } else {
      v.allowed = v.allowed ? intersect(*v.allowed, symbols) : symbols;
    }
  }
  for (uint32_t i = 0; i < schema.preconditions.size(); ++i) {
    c.preconditions.push_back(
        compile_element(schema.preconditions[i], schema, {ElementRef::Kind::Precondition, i}, domain));
  }
  for (uint32_t k : schema.negative_effects) c.preconditions.at(k).deleted = true;
  const auto& outs = schema.is_operator ? schema.effects : schema.subtasks;
  ElementRef::Kind out_kind = schema.is_operator ? ElementRef::Kind::Effect : ElementRef::Kind::Subtask;
  for (uint32_t i = 0; i < outs.size(); ++i) {
    c.outputs.push_back(compile_element(outs[i], schema, {out_kind, i}, domain));
  }
  for (const TemporalConstraint& t : schema.temporal) {
    c.relations.push_back({make_relation(t.relation, t.bounds, t.loc), t.from, t.to});
  }
  for (const Ordering& o : schema.orderings) c.orderings.emplace_back(o.first, o.second);
  for (const VarDifferent& d : schema.differences) c.differences.emplace_back(d.first, d.second);
  c.usages = schema.resource_usages;
  return c;
}

void collect_terms(const std::vector<Term>& terms, std::set<SymbolId>& out) {
  for (const Term& t : terms) {
    if (t.kind == Term::Kind::Constant) out.insert(t.id);
  }
}

}  // namespace

SchemaNetwork schema_network(const CompiledSchema& schema, Time horizon) {
  SchemaNetwork n{Stn(horizon), {}, {}, {}, true};
  Stn& stn = n.stn;
  n.task = add_interval(stn);
  for (size_t k = 0; k < schema.preconditions.size(); ++k) n.preconditions.push_back(add_interval(stn));
  for (size_t k = 0; k < schema.outputs.size(); ++k) n.outputs.push_back(add_interval(stn));
  auto element = [&](ElementRef ref) {
    switch (ref.kind) {
      case ElementRef::Kind::Task: return n.task;
      case ElementRef::Kind::Precondition: return n.preconditions[ref.index];
      default: return n.outputs[ref.index];
    }
  };
  auto relation = [](Relation r) { return make_relation(r, {}); };
  bool& consistent = n.consistent;
  for (size_t k = 0; k < schema.preconditions.size(); ++k) {
    const CompiledElement& p = schema.preconditions[k];
    if (p.has_explicit) continue;
    consistent = consistent &&
                 post(stn, relation(Relation::MeetsOrOverlapsOrFinishedByOrContains), n.preconditions[k], n.task);
    if (schema.is_operator && p.deleted) {
      consistent = consistent && post(stn, relation(Relation::OverlappedBy), n.task, n.preconditions[k]);
    }
  }
  for (size_t k = 0; k < schema.outputs.size(); ++k) {
    if (schema.outputs[k].has_explicit) continue;
    consistent = consistent && (schema.is_operator ? post(stn, relation(Relation::Overlaps), n.task, n.outputs[k])
                                                   : post(stn, relation(Relation::DuringOrEqualsOrStartsOrFinishes),
                                                          n.outputs[k], n.task));
  }
  for (const LocalRelation& r : schema.relations) {
    consistent = consistent && post(stn, r.relation, element(r.from), element(r.to));
  }
  return n;
}

CompiledDomain compile_domain(const Domain& domain, const Problem& problem) {
  CompiledDomain out;
  out.domain = &domain;
  for (size_t i = 0; i < domain.operators.size(); ++i) {
    out.schemas.push_back(compile_schema(domain.operators[i], static_cast<int32_t>(i), domain, problem));
  }
  for (size_t i = 0; i < domain.methods.size(); ++i) {
    out.schemas.push_back(compile_schema(domain.methods[i], static_cast<int32_t>(i), domain, problem));
  }
  out.schemas_by_task.resize(domain.symbols->size());
  for (size_t i = 0; i < out.schemas.size(); ++i) {
    out.schemas_by_task[out.schemas[i].task].push_back(static_cast<uint32_t>(i));
  }
  std::set<SymbolId> added;  // predicates some operator adds
  for (const CompiledSchema& s : out.schemas) {
    if (!s.is_operator) continue;
    for (const CompiledElement& e : s.outputs) added.insert(e.predicate);
  }
  out.static_preconditions_by_task.assign(domain.symbols->size(), false);
  for (SymbolId task = 0; task < out.schemas_by_task.size(); ++task) {
    const auto& schemas = out.schemas_by_task[task];
    out.static_preconditions_by_task[task] =
        !schemas.empty() && std::all_of(schemas.begin(), schemas.end(), [&](uint32_t i) {
          const auto& pre = out.schemas[i].preconditions;
          return std::none_of(pre.begin(), pre.end(), [&](const CompiledElement& e) { return added.count(e.predicate); });
        });
  }
  out.implied_duration_by_task.resize(domain.symbols->size());
  for (SymbolId task = 0; task < out.schemas_by_task.size(); ++task) {
    if (out.schemas_by_task[task].empty()) continue;
    Bounds implied{kInf, 0};  // lo = min over schemas, hi = max over schemas
    for (uint32_t i : out.schemas_by_task[task]) {
      Bounds own{0, kInf};  // lo = max over the schema's Duration constraints, hi = min
      for (const LocalRelation& r : out.schemas[i].relations) {
        if (r.relation.relation != Relation::Duration || r.from.kind != ElementRef::Kind::Task ||
            r.to.kind != ElementRef::Kind::Task) {
          continue;
        }
        own.lo = std::max(own.lo, r.relation.bounds[0].lo);
        own.hi = std::min(own.hi, r.relation.bounds[0].hi);
      }
      implied.lo = std::min(implied.lo, own.lo);
      implied.hi = std::max(implied.hi, own.hi);
    }
    if (implied.lo <= implied.hi && (implied.lo > 0 || implied.hi < kInf)) {
      out.implied_duration_by_task[task] = make_relation(Relation::Duration, {&implied, 1});
    }
  }
  std::set<SymbolId> universe(problem.argument_symbols.begin(), problem.argument_symbols.end());
  for (const CompiledSchema& s : out.schemas) {
    collect_terms(s.head, universe);
    for (const auto& e : s.preconditions) collect_terms(e.args, universe);
    for (const auto& e : s.outputs) collect_terms(e.args, universe);
    for (const auto& v : s.variables) {
      if (v.allowed) universe.insert(v.allowed->begin(), v.allowed->end());
      universe.insert(v.excluded.begin(), v.excluded.end());
    }
  }
  for (const GroundFluent& f : problem.fluents) universe.insert(f.args.begin(), f.args.end());
  for (const GroundFluent& f : problem.tasks) {
    for (size_t i = 0; i < f.args.size(); ++i) {
      if (std::find(f.variable_args.begin(), f.variable_args.end(), i) == f.variable_args.end()) universe.insert(f.args[i]);
    }
  }
  for (const StateVariable& sv : domain.state_variables) universe.insert(sv.values.begin(), sv.values.end());
  for (const FluentResourceUsage& u : domain.fluent_resource_usages) {
    for (const ParamFilter& p : u.params) universe.insert(p.value);
  }
  out.universe.assign(universe.begin(), universe.end());
  return out;
}

}  // namespace sc::chimp::meta
