// Generating and ranking the HTN meta-values (Alg. 5.1 lines 1-8 and 17-19).
#include "chimp/meta/htn_meta_constraint.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "chimp/meta/htn_lookahead.hpp"
#include "chimp/meta/htn_symmetry.hpp"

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
  std::string describe(const Network& net) const override {
    std::string out = fmt::format("{} #{} [{},{}][{},{}] by {} {}", net.show(task_), task_, net.est(task_), net.lst(task_),
                                  net.eet(task_), net.let(task_), schema_.is_operator ? "op" : "method", schema_.index);
    for (FluentId p : pre_) out += fmt::format(" {}#{}", net.show(p), p);
    return out;
  }
  // expand_task posts what the schema, the task and the precondition fluents determine.
  std::optional<std::vector<int32_t>> key() const override {
    std::vector<int32_t> k{0, schema_.is_operator ? 1 : 0, static_cast<int32_t>(schema_.index), task_};
    k.insert(k.end(), pre_.begin(), pre_.end());
    return k;
  }
  // One part per precondition (with its fluent) and one for the task alone: a task whose
  // window no precondition fluent of a kind can serve rejects every combination holding it.
  size_t part_count() const override { return pre_.size() + 1; }
  std::vector<int32_t> part_key(size_t i) const override {
    FluentId fluent = i < pre_.size() ? pre_[i] : network::kNoFluent;
    return {3, schema_.is_operator ? 1 : 0, static_cast<int32_t>(schema_.index), task_, static_cast<int32_t>(i), fluent};
  }
  bool apply_part(Network& net, size_t i) const override { return expand_task_part(net, domain_, schema_, task_, pre_, i); }
  std::vector<FluentId> subjects() const override {
    std::vector<FluentId> out{task_};
    out.insert(out.end(), pre_.begin(), pre_.end());
    return out;
  }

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
  std::string describe(const Network& net) const override {
    return fmt::format("{} #{} unify #{}", net.show(task_), task_, target_);
  }
  std::optional<std::vector<int32_t>> key() const override { return std::vector<int32_t>{1, task_, target_}; }
  std::vector<FluentId> subjects() const override { return {task_, target_}; }

 private:
  FluentId task_;
  FluentId target_;
};

// Serial restart runs: planning-order links between consecutive top-level tasks of a goal
// order, so that they are planned one after another (as guess-ordering's first guesses do).
class SerialGoalsResolver : public search::Resolver {
 public:
  explicit SerialGoalsResolver(std::vector<FluentId> order) : order_(std::move(order)) {}
  bool apply(Network& net) const override {
    for (size_t i = 1; i < order_.size(); ++i) net.add_ordering(order_[i - 1], order_[i]);
    return true;
  }
  std::string describe(const Network& net) const override {
    std::string out = "plan the goals in the order";
    for (FluentId t : order_) out += fmt::format(" {}#{}", net.show(t), t);
    return out;
  }

 private:
  std::vector<FluentId> order_;
};

// A goal's priority in the k-th serial run (smaller first; the first: creation order).
uint64_t seeded_goal_rank(uint64_t seed, FluentId goal) {
  if (seed <= 1) return static_cast<uint64_t>(goal);
  uint64_t h = seed * 0x9E3779B97F4A7C15ULL ^ (static_cast<uint64_t>(goal) + 1) * 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 31;  // splitmix64's finaliser
  h *= 0x94D049BB133111EBULL;
  h ^= h >> 29;
  return h;
}

// The unplanned top-level tasks in an order that keeps the problem's own orderings between
// them and otherwise follows the seed's priorities; empty when fewer than two are ready at
// once (nothing to serialise: already done, or a single goal).
std::vector<FluentId> serial_goal_order(const Network& net, const std::vector<FluentId>& ready, uint64_t seed) {
  auto top_unplanned = [&](FluentId id) {
    const network::Fluent& f = net.fluent(id);
    return f.is_task() && !f.planned() && f.parent == network::kNoFluent;
  };
  if (std::count_if(ready.begin(), ready.end(), top_unplanned) < 2) return {};
  std::vector<FluentId> goals;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    if (top_unplanned(id)) goals.push_back(id);
  }
  std::vector<FluentId> order;
  std::vector<bool> placed(goals.size(), false);
  while (order.size() < goals.size()) {
    size_t best = goals.size();
    for (size_t i = 0; i < goals.size(); ++i) {
      if (placed[i]) continue;
      // Available: every unplanned top-level predecessor is placed already.
      bool available = std::all_of(net.fluent(goals[i]).predecessors.begin(), net.fluent(goals[i]).predecessors.end(),
                                   [&](FluentId p) {
                                     auto it = std::find(goals.begin(), goals.end(), p);
                                     return it == goals.end() || placed[static_cast<size_t>(it - goals.begin())];
                                   });
      if (available && (best == goals.size() || seeded_goal_rank(seed, goals[i]) < seeded_goal_rank(seed, goals[best]))) {
        best = i;
      }
    }
    if (best == goals.size()) return {};  // a cycle of orderings: leave them alone
    placed[best] = true;
    order.push_back(goals[best]);
  }
  return order;
}

