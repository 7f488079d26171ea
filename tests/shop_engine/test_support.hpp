#pragma once
// Test scaffolding for the engine: a tiny evaluator for the arithmetic the hand-written
// domains use (so engine tests do not depend on the full interpreter), and a minimal reader
// of defdomain/defproblem text into shop::Domain / shop::Problem.
#include <memory>
#include <string>
#include <vector>

#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::testing {

class TinyEvaluator : public Evaluator {
 public:
  TinyEvaluator();
  ~TinyEvaluator() override;
  uint32_t compile(Value form, const std::function<int(SymbolId)>& slot_of, SourceLoc loc) override;
  Value run(uint32_t handle, const Value* slots) override;
  Value funcall(Value function, std::span<const Value> args, SourceLoc loc) override;
  void set_state_view(const StateView* view) override { view_ = view; }
  const StateView* view_ = nullptr;
  struct Node;

 private:
  Value eval(const Node& n, const Value* slots);
  std::vector<std::unique_ptr<Node>> forms_;
};

struct Loaded {
  Domain domain;
  std::vector<Problem> problems;
};
// Reads one defdomain and any defproblems from `text`.
Loaded load(const std::string& text);

// A domain and two problems for planners sharing one compiled domain. (safe ?x) holds
// through an axiom, so each protection check runs the prover's temporary goal (which once
// was appended to the compiled domain); (!cover ?x ?x) would delete what protects ?x, so the
// search backtracks past it; p1's task argument is a form, compiled with the problem. `note`
// is what job passes to !note: ?n, or a form of ?n. First plans, hand-checked: p1 puts a on b;
// p2 puts b on c (b itself is refused by the protection), then on d (c is no longer clear).
std::string guarded_jobs(const std::string& note);

// The first plan of `problem` on `planner`, as "(!A X) (!B Y) " followed by the plan tree's
// tasks ("no plan" when there is none).
std::string first_plan_and_tree(Planner& planner, const Problem& problem);

// Plans the first problem; each plan as one string "(!A X) (!B Y)" (costs omitted).
std::vector<std::string> plans(const std::string& text, PlanOptions::Which which = PlanOptions::Which::First,
                               PlanResult* result = nullptr, PlanOptions options = {});

}  // namespace sc::shop::testing
