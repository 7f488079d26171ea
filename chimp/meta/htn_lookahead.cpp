#include "chimp/meta/htn_lookahead.hpp"

#include <algorithm>
#include <deque>

namespace sc::chimp::meta {
namespace {

using network::FluentId;
using network::kNoFluent;
using Values = std::optional<std::vector<SymbolId>>;

// Past these sizes the analysis stops and assumes every task may still be planned.
constexpr size_t kMaxPatterns = 4000;
constexpr int kMaxRounds = 16;

Values intersect(const Values& a, const Values& b) {
  if (!a) return b;
  if (!b) return a;
  std::vector<SymbolId> out;
  std::set_intersection(a->begin(), a->end(), b->begin(), b->end(), std::back_inserter(out));
  return out;
}

void unite(Values& acc, const Values& v, bool& first) {
  if (first) {
    acc = v;
    first = false;
    return;
  }
  if (!acc) return;
  if (!v) {
    acc.reset();
    return;
  }
  std::vector<SymbolId> out;
  std::set_union(acc->begin(), acc->end(), v->begin(), v->end(), std::back_inserter(out));
  acc = std::move(out);
}

bool empty(const Values& v) { return v && v->empty(); }

bool contains(const Values& v, SymbolId s) { return !v || std::binary_search(v->begin(), v->end(), s); }

bool overlaps(const Values& a, const Values& b) {
  if (!a || !b) return !empty(a) && !empty(b);
  auto i = a->begin();
  auto j = b->begin();
  while (i != a->end() && j != b->end()) {
    if (*i == *j) return true;
    if (*i < *j) {
      ++i;
    } else {
      ++j;
    }
  }
  return false;
}

Values term_values(const Term& term, const std::vector<Values>& vars) {
  if (term.kind == Term::Kind::Constant) return std::vector<SymbolId>{term.id};
  if (term.kind == Term::Kind::Variable) return vars[term.id];
  return std::nullopt;
}

}  // namespace

HtnLookahead::HtnLookahead(const network::Network& net, const CompiledDomain& domain, bool unification,
                           std::span<const SymbolId> planned_elsewhere)
    : net_(net), domain_(domain), unification_(unification),
      planned_elsewhere_(planned_elsewhere.begin(), planned_elsewhere.end()) {
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto f = static_cast<FluentId>(i);
    if (net.fluent(f).kind == network::FluentKind::State) state_by_predicate_[net.fluent(f).predicate].push_back({f, pattern_of(f)});
  }
  run_fixpoint();
}

HtnLookahead::Values HtnLookahead::values_of(VarId var) const {
  if (auto v = net_.value(var)) return std::vector<SymbolId>{*v};
  std::vector<SymbolId> all = net_.symbolic().values(var);
  if (all.size() >= net_.universe().size()) return std::nullopt;
  return all;
}

HtnLookahead::Pattern HtnLookahead::pattern_of(FluentId fluent) const {
  const network::Fluent& f = net_.fluent(fluent);
  Pattern p{f.predicate, {}};
  p.args.reserve(f.args.size());
  for (VarId a : f.args) p.args.push_back(values_of(a));
  return p;
}

bool HtnLookahead::supported(const CompiledSchema& schema, const CompiledElement& pre, std::vector<Values>& vars,
                             FluentId root) const {
  std::vector<Values> acc(pre.args.size());
  bool first = true;
  auto consider = [&](const std::vector<Values>& args) {
    for (size_t i = 0; i < pre.args.size(); ++i) {
      const Term& t = pre.args[i];
      if (t.kind == Term::Kind::Constant && !contains(args[i], t.id)) return;
      if (t.kind == Term::Kind::Variable && !overlaps(vars[t.id], args[i])) return;
    }
    bool was_first = first;
    for (size_t i = 0; i < pre.args.size(); ++i) {
      bool f = was_first;
      unite(acc[i], args[i], f);
    }
    first = false;
  };
  if (auto it = state_by_predicate_.find(pre.predicate); it != state_by_predicate_.end()) {
    for (const auto& [f, pattern] : it->second) {
      if (pattern.args.size() != pre.args.size()) continue;
      if (pre.deleted && schema.is_operator && net_.fluent(f).closed_by != kNoFluent) continue;
      if (root != kNoFluent && !(net_.est(f) < net_.lst(root) && net_.let(f) >= net_.est(root))) continue;
      consider(pattern.args);
    }
  }
  if (auto it = atoms_by_predicate_.find(pre.predicate); it != atoms_by_predicate_.end()) {
    for (const Pattern* atom : it->second) {
      if (atom->args.size() == pre.args.size()) consider(atom->args);
    }
  }
  if (first) return false;  // no support at all
  for (size_t i = 0; i < pre.args.size(); ++i) {
    const Term& t = pre.args[i];
    if (t.kind != Term::Kind::Variable) continue;
    vars[t.id] = intersect(vars[t.id], acc[i]);
    if (empty(vars[t.id])) return false;
  }
  return true;
}