struct Candidate {
  heuristics::ValueKeys keys;
  std::unique_ptr<search::Resolver> resolver;
  FluentId task = network::kNoFluent;  // the task the value plans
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
      if (differences_hold()) emit(chosen_, domains_);
      return;
    }
    const auto& args = schema_.preconditions[k].args;
    for (FluentId f : supports_[k]) {
      net_.tick();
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

// True if a subtask of `schema`, ground under `domains`, has the name and arguments of `task`
// or of one of its ancestors.
bool repeats_ancestor(const Network& net, const CompiledSchema& schema, const std::vector<LocalDomain>& domains,
                      FluentId task) {
  auto ground = [&](const Term& term) -> std::optional<SymbolId> {
    if (term.kind == Term::Kind::Constant) return term.id;
    if (term.kind != Term::Kind::Variable) return std::nullopt;
    const LocalDomain& d = domains[term.id];
    if (d && d->size() == 1) return d->front();
    return std::nullopt;
  };
  for (const CompiledElement& sub : schema.outputs) {
    for (FluentId a = task; a != network::kNoFluent; a = net.fluent(a).parent) {
      const network::Fluent& ancestor = net.fluent(a);
      if (ancestor.predicate != sub.predicate || ancestor.args.size() != sub.args.size()) continue;
      bool same = true;
      for (size_t i = 0; i < sub.args.size() && same; ++i) {
        std::optional<SymbolId> v = ground(sub.args[i]);
        same = v && v == net.value(ancestor.args[i]);
      }
      if (same) return true;
    }
  }
  return false;
}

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

// False when no schema of the task can ever be applied because the task's own temporal
// constraints in that schema (e.g. its duration) no longer fit its window. The network only
// tightens, so this stays false below this search node.
bool some_schema_fits(Network& net, const CompiledDomain& domain, FluentId task) {
  const network::Fluent& t = net.fluent(task);
  for (uint32_t s : domain.schemas_for(t.predicate)) {
    const CompiledSchema& schema = domain.schemas[s];
    if (schema.head.size() > t.args.size()) continue;
    network::Checkpoint mark = net.checkpoint();
    bool ok = true;
    for (const LocalRelation& r : schema.relations) {
      if (r.from.kind != ElementRef::Kind::Task || r.to.kind != ElementRef::Kind::Task) continue;
      if (!net.relate(r.relation, task, task)) {
        ok = false;
        break;
      }
    }
    net.rollback(mark);
    if (ok) return true;
  }
  return false;
}

bool applies(Network& net, const Candidate& c) {
  network::Checkpoint mark = net.checkpoint();
  bool ok = c.resolver->apply(net) && net.consistent();
  net.rollback(mark);
  return ok;
}

// Unifications of `task` with planned tasks of the same name, arguments and compatible times.
void add_unification_candidates(const Network& net, FluentId task, std::vector<Candidate>& out) {
  const network::Fluent& t = net.fluent(task);
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    net.tick();
    auto other = static_cast<FluentId>(i);
    const network::Fluent& o = net.fluent(other);
    if (other == task || o.kind != t.kind || o.predicate != t.predicate || !o.planned()) continue;
    if (!times_compatible(net, task, other) || !same_domains(net, task, other)) continue;
    heuristics::ValueKeys keys;
    keys.unification = true;
    keys.depth = t.depth;
    keys.task_earliest_start = net.est(task);
    keys.task_latest_start = net.lst(task);
    out.push_back({keys, std::make_unique<UnifyResolver>(task, other), task});
  }
}

