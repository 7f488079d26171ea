#include "chimp/search/planner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "chimp/meta/grounding.hpp"
#include "chimp/meta/guess_ordering.hpp"
#include "chimp/meta/htn_meta_constraint.hpp"
#include "chimp/meta/resource_scheduler.hpp"
#include "chimp/meta/route_planning.hpp"
#include "chimp/meta/state_variable_scheduler.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp::search {

std::vector<std::string> default_order() {
  return {"statevars", "resources", "guess", "moveduration", "routes", "htn", "ground"};
}

Planner::Planner(const Domain& domain, const Problem& problem, PlannerOptions options)
    : domain_(domain), problem_(problem), options_(std::move(options)), compiled_(meta::compile_domain(domain, problem)) {
  net_ = std::make_unique<network::Network>(domain.symbols, compiled_.universe, options_.horizon);
  search_ = std::make_unique<MetaSearch>(build_constraints(), options_.limits, options_.refutation_memo,
                                         options_.backjump, options_.restart_unit,
                                         options_.serial_goal_runs, options_.first_run_budget);
  if (options_.trace) search_->trace_to(stderr);
  initial_consistent_ = add_problem(problem_);
}

void Planner::add_state_fluent_usages(network::FluentId f) {
  for (const FluentResourceUsage& u : domain_.fluent_resource_usages) {
    if (u.predicate == net_->fluent(f).predicate) net_->add_usage({f, u.resource, u.amount, u.params});
  }
}

bool Planner::add_problem(const Problem& problem) {
  network::Network& net = *net_;
  std::vector<network::FluentId> fluents;
  std::vector<network::FluentId> tasks;
  // Goal tasks may leave arguments open (?x); one variable per name, shared by all tasks.
  std::map<SymbolId, VarId> open_arguments;
  auto ground = [&](const GroundFluent& g) {
    std::vector<VarId> args;
    for (size_t i = 0; i < g.args.size(); ++i) {
      bool open = std::find(g.variable_args.begin(), g.variable_args.end(), i) != g.variable_args.end();
      if (!open) {
        args.push_back(net.constant(g.args[i]));
        continue;
      }
      auto [it, fresh] = open_arguments.emplace(g.args[i], 0);
      if (fresh) it->second = net.new_variable();
      args.push_back(it->second);
    }
    return args;
  };
  for (const GroundFluent& g : problem.fluents) {
    fluents.push_back(net.add_fluent(network::FluentKind::State, g.predicate, ground(g)));
    add_state_fluent_usages(fluents.back());
  }
  for (const GroundFluent& g : problem.tasks) {
    auto kind = domain_.is_operator_name(g.predicate) ? network::FluentKind::Primitive : network::FluentKind::Compound;
    tasks.push_back(net.add_fluent(kind, g.predicate, ground(g)));
  }
  bool ok = true;
  for (network::FluentId t : tasks) ok = meta::constrain_new_task(net, compiled_, t) && ok;
  auto id_of = [&](ProblemRef ref) {
    return ref.kind == ProblemRef::Kind::Fluent ? fluents.at(ref.index) : tasks.at(ref.index);
  };
  for (const ProblemConstraint& c : problem.constraints) {
    TemporalRelation relation = make_relation(c.relation, c.bounds, c.loc);
    ok = net.relate(relation, id_of(c.from), id_of(c.to)) && ok;
  }
  for (const Ordering& o : problem.orderings) net.add_ordering(tasks.at(o.first), tasks.at(o.second));
  return ok && net.consistent();
}

void Planner::insert_problem(const Problem& extra) {
  for (const GroundFluent& g : extra.fluents) {
    for (SymbolId s : g.args) {
      if (!std::binary_search(compiled_.universe.begin(), compiled_.universe.end(), s)) {
        throw Error(fmt::format("inserted fluent uses '{}', which is not a symbol of the running problem",
                                domain_.text(s)), g.loc);
      }
    }
  }
  for (const GroundFluent& g : extra.tasks) {
    for (size_t i = 0; i < g.args.size(); ++i) {
      bool open = std::find(g.variable_args.begin(), g.variable_args.end(), i) != g.variable_args.end();
      if (!open && !std::binary_search(compiled_.universe.begin(), compiled_.universe.end(), g.args[i])) {
        throw Error(fmt::format("inserted task uses '{}', which is not a symbol of the running problem",
                                domain_.text(g.args[i])), g.loc);
      }
    }
  }
  if (!add_problem(extra)) initial_consistent_ = false;
}

