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

// Plans the first problem; each plan as one string "(!A X) (!B Y)" (costs omitted).
std::vector<std::string> plans(const std::string& text, PlanOptions::Which which = PlanOptions::Which::First,
                               PlanResult* result = nullptr, PlanOptions options = {});

}  // namespace sc::shop::testing