// The network's state fluents grouped by predicate, each group in creation order: what the
// preconditions of a schema can be supported by. Built once per network state and shared by
// every task whose candidates are generated in it (a translated domain has hundreds of ready
// helper tasks, and scanning every fluent of the network for each of them was most of the
// search's time).
class StateFluents {
 public:
  explicit StateFluents(const Network& net) {
    for (size_t i = 0; i < net.fluent_count(); ++i) {
      net.tick();
      const network::Fluent& f = net.fluent(static_cast<FluentId>(i));
      if (f.kind != network::FluentKind::State) continue;
      if (f.predicate >= by_predicate_.size()) by_predicate_.resize(f.predicate + 1);
      by_predicate_[f.predicate].push_back(static_cast<FluentId>(i));
    }
  }
  [[nodiscard]] std::span<const FluentId> of(SymbolId predicate) const {
    if (predicate >= by_predicate_.size()) return {};
    return by_predicate_[predicate];
  }

 private:
  std::vector<std::vector<FluentId>> by_predicate_;
};

}  // namespace

SupportEnds::SupportEnds(const CompiledDomain& domain, Time horizon) : least_(domain.schemas.size()) {
  for (size_t s = 0; s < domain.schemas.size(); ++s) {
    const CompiledSchema& schema = domain.schemas[s];
    if (schema.preconditions.empty()) continue;
    least_[s].assign(schema.preconditions.size(), -kInf);
    const SchemaNetwork own = schema_network(schema, horizon);
    if (!own.consistent) continue;  // never applies; expand_task says so
    for (size_t k = 0; k < schema.preconditions.size(); ++k) {
      Time most_before = own.stn.max_distance(own.preconditions[k].end, own.task.start);
      if (most_before < kInf) least_[s][k] = -most_before;
    }
  }
}

namespace {

// Applications of the task's operators or methods, one per precondition combination. With
// `symmetry`, a support interchangeable with an earlier one is left out (htn_symmetry.hpp):
// its combinations would repeat the earlier one's subtrees. With `ends`, so is a support that
// the network ends too early for the precondition (SupportEnds): every combination holding it
// would be rejected. `state` must describe `net`.
void add_schema_candidates(const Network& net, const StateFluents& state, const CompiledDomain& domain, FluentId task,
                           std::vector<Candidate>& out, const SupportSymmetry* symmetry, const SupportEnds* ends) {
  const network::Fluent& t = net.fluent(task);
  std::span<const uint32_t> schemas = domain.schemas_for(t.predicate);
  if (schemas.empty()) return;
  // A support must be active: it may start before the task's latest start and may end after
  // its earliest start.
  Time task_lst = net.lst(task);
  Time task_est = net.est(task);
  // The largest t(f.end) - t(task.start) the network allows, per point: one Dijkstra run from
  // the task's start, made when a support is first in doubt.
  std::optional<std::vector<Time>> from_start;
  auto ends_too_early = [&](FluentId f, Time least) {
    // The schedules "every point at its earliest" and "every point at its latest" both
    // satisfy the network: if one of them ends f late enough, f may serve.
    if (net.eet(f) - task_est >= least || net.let(f) - task_lst >= least) return false;
    if (net.let(f) - task_est < least) return true;
    if (!from_start) from_start = net.temporal().max_distances_from(t.start);
    return (*from_start)[net.fluent(f).end] < least;
  };
  for (uint32_t s : schemas) {
    const CompiledSchema& schema = domain.schemas[s];
    if (schema.head.size() > t.args.size()) continue;  // extra task arguments stay unbound, as in the original
    std::vector<std::vector<FluentId>> supports(schema.preconditions.size());
    bool possible = true;
    for (size_t k = 0; k < schema.preconditions.size() && possible; ++k) {
      const CompiledElement& p = schema.preconditions[k];
      for (FluentId f : state.of(p.predicate)) {
        net.tick();
        const network::Fluent& fluent = net.fluent(f);
        if (fluent.args.size() != p.args.size()) continue;
        if (!(net.est(f) < task_lst && net.let(f) >= task_est)) continue;
        if (p.deleted && schema.is_operator && fluent.closed_by != network::kNoFluent) continue;
        supports[k].push_back(f);
      }
      if (ends != nullptr) {
        Time least = ends->least_end_offset(s, k);
        if (least > -kInf) std::erase_if(supports[k], [&](FluentId f) { return ends_too_early(f, least); });
      }
      if (symmetry != nullptr) symmetry->merge(net, s, k, supports[k]);
      possible = !supports[k].empty();
    }
    if (!possible) continue;
    CombinationBuilder builder(net, schema, task, supports);
    builder.run([&](const std::vector<FluentId>& chosen, const std::vector<LocalDomain>& domains) {
      heuristics::ValueKeys keys;
      keys.subtasks = schema.is_operator ? 0 : static_cast<int32_t>(schema.outputs.size());
      keys.new_fluents = static_cast<int32_t>(schema.outputs.size());
      keys.task_earliest_start = task_est;
      keys.task_latest_start = task_lst;
      keys.depth = t.depth;
      keys.weight = schema.weight;
      keys.repeats_ancestor = !schema.is_operator && repeats_ancestor(net, schema, domains, task);
      for (FluentId f : chosen) keys.precondition_start_sum += net.est(f);
      out.push_back({keys, std::make_unique<SchemaResolver>(domain, schema, task, chosen), task});
    });
  }
}

// A pseudo-random rank of a value under a restart's seed, from its key (every HTN value has
// one), so the order of equally ranked values depends only on the seed and the values.
uint64_t seeded_rank(uint64_t seed, const search::Resolver& resolver) {
  uint64_t h = seed * 0x9E3779B97F4A7C15ULL;
  for (int32_t part : resolver.key().value_or(std::vector<int32_t>{})) {
    h ^= static_cast<uint32_t>(part) + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2);
  }
  h ^= h >> 33;  // final mix (splitmix64's), so nearby keys spread over the range
  h *= 0xFF51AFD7ED558CCDULL;
  h ^= h >> 33;
  return h;
}

}  // namespace

