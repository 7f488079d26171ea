// Generating and ranking the HTN meta-values (Alg. 5.1 lines 1-8 and 17-19).
#include "chimp/meta/htn_meta_constraint.hpp"

#include <algorithm>

namespace sc::chimp::meta {
namespace {

using network::FluentId;
using network::Network;

class SchemaResolver : public search::Resolver {
 public:
  SchemaResolver(const CompiledDomain& domain, const CompiledSchema& schema, FluentId task,
                 std::vector<FluentId> pre)
      : domain_(domain), schema_(schema), task_(task), pre_(std::move(pre)) {}
  bool apply(Network& net) const override { return expand_task(net, domain_, schema_, task_, pre_); }

 private:
  const CompiledDomain& domain_;
  const CompiledSchema& schema_;
  FluentId task_;
  std::vector<FluentId> pre_;
};

class UnifyResolver : public search::Resolver {
 public:
  UnifyResolver(FluentId task, FluentId target) : task_(task), target_(target) {}
  bool apply(Network& net) const override { return unify_task(net, task_, target_); }

 private:
  FluentId task_;
  FluentId target_;
};

struct Candidate {
  heuristics::ValueKeys keys;
  std::unique_ptr<search::Resolver> resolver;
};

// The symbols a schema variable may still take while a combination is being built:
// nullopt = not yet constrained (any symbol the variable's restriction allows).
using LocalDomain = std::optional<std::vector<SymbolId>>;

// Enumerates precondition combinations with running domain intersection, which yields the
// same surviving combinations as the Cartesian product filtered afterwards.
class CombinationBuilder {
 public:
  CombinationBuilder(const Network& net, const CompiledSchema& schema, FluentId task,
                     const std::vector<std::vector<FluentId>>& supports)
      : net_(net), schema_(schema), task_(task), supports_(supports) {}

  template <typename Emit>
  void run(Emit&& emit) {
    domains_.assign(schema_.variables.size(), std::nullopt);
    for (size_t v = 0; v < schema_.variables.size(); ++v) {
      if (schema_.variables[v].allowed) domains_[v] = *schema_.variables[v].allowed;
    }
    const network::Fluent& t = net_.fluent(task_);
    for (size_t i = 0; i < schema_.head.size(); ++i) {
      if (!bind(schema_.head[i], t.args[i])) return;
    }
    chosen_.assign(schema_.preconditions.size(), network::kNoFluent);
    recurse(0, emit);
  }

 private:
  bool allowed(size_t v, SymbolId s) const {
    const auto& ex = schema_.variables[v].excluded;
    return !std::binary_search(ex.begin(), ex.end(), s);
  }

  // Narrows the term's domain by network variable x; false if nothing is left.
  bool bind(const Term& term, VarId x) {
    if (term.kind == Term::Kind::Constant) return net_.symbolic().contains(x, term.id);
    if (term.kind != Term::Kind::Variable) return true;
    LocalDomain& d = domains_[term.id];
    if (!d) {
      if (auto v = net_.value(x)) {
        d = std::vector<SymbolId>{*v};
      } else {
        d = net_.symbolic().values(x);
      }
    } else {
      std::erase_if(*d, [&](SymbolId s) { return !net_.symbolic().contains(x, s); });
    }
    std::erase_if(*d, [&](SymbolId s) { return !allowed(term.id, s); });
    return !d->empty();
  }

  bool differences_hold() const {
    for (auto [a, b] : schema_.differences) {
      const LocalDomain& da = domains_[a];
      const LocalDomain& db = domains_[b];
      if (da && db && da->size() == 1 && db->size() == 1 && da->front() == db->front()) return false;
    }
    return true;
  }

  template <typename Emit>
  void recurse(size_t k, Emit& emit) {
    if (k == schema_.preconditions.size()) {
      if (differences_hold()) emit(chosen_);
      return;
    }
    const auto& args = schema_.preconditions[k].args;
    for (FluentId f : supports_[k]) {
      std::vector<LocalDomain> saved = domains_;
      const network::Fluent& fluent = net_.fluent(f);
      bool ok = true;
      for (size_t i = 0; i < args.size() && ok; ++i) ok = bind(args[i], fluent.args[i]);
      if (ok) {
        chosen_[k] = f;
        recurse(k + 1, emit);
      }
      domains_ = std::move(saved);
    }
  }