std::vector<std::unique_ptr<MetaConstraint>> Planner::build_constraints() {
  std::vector<std::unique_ptr<MetaConstraint>> out;
  const SymbolTable& symbols = *domain_.symbols;
  auto symbol = [&](std::string_view name) -> std::optional<SymbolId> { return symbols.find(name); };
  for (const std::string& group : options_.order) {
    if (group == "statevars") {
      std::optional<SymbolId> padding = symbol("n");
      for (const StateVariable& sv : domain_.state_variables) {
        for (SymbolId value : sv.values) {
          out.push_back(std::make_unique<meta::StateVariableScheduler>(
              fmt::format("StateVariable {} {} {}", symbols.name(sv.predicate), sv.position, symbols.name(value)),
              sv.predicate, sv.position, value, padding && *padding == value));
        }
      }
    } else if (group == "resources") {
      for (size_t r = 0; r < domain_.resources.size(); ++r) {
        const Resource& res = domain_.resources[r];
        out.push_back(std::make_unique<meta::ResourceScheduler>(fmt::format("Resource {}", symbols.name(res.name)),
                                                                static_cast<ResourceId>(r), res.capacity));
      }
    } else if (group == "guess") {
      if (options_.guess_ordering) out.push_back(std::make_unique<meta::GuessOrderingMetaConstraint>());
    } else if (group == "moveduration") {
      if (options_.move_durations) {
        auto move_base = symbol("!move_base");
        auto robot_at = symbol("RobotAt");
        if (move_base && robot_at) {
          out.push_back(std::make_unique<meta::MoveDurationMetaConstraint>(*options_.move_durations, *move_base, *robot_at));
        }
      }
    } else if (group == "routes") {
      if (options_.route_planning) {
        auto navigate = symbol("navigate");
        auto connected = symbol("connected");
        auto move = symbol("!move");
        if (!navigate || !connected || !move) {
          throw Error("--route-planning needs the domain to use navigate, connected and !move");
        }
        out.push_back(std::make_unique<meta::RoutePlanningMetaConstraint>(*navigate, *connected, *move));
      }
    } else if (group == "htn") {
      meta::HtnOptions htn{options_.htn_unification, options_.ordering,      {},
                           options_.lookahead,       options_.forward_check, options_.fixed_task_first,
                           options_.merge_supports,  options_.probe_limit,    options_.drop_ended_supports};
      if (options_.route_planning) {
        if (auto navigate = symbol("navigate")) htn.planned_elsewhere.push_back(*navigate);
      }
      out.push_back(std::make_unique<meta::HtnMetaConstraint>(compiled_, std::move(htn)));
    } else if (group == "ground") {
      out.push_back(std::make_unique<meta::GroundingMetaConstraint>());
    } else {
      throw Error(fmt::format("unknown meta-constraint group '{}': expected statevars, resources, guess, "
                              "moveduration, routes, htn or ground",
                              group));
    }
  }
  return out;
}

bool Planner::plan() {
  auto start = std::chrono::steady_clock::now();
  bool found = initial_consistent_ && search_->solve(*net_);
  last_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return found;
}

network::FluentId Planner::insert_task(SymbolId name, const std::vector<SymbolId>& args) {
  std::vector<VarId> vars;
  for (SymbolId s : args) vars.push_back(net_->constant(s));
  auto kind = domain_.is_operator_name(name) ? network::FluentKind::Primitive : network::FluentKind::Compound;
  network::FluentId task = net_->add_fluent(kind, name, std::move(vars));
  if (!meta::constrain_new_task(*net_, compiled_, task)) initial_consistent_ = false;
  return task;
}

network::FluentId Planner::insert_task(const std::string& text) {
  size_t open = text.find('(');
  size_t close = text.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) {
    throw Error(fmt::format("task to insert: expected 'name(arg ...)', found '{}'", text));
  }
  auto trim = [](std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.erase(s.begin());
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s;
  };
  std::string name = trim(text.substr(0, open));
  auto id = domain_.symbols->find(name);
  if (!id || compiled_.schemas_for(*id).empty()) {
    throw Error(fmt::format("task to insert: no operator or method for '{}'", name));
  }
  std::vector<SymbolId> args;
  std::string rest = text.substr(open + 1, close - open - 1);
  for (char& c : rest) {
    if (c == ',') c = ' ';
  }
  size_t pos = 0;
  while (pos < rest.size()) {
    while (pos < rest.size() && std::isspace(static_cast<unsigned char>(rest[pos]))) ++pos;
    size_t end = pos;
    while (end < rest.size() && !std::isspace(static_cast<unsigned char>(rest[end]))) ++end;
    if (end > pos) {
      std::string arg = rest.substr(pos, end - pos);
      auto sym = domain_.symbols->find(arg);
      if (!sym || !std::binary_search(compiled_.universe.begin(), compiled_.universe.end(), *sym)) {
        throw Error(fmt::format("task to insert: '{}' is not an argument symbol of the problem", arg));
      }
      args.push_back(*sym);
    }
    pos = end;
  }
  return insert_task(*id, args);
}

}  // namespace sc::chimp::search