std::vector<FluentId> HtnMetaConstraint::ready_tasks(const Network& net) {
  std::vector<FluentId> ready;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    net.tick();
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
  if (serial_run_ != 0) {
    // A serial restart run: first the single value that orders the goals (search.hpp).
    std::vector<FluentId> order = serial_goal_order(net, ready, serial_run_);
    if (!order.empty()) {
      search::Resolvers out;
      out.push_back(std::make_unique<SerialGoalsResolver>(std::move(order)));
      return out;
    }
  }
  if (options_.merge_supports && !symmetry_ && options_.planned_elsewhere.empty()) {
    symmetry_.emplace(domain_, net.horizon());
  }
  if (options_.drop_ended_supports && !ends_) ends_.emplace(domain_, net.horizon());
  if (!options_.unification && some_task_is_unplannable(net, ready)) return search::Resolvers{};
  std::vector<FluentId> fixed;  // unplanned tasks that can gain no meta-value below this node
  if (options_.forward_check && some_task_is_starved(net, true, &fixed)) return search::Resolvers{};

  std::vector<Candidate> candidates;
  std::vector<FluentId> stuck;
  const StateFluents state(net);  // the checks below roll back what they try
  for (FluentId task : ready) {
    size_t before = candidates.size();
    if (options_.unification) add_unification_candidates(net, task, candidates);
    size_t first = candidates.size();
    add_schema_candidates(net, state, domain_, task, candidates, symmetry(), support_ends());
    if (!options_.unification && domain_.has_static_preconditions(net.fluent(task).predicate)) {
      // Its applications only ever shrink (see has_static_preconditions): keep the ones that
      // apply now and leave every task plannable; with none the task can never be planned
      // below this node.
      auto leads_nowhere = [&](const Candidate& c) {
        network::Checkpoint mark = net.checkpoint();
        bool dead = !(c.resolver->apply(net) && net.consistent()) || some_task_is_unplannable(net, {});
        net.rollback(mark);
        return dead;
      };
      candidates.erase(std::remove_if(candidates.begin() + static_cast<std::ptrdiff_t>(first), candidates.end(),
                                      leads_nowhere),
                       candidates.end());
      if (candidates.size() == first) return search::Resolvers{};
    }
    if (candidates.size() == before) {
      // Without values, and no task may supply it: it never gets one. This is what a goal's
      // stuck subtask looks like when the goals that could bring the robot there are ordered
      // after it.
      if (std::find(fixed.begin(), fixed.end(), task) != fixed.end()) return search::Resolvers{};
      stuck.push_back(task);
    }
  }
  // The look-ahead costs a fixpoint; it runs when the stuck tasks differ from those of the
  // previous conflict, which is when a new task got stuck (skipping it is always safe).
  if (!stuck.empty() && options_.lookahead && stuck != last_stuck_) {
    last_stuck_ = stuck;
    if (some_task_is_hopeless(net)) return search::Resolvers{};
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    int order = options_.ordering.compare(a.keys, b.keys);
    if (order != 0 || tie_seed_ == 0) return order < 0;
    return seeded_rank(tie_seed_, *a.resolver) < seeded_rank(tie_seed_, *b.resolver);
  });
  // A ready task that can gain no meta-value is planned by one of today's values in every
  // plan below this node, so branching on its values alone leaves no plan out (see the
  // header). Only when it owns the best-ranked value: the value tried first stays the same.
  auto chosen = candidates.end();
  if (options_.fixed_task_first && !candidates.empty() &&
      std::find(fixed.begin(), fixed.end(), candidates.front().task) != fixed.end()) {
    chosen = candidates.begin();
  }
  search::Resolvers out;
  out.reserve(candidates.size());
  for (Candidate& c : candidates) {
    if (chosen == candidates.end() || c.task == chosen->task) out.push_back(std::move(c.resolver));
  }
  return out;
}

