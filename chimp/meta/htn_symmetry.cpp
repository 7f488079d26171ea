#include "chimp/meta/htn_symmetry.hpp"

#include <algorithm>

namespace sc::chimp::meta {
namespace {

// Condition 1 of the header: no operator adds or deletes the predicate, and no state
// variable or fluent resource usage names it.
std::vector<bool> inert_predicates(const CompiledDomain& domain) {
  std::vector<bool> inert(domain.domain->symbols->size(), true);
  auto mark = [&](SymbolId s) {
    if (s < inert.size()) inert[s] = false;
  };
  for (const CompiledSchema& schema : domain.schemas) {
    if (!schema.is_operator) continue;
    for (const CompiledElement& e : schema.outputs) mark(e.predicate);
    for (const CompiledElement& p : schema.preconditions) {
      if (p.deleted) mark(p.predicate);
    }
  }
  for (const StateVariable& sv : domain.domain->state_variables) mark(sv.predicate);
  for (const FluentResourceUsage& u : domain.domain->fluent_resource_usages) mark(u.predicate);
  return inert;
}

// How often each schema variable is mentioned outside the value restrictions.
std::vector<int> variable_uses(const CompiledSchema& schema) {
  std::vector<int> uses(schema.variables.size(), 0);
  auto count = [&](const Term& t) {
    if (t.kind == Term::Kind::Variable && t.id < uses.size()) ++uses[t.id];
  };
  for (const Term& t : schema.head) count(t);
  for (const CompiledElement& p : schema.preconditions) {
    for (const Term& t : p.args) count(t);
  }
  for (const CompiledElement& o : schema.outputs) {
    for (const Term& t : o.args) count(t);
  }
  for (auto [a, b] : schema.differences) {
    count(Term{Term::Kind::Variable, a, 0});
    count(Term{Term::Kind::Variable, b, 0});
  }
  if (schema.source != nullptr) {
    for (const IntegerConstraint& ic : schema.source->integer_constraints) {
      count(ic.left);
      if (ic.middle) count(*ic.middle);
      count(ic.right);
    }
  }
  return uses;
}

bool interchangeable(const network::Network& net, const std::vector<bool>& local, network::FluentId f,
                     network::FluentId g) {
  const network::Fluent& a = net.fluent(f);
  const network::Fluent& b = net.fluent(g);
  if (a.args.size() != b.args.size() || a.args.size() != local.size()) return false;
  for (size_t i = 0; i < local.size(); ++i) {
    if (!local[i] && a.args[i] != b.args[i]) return false;
  }
  return net.est(f) == net.lst(f) && net.est(g) == net.est(f) && net.lst(g) == net.lst(f) && net.let(f) == net.let(g);
}

}  // namespace

SupportSymmetry::SupportSymmetry(const CompiledDomain& domain, Time horizon) {
  const std::vector<bool> inert = inert_predicates(domain);
  local_.resize(domain.schemas.size());
  for (size_t s = 0; s < domain.schemas.size(); ++s) {
    const CompiledSchema& schema = domain.schemas[s];
    local_[s].resize(schema.preconditions.size());
    const std::vector<int> uses = variable_uses(schema);
    std::optional<SchemaNetwork> own;  // built when some precondition reads an inert predicate
    for (size_t k = 0; k < schema.preconditions.size(); ++k) {
      const CompiledElement& p = schema.preconditions[k];
      if (p.predicate >= inert.size() || !inert[p.predicate]) continue;
      if (!own) own.emplace(schema_network(schema, horizon));
      // Condition 2: only the origin bounds the precondition's end from above.
      if (!own->consistent || !own->stn.bounded_above_by_origin_only(own->preconditions[k].end)) continue;
      std::vector<bool> local(p.args.size(), false);
      for (size_t i = 0; i < p.args.size(); ++i) {
        const Term& t = p.args[i];
        if (t.kind != Term::Kind::Variable || t.id >= uses.size() || uses[t.id] != 1) continue;
        const VariableRestriction& r = schema.variables[t.id];
        local[i] = !r.allowed && r.excluded.empty();  // a restricted variable filters the fluents
      }
      local_[s][k] = Entry{true, std::move(local)};
    }
  }
}

size_t SupportSymmetry::merge(const network::Network& net, uint32_t schema, size_t k,
                              std::vector<network::FluentId>& supports) const {
  if (!mergeable(schema, k) || supports.size() < 2) return 0;
  const std::vector<bool>& local = local_[schema][k].local;
  const Stn& stn = net.temporal();
  std::vector<network::FluentId> kept;
  kept.reserve(supports.size());
  for (network::FluentId f : supports) {
    const network::Fluent& fluent = net.fluent(f);
    bool free_end = fluent.kind == network::FluentKind::State && fluent.closed_by == network::kNoFluent &&
                    stn.bounded_above_by_origin_only(fluent.end);
    bool duplicate = free_end && std::any_of(kept.begin(), kept.end(), [&](network::FluentId g) {
                       const network::Fluent& other = net.fluent(g);
                       return other.closed_by == network::kNoFluent && stn.bounded_above_by_origin_only(other.end) &&
                              interchangeable(net, local, g, f);
                     });
    if (!duplicate) kept.push_back(f);
  }
  size_t removed = supports.size() - kept.size();
  supports.swap(kept);
  return removed;
}

}  // namespace sc::chimp::meta