bool HtnLookahead::expand(const Pattern& task, FluentId root) {
  bool fired = false;
  for (uint32_t s : domain_.schemas_for(task.predicate)) {
    const CompiledSchema& schema = domain_.schemas[s];
    if (schema.head.size() > task.args.size()) continue;
    std::vector<Values> vars(schema.variables.size());
    for (size_t v = 0; v < vars.size(); ++v) {
      if (schema.variables[v].allowed) vars[v] = *schema.variables[v].allowed;
    }
    bool ok = true;
    for (size_t i = 0; i < schema.head.size() && ok; ++i) {
      const Term& t = schema.head[i];
      if (t.kind == Term::Kind::Constant) ok = contains(task.args[i], t.id);
      if (t.kind == Term::Kind::Variable) {
        vars[t.id] = intersect(vars[t.id], task.args[i]);
        ok = !empty(vars[t.id]);
      }
    }
    // Two passes, so that a domain narrowed by a later precondition also narrows the
    // supports of an earlier one.
    for (int pass = 0; pass < 2 && ok; ++pass) {
      for (const CompiledElement& pre : schema.preconditions) {
        if (!(ok = supported(schema, pre, vars, root))) break;
      }
    }
    for (size_t v = 0; v < vars.size() && ok; ++v) {
      const auto& ex = schema.variables[v].excluded;
      if (!vars[v] || ex.empty()) continue;
      std::erase_if(*vars[v], [&](SymbolId x) { return std::binary_search(ex.begin(), ex.end(), x); });
      ok = !vars[v]->empty();
    }
    if (!ok) continue;
    fired = true;
    for (const CompiledElement& e : schema.outputs) {
      Pattern out{e.predicate, {}};
      for (const Term& t : e.args) out.args.push_back(term_values(t, vars));
      if (schema.is_operator) {
        auto [it, fresh] = atoms_.insert(std::move(out));
        if (fresh) {
          atoms_by_predicate_[it->predicate].push_back(&*it);
          added_ = true;
        }
      } else {
        future_tasks_.insert(out);
        if (expanded_.insert(out).second) pending_.push_back(std::move(out));
      }
    }
  }
  return fired;
}

void HtnLookahead::run_fixpoint() {
  std::vector<FluentId> roots;
  for (size_t i = 0; i < net_.fluent_count(); ++i) {
    auto f = static_cast<FluentId>(i);
    if (net_.fluent(f).is_task() && !net_.fluent(f).planned()) roots.push_back(f);
  }
  for (int round = 0; round < kMaxRounds; ++round) {
    added_ = false;
    expanded_.clear();
    fired_.clear();
    for (FluentId root : roots) {
      if (expand(pattern_of(root), root)) fired_.insert(root);
    }
    while (!pending_.empty()) {
      if (expanded_.size() > kMaxPatterns) {
        gave_up_ = true;
        return;
      }
      net_.tick();
      Pattern next = std::move(pending_.back());
      pending_.pop_back();
      expand(next, kNoFluent);
    }
    if (!added_) return;
  }
  gave_up_ = true;
}

bool HtnLookahead::may_be_planned(FluentId task) const {
  if (gave_up_ || fired_.count(task)) return true;
  const network::Fluent& t = net_.fluent(task);
  if (std::find(planned_elsewhere_.begin(), planned_elsewhere_.end(), t.predicate) != planned_elsewhere_.end()) {
    return true;
  }
  if (!unification_) return false;
  for (size_t i = 0; i < net_.fluent_count(); ++i) {
    net_.tick();
    auto other = static_cast<FluentId>(i);
    if (other != task && net_.fluent(other).is_task() && net_.can_unify(task, other)) return true;
  }
  Pattern self = pattern_of(task);
  for (const Pattern& p : future_tasks_) {
    if (p.predicate != self.predicate || p.args.size() != self.args.size()) continue;
    bool all = true;
    for (size_t i = 0; i < p.args.size() && all; ++i) all = overlaps(p.args[i], self.args[i]);
    if (all) return true;
  }
  return false;
}

}  // namespace sc::chimp::meta