bool HtnMetaConstraint::some_task_is_starved(Network& net, bool probe_forced, std::vector<FluentId>* fixed) {
  if (!options_.planned_elsewhere.empty()) return false;  // route planning creates tasks too
  if (!supply_) supply_.emplace(domain_, options_.unification, net.horizon());
  if (!supply_->sound()) return false;
  std::vector<FluentId> unplanned;
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    auto id = static_cast<FluentId>(i);
    if (net.fluent(id).is_task() && !net.fluent(id).planned()) unplanned.push_back(id);
  }
  std::vector<Candidate> candidates;
  const StateFluents state(net);  // a probe rolls back what it applies
  for (FluentId task : unplanned) {
    if (supply_->may_gain_support(net, task, unplanned)) continue;
    if (fixed != nullptr) fixed->push_back(task);
    // Compound tasks are only recorded: their methods rarely all fail at once, and trying
    // each of them at every conflict is what the check would cost. conflict() cuts a ready
    // one that has no value at all.
    if (net.fluent(task).kind != network::FluentKind::Primitive) continue;
    candidates.clear();
    if (options_.unification) add_unification_candidates(net, task, candidates);
    add_schema_candidates(net, state, domain_, task, candidates, symmetry(), support_ends());
    // The values that apply now, up to one more than are probed.
    const size_t limit = probe_forced ? options_.probe_limit : 0;
    std::vector<const Candidate*> applicable;
    for (const Candidate& c : candidates) {
      if (!applies(net, c)) continue;
      applicable.push_back(&c);
      if (applicable.size() > limit) break;
    }
    if (applicable.empty()) return true;
    if (!probe_forced || applicable.size() > limit) continue;
    // Every plan below this node plans the task with one of these values: if each of them
    // starves another task, the node is a dead end already.
    bool all_starve = std::all_of(applicable.begin(), applicable.end(), [&](const Candidate* c) {
      network::Checkpoint mark = net.checkpoint();
      bool starved = c->resolver->apply(net) && net.consistent() && some_task_is_starved(net, false, nullptr);
      net.rollback(mark);
      return starved;
    });
    if (all_starve) return true;
  }
  return false;
}

bool HtnMetaConstraint::some_task_is_hopeless(const Network& net) const {
  HtnLookahead lookahead(net, domain_, options_.unification, options_.planned_elsewhere);
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    net.tick();
    auto id = static_cast<FluentId>(i);
    if (net.fluent(id).is_task() && !net.fluent(id).planned() && !lookahead.may_be_planned(id)) return true;
  }
  return false;
}

// Without unification every unplanned task must eventually be planned by one of its schemas.
// A task none of whose schemas fits its window any more, or (for tasks reading only static
// predicates) none of whose current applications is consistent, can never be planned in an
// extension of this network (it only tightens). The tasks in `ready` skip the second test
// (conflict() filters their applications itself).
bool HtnMetaConstraint::some_task_is_unplannable(Network& net, std::span<const FluentId> ready) const {
  std::vector<Candidate> candidates;
  std::optional<StateFluents> state;  // built when first needed
  for (size_t i = 0; i < net.fluent_count(); ++i) {
    net.tick();
    auto id = static_cast<FluentId>(i);
    const network::Fluent& f = net.fluent(id);
    if (!f.is_task() || f.planned()) continue;
    if (!some_schema_fits(net, domain_, id)) return true;
    // Ready tasks are filtered with their candidates in conflict().
    if (!domain_.has_static_preconditions(f.predicate) || std::find(ready.begin(), ready.end(), id) != ready.end()) {
      continue;
    }
    candidates.clear();
    if (!state) state.emplace(net);
    add_schema_candidates(net, *state, domain_, id, candidates, symmetry(), support_ends());
    if (std::none_of(candidates.begin(), candidates.end(), [&](const Candidate& c) { return applies(net, c); })) {
      return true;
    }
  }
  return false;
}

}  // namespace sc::chimp::meta
