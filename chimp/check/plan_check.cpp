#include "chimp/check/plan_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "chimp/temporal/stn_checker.hpp"

namespace sc::chimp::check {
namespace {

using network::FluentId;
using network::Network;

struct Span {
  Time start;
  Time end;
};

class Checker {
 public:
  Checker(const search::Planner& planner, CheckReport& report)
      : planner_(planner), net_(planner.network()), report_(report) {}

  void run() {
    if (!temporal()) return;
    resources();
    state_variables();
    preconditions();
    decomposition();
  }

 private:
  template <typename... Args>
  void problem(fmt::format_string<Args...> format, Args&&... args) {
    report_.problems.push_back(fmt::format(format, std::forward<Args>(args)...));
  }

  [[nodiscard]] Span span(FluentId f) const {
    const network::Fluent& fl = net_.fluent(f);
    Time end = earliest_[fl.end];
    // A state fluent that nothing closes and that may last until the horizon holds until then.
    if (fl.kind == network::FluentKind::State && fl.closed_by == network::kNoFluent &&
        earliest_[fl.start] + net_.temporal().max_distance(fl.start, fl.end) >= net_.horizon()) {
      end = net_.horizon();
    }
    return {earliest_[fl.start], end};
  }

  bool temporal() {
    const Stn& stn = net_.temporal();
    StnSolution solution = solve_from_scratch(stn);
    report_.temporal_points = stn.point_count();
    report_.temporal_constraints = stn.constraints().size();
    if (!solution.consistent) {
      problem("temporal network is inconsistent when solved from scratch");
      return false;
    }
    for (PointId p = 0; p < stn.point_count(); ++p) {
      if (solution.earliest[p] != stn.earliest(p) || solution.latest[p] != stn.latest(p)) {
        problem("time point {}: incremental bounds [{},{}] differ from recomputed [{},{}]", p, stn.earliest(p),
                stn.latest(p), solution.earliest[p], solution.latest[p]);
      }
    }
    // The posted relations must hold on the earliest-start schedule.
    for (const auto& posted : net_.posted_relations()) {
      EndpointConstraints ec = encode(posted.relation, net_.interval(posted.from), net_.interval(posted.to), net_.horizon());
      for (const DistanceConstraint& c : ec.view()) {
        Time d = solution.earliest[c.to] - solution.earliest[c.from];
        if ((c.lo != -kInf && d < c.lo) || (c.hi != kInf && d > c.hi)) {
          problem("relation {} between {} and {} violated on the earliest-start schedule",
                  relation_spec(posted.relation.relation).name, net_.show(posted.from), net_.show(posted.to));
          break;
        }
      }
    }
    earliest_ = std::move(solution.earliest);
    return true;
  }

  void resources() {
    const Domain& domain = planner_.domain();
    for (size_t r = 0; r < domain.resources.size(); ++r) {
      std::map<FluentId, int64_t> usage;
      for (const network::Usage& u : net_.usages()) {
        if (u.resource == r && net_.usage_applies(u)) usage[u.fluent] += u.amount;
      }
      // Sweep the profile at every start instant.
      for (const auto& [f, amount] : usage) {
        Time at = span(f).start;
        int64_t total = 0;
        for (const auto& [g, a] : usage) {
          Span s = span(g);
          if (s.start <= at && at < s.end) total += a;
        }
        if (total > domain.resources[r].capacity) {
          problem("resource {} over capacity at {}: {} > {}", domain.text(domain.resources[r].name), at, total,
                  domain.resources[r].capacity);
          break;
        }
      }
    }
  }

  void state_variables() {
    const Domain& domain = planner_.domain();
    for (const StateVariable& sv : domain.state_variables) {
      for (SymbolId value : sv.values) {
        std::vector<FluentId> members;
        for (size_t i = 0; i < net_.fluent_count(); ++i) {
          const network::Fluent& f = net_.fluent(static_cast<FluentId>(i));
          if (f.kind != network::FluentKind::State || f.predicate != sv.predicate) continue;
          bool in = sv.position > f.args.size() ? domain.text(value) == "n"
                                                 : net_.value(f.args[sv.position - 1]) == value;
          if (in) members.push_back(static_cast<FluentId>(i));
        }
        for (size_t i = 0; i < members.size(); ++i) {
          for (size_t j = i + 1; j < members.size(); ++j) {
            Span a = span(members[i]);
            Span b = span(members[j]);
            bool overlap = std::max(a.start, b.start) < std::min(a.end, b.end);
            if (overlap && !net_.can_unify(members[i], members[j])) {
              problem("state variable {} {} has two values at {}: {} and {}", domain.text(sv.predicate),
                      domain.text(value), std::max(a.start, b.start), net_.show(members[i]), net_.show(members[j]));
            }
          }
        }
      }
    }
  }

