#include "shop/engine/planner.hpp"

#include <algorithm>
#include <cctype>

#include "lisp/printer.hpp"
#include "shop/engine/compiler.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/search.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop {

std::optional<PlanOptions::Which> PlanOptions::parse_which(std::string_view name) {
  std::string s(name);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (!s.empty() && s[0] == ':') s.erase(0, 1);
  if (s == "first") return Which::First;
  if (s == "all") return Which::All;
  if (s == "shallowest") return Which::Shallowest;
  if (s == "all-shallowest") return Which::AllShallowest;
  if (s == "id-first") return Which::IdFirst;
  if (s == "id-all") return Which::IdAll;
  return std::nullopt;
}

struct Planner::Impl {
  Evaluator* evaluator = nullptr;
  std::unique_ptr<Evaluator> owned;
  std::shared_ptr<const engine::CompiledDomain> compiled;
  // One search workspace for every plan() and replay(): its buffers keep their capacity.
  std::unique_ptr<engine::Search> workspace;
  engine::Search& search(const PlanOptions& options) {
    if (!workspace) workspace = std::make_unique<engine::Search>(*compiled, *evaluator, options);
    else workspace->reset(options);
    return *workspace;
  }
};

Planner::Planner(const Domain& domain, Evaluator& evaluator) : impl_(std::make_unique<Impl>()) {
  impl_->evaluator = &evaluator;
  impl_->compiled = compile(domain, evaluator);
}

std::shared_ptr<const engine::CompiledDomain> Planner::compile(const Domain& domain, Evaluator& evaluator) {
  return std::make_shared<const engine::CompiledDomain>(engine::compile_domain(domain, evaluator));
}

Planner::Planner(std::shared_ptr<const engine::CompiledDomain> compiled, Evaluator& evaluator)
    : impl_(std::make_unique<Impl>()) {
  impl_->evaluator = &evaluator;
  impl_->compiled = std::move(compiled);
}

Planner::Planner(const Domain& domain, std::unique_ptr<Evaluator> owned) : impl_(std::make_unique<Impl>()) {
  impl_->owned = std::move(owned);
  impl_->evaluator = impl_->owned.get();
  impl_->compiled = compile(domain, *impl_->evaluator);
}

Planner::~Planner() = default;

PlanResult Planner::plan(const Problem& problem, const PlanOptions& options) {
  engine::Search& search = impl_->search(options);
  const engine::CompiledTasks tasks = search.add_problem_tasks(problem);
  search.load_state(problem);
  return search.run(tasks, problem.loc);
}

VerifyResult Planner::verify(const Problem& problem, const std::vector<Value>& actions, const SearchLimits& limits,
                             bool internal_steps, const NamedSymbols* named, const StepHints* hints) {
  if (hints != nullptr && hints->size() != actions.size())
    throw Error(fmt::format("{} step hints for a plan of {} steps", hints->size(), actions.size()));
  for (Value a : actions) {
    if (!a.is_cons() || !lisp::car(a).is_symbol() || lisp::car(a).is_nil())
      throw Error("expected a ground operator (name args...) in the plan, found " + lisp::print(a));
  }
  PlanOptions options;
  options.limits = limits;
  options.record_tree = true;
  engine::Search& search = impl_->search(options);
  const engine::CompiledTasks tasks = search.add_problem_tasks(problem);
  search.load_state(problem);
  return search.verify(tasks, problem.loc, actions, internal_steps, named, hints);
}

ReplayResult Planner::replay(const Problem& problem, const std::vector<Value>& actions, const SearchLimits& limits) {
  PlanOptions options;
  options.limits = limits;
  engine::Search& search = impl_->search(options);
  search.load_state(problem);
  return search.replay(actions);
}

ReplayResult Planner::replay_traced(const Problem& problem, const std::vector<Value>& actions,
                                    std::vector<StepTrace>& trace, const SearchLimits& limits) {
  PlanOptions options;
  options.limits = limits;
  engine::Search& search = impl_->search(options);
  search.load_state(problem);
  trace.clear();
  return search.replay(actions, &trace);
}

}  // namespace sc::shop