  const Network& net_;
  const CompiledSchema& schema_;
  FluentId task_;
  const std::vector<std::vector<FluentId>>& supports_;
  std::vector<LocalDomain> domains_;
  std::vector<FluentId> chosen_;
};

bool same_domains(const Network& net, FluentId a, FluentId b) {
  const auto& fa = net.fluent(a).args;
  const auto& fb = net.fluent(b).args;
  if (fa.size() != fb.size()) return false;
  for (size_t i = 0; i < fa.size(); ++i) {
    if (fa[i] == fb[i]) continue;
    auto va = net.value(fa[i]);
    auto vb = net.value(fb[i]);
    if (va || vb) {
      if (va != vb) return false;
    } else if (net.symbolic().values(fa[i]) != net.symbolic().values(fb[i])) {
      return false;
    }
  }
  return true;
}

bool times_compatible(const Network& net, FluentId a, FluentId b) {
  return net.est(b) <= net.lst(a) && net.est(a) <= net.lst(b) && net.eet(b) <= net.let(a) &&
         net.eet(a) <= net.let(b);
}

}  // namespace

std::vector<FluentId> HtnMetaConstraint::ready_tasks(const Network& net) {
  std::vector<FluentId> ready;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (!f.is_task() || f.planned()) continue;
    if (std::all_of(f.predecessors.begin(), f.predecessors.end(),
                    [&](FluentId p) { return net.fluent(p).planned(); })) {
      ready.push_back(id);
    }
  }
  return ready;
}

std::optional<search::Resolvers> HtnMetaConstraint::conflict(Network& net) {
  std::vector<FluentId> ready = ready_tasks(net);
  if (ready.empty()) return std::nullopt;
  std::vector<Candidate> candidates;
  for (FluentId task : ready) {
    const network::Fluent& t = net.fluent(task);
    if (options_.unification) {
      for (size_t i = 0; i < net.fluent_count(); ++i) {
        auto other = static_cast<FluentId>(i);
        const network::Fluent& o = net.fluent(other);
        if (other == task || o.kind != t.kind || o.predicate != t.predicate || !o.planned()) continue;
        if (!times_compatible(net, task, other) || !same_domains(net, task, other)) continue;
        heuristics::ValueKeys keys;
        keys.unification = true;
        keys.depth = t.depth;
        keys.task_earliest_start = net.est(task);
        keys.task_latest_start = net.lst(task);
        candidates.push_back({keys, std::make_unique<UnifyResolver>(task, other)});
      }
    }
    std::span<const uint32_t> schemas = domain_.schemas_for(t.predicate);
    if (schemas.empty()) continue;
    // Active state fluents: may start before the task's latest start, may end after its
    // earliest start.
    std::vector<FluentId> active;
    Time task_lst = net.lst(task);
    Time task_est = net.est(task);
    for (size_t i = 0; i < net.fluent_count(); ++i) {
      auto f = static_cast<FluentId>(i);
      if (net.fluent(f).kind != network::FluentKind::State) continue;
      if (net.est(f) < task_lst && net.let(f) >= task_est) active.push_back(f);
    }
    for (uint32_t s : schemas) {
      const CompiledSchema& schema = domain_.schemas[s];
      if (schema.head.size() > t.args.size()) continue;  // extra task arguments stay unbound, as in the original
      std::vector<std::vector<FluentId>> supports(schema.preconditions.size());
      bool possible = true;
      for (size_t k = 0; k < schema.preconditions.size() && possible; ++k) {
        const CompiledElement& p = schema.preconditions[k];
        for (FluentId f : active) {
          const network::Fluent& fluent = net.fluent(f);
          if (fluent.predicate != p.predicate || fluent.args.size() != p.args.size()) continue;
          if (p.deleted && schema.is_operator && fluent.closed_by != network::kNoFluent) continue;
          supports[k].push_back(f);
        }
        possible = !supports[k].empty();
      }
      if (!possible) continue;
      CombinationBuilder builder(net, schema, task, supports);
      builder.run([&](const std::vector<FluentId>& chosen) {
        heuristics::ValueKeys keys;
        keys.subtasks = schema.is_operator ? 0 : static_cast<int32_t>(schema.outputs.size());
        keys.task_earliest_start = task_est;
        keys.task_latest_start = task_lst;
        keys.depth = t.depth;
        keys.weight = schema.weight;
        for (FluentId f : chosen) keys.precondition_start_sum += net.est(f);
        candidates.push_back({keys, std::make_unique<SchemaResolver>(domain_, schema, task, chosen)});
      });
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    return options_.ordering.prefers(a.keys, b.keys);
  });
  search::Resolvers out;
  out.reserve(candidates.size());
  for (Candidate& c : candidates) out.push_back(std::move(c.resolver));
  return out;
}

}  // namespace sc::chimp::meta
