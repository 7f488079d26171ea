#include "shop/causal/plan_replayer.hpp"

#include <fmt/format.h>

#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop {

namespace {

plan::TracedAtom traced_atom(Value atom) {
  plan::TracedAtom out;
  out.predicate = lisp::print(lisp::car(atom));
  for (Value arg : lisp::ListRange(lisp::cdr(atom))) out.args.push_back(lisp::print(arg));
  return out;
}

plan::TracedPattern traced_pattern(const AtomPattern& p) {
  plan::TracedPattern out;
  out.predicate = lisp::SymbolTable::global().name(p.predicate);
  out.any_arity = p.any_arity;
  for (size_t i = 0; i < p.args.size(); ++i)
    out.args.push_back(p.bound[i] ? std::optional<std::string>(lisp::print(p.args[i])) : std::nullopt);
  return out;
}

}  // namespace

PlanReplayer::PlanReplayer(const Domain& domain, const Problem& problem, lisp::Interpreter& interpreter,
                           const plan::Plan& plan, const SearchLimits& limits)
    : problem_(problem), planner_(domain, interpreter), limits_(limits) {
  std::string text;
  for (const auto& action : plan.actions) text += plan::action_text(action) + "\n";
  for (const auto& form : parsers::read_lisp_string("<plan actions>", text)) actions_.push_back(form.value);
  if (actions_.size() != plan.actions.size())
    throw Error(fmt::format("the plan's {} actions read as {} Lisp data", plan.actions.size(), actions_.size()));
}

bool PlanReplayer::replays(const std::vector<int>& order, std::string* why) {
  std::vector<Value> actions;
  actions.reserve(order.size());
  for (int i : order) actions.push_back(actions_[static_cast<size_t>(i)]);
  ReplayResult r = planner_.replay(problem_, actions, limits_);
  if (!r.ok && why != nullptr)
    *why = fmt::format("step {} {}: {}", r.failed_step + 1, lisp::print(actions[r.failed_step]), r.reason);
  return r.ok;
}

plan::CausalTrace PlanReplayer::trace() {
  std::vector<StepTrace> steps;
  ReplayResult r = planner_.replay_traced(problem_, actions_, steps, limits_);
  if (!r.ok)
    throw Error(fmt::format("the plan does not replay: step {} {}: {}", r.failed_step + 1,
                            lisp::print(actions_[r.failed_step]), r.reason));
  plan::CausalTrace out;
  for (Value atom : problem_.state) out.initial.push_back(traced_atom(atom));
  for (size_t i = 0; i < steps.size(); ++i) {
    plan::TracedStep step;
    for (Value arg : lisp::ListRange(lisp::cdr(actions_[i]))) step.action_args.push_back(lisp::print(arg));
    for (const auto& read : steps[i].reads) step.reads.push_back(traced_pattern(read));
    for (const auto* list : {&steps[i].deletes, &steps[i].adds, &steps[i].protections_deleted, &steps[i].protections_added})
      for (Value atom : *list) step.changes.push_back(traced_atom(atom));
    out.steps.push_back(std::move(step));
  }
  return out;
}

}  // namespace sc::shop