  void preconditions() {
    const auto& compiled = planner_.compiled();
    std::map<FluentId, int> closers;
    for (const network::CausalLink& link : net_.links()) {
      if (link.kind == network::Causal::Closes && ++closers[link.to] > 1) {
        problem("state fluent {} is closed by two actions", net_.show(link.to));
      }
    }
    for (size_t i = 0; i < net_.fluent_count(); ++i) {
      auto id = static_cast<FluentId>(i);
      const network::Fluent& t = net_.fluent(id);
      if (!t.is_task() || t.planned_by != network::PlannedBy::Schema) continue;
      const meta::CompiledSchema* schema = nullptr;
      for (uint32_t s : compiled.schemas_for(t.predicate)) {
        const auto& cs = compiled.schemas[s];
        if (cs.index == t.schema && cs.is_operator == (t.kind == network::FluentKind::Primitive)) schema = &cs;
      }
      if (schema == nullptr || schema->preconditions.size() != t.preconditions.size()) {
        problem("task {} has no matching schema or lacks preconditions", net_.show(id));
        continue;
      }
      std::map<uint32_t, SymbolId> binding;
      auto agree = [&](const Term& term, VarId x) {
        std::optional<SymbolId> v = net_.value(x);
        if (term.kind == Term::Kind::Constant) return !v || *v == term.id;
        if (term.kind != Term::Kind::Variable || !v) return true;
        auto [it, fresh] = binding.emplace(term.id, *v);
        return fresh || it->second == *v;
      };
      bool ok = true;
      for (size_t a = 0; a < schema->head.size(); ++a) ok = agree(schema->head[a], t.args[a]) && ok;
      for (size_t k = 0; k < t.preconditions.size(); ++k) {
        ++report_.preconditions_checked;
        FluentId p = t.preconditions[k];
        const network::Fluent& pf = net_.fluent(p);
        const meta::CompiledElement& pe = schema->preconditions[k];
        if (pf.predicate != pe.predicate || pf.args.size() != pe.args.size()) {
          problem("precondition {} of {} has the wrong predicate", k + 1, net_.show(id));
          continue;
        }
        for (size_t a = 0; a < pe.args.size(); ++a) ok = agree(pe.args[a], pf.args[a]) && ok;
        // The precondition holds when the task starts (every relation CHIMP uses for a
        // precondition implies this).
        Time ts = earliest_[t.start];
        if (!(earliest_[pf.start] <= ts && ts <= earliest_[pf.end] + (pf.closed_by == network::kNoFluent ? net_.horizon() : 0))) {
          problem("precondition {} of {} does not hold at the task's start {}", net_.show(p), net_.show(id), ts);
        }
      }
      if (!ok) problem("bindings of {} disagree with its preconditions", net_.show(id));
    }
  }

  void decomposition() {
    for (size_t i = 0; i < net_.fluent_count(); ++i) {
      auto id = static_cast<FluentId>(i);
      const network::Fluent& t = net_.fluent(id);
      if (!t.is_task()) continue;
      ++report_.tasks_checked;
      if (!t.planned()) {
        problem("task {} is not planned", net_.show(id));
      } else if (t.planned_by == network::PlannedBy::Unification &&
                 (t.matched == network::kNoFluent || !net_.fluent(t.matched).planned())) {
        problem("task {} is unified with an unplanned task", net_.show(id));
      } else if (t.kind == network::FluentKind::Primitive && t.planned_by == network::PlannedBy::Schema) {
        for (VarId v : t.args) {
          if (!net_.value(v)) {
            report_.notes.push_back(fmt::format("action {} has an argument that is not ground", net_.show(id)));
            break;
          }
        }
      }
    }
  }

  const search::Planner& planner_;
  const Network& net_;
  CheckReport& report_;
  std::vector<Time> earliest_;
};

}  // namespace

CheckReport check_plan(const search::Planner& planner) {
  CheckReport report;
  Checker(planner, report).run();
  return report;
}

}  // namespace sc::chimp::check
