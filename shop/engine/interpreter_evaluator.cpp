// The production Evaluator: SHOP forms run on the project's Lisp interpreter, and the
// planner's state is visible to helper code through query-current-state.
#include <vector>

#include "lisp/interpreter.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"

namespace sc::shop {

namespace {

class InterpreterEvaluator : public Evaluator {
 public:
  explicit InterpreterEvaluator(lisp::Interpreter& interp) : interp_(interp) {
    // Each evaluator answers query-current-state from its own planner's state: a fork's
    // interpreter inherits this definition from its origin and gets its own here.
    interp_.define_function(lisp::intern("QUERY-CURRENT-STATE"), [this](std::span<const Value> args, SourceLoc) {
      if (view_ == nullptr || args.empty() || !args[0].is_symbol()) return lisp::NIL;
      return lisp::list_from(view_->atoms_of(args[0].as_symbol()));
    });
  }
  uint32_t compile(Value form, const std::function<int(SymbolId)>& slot_of, SourceLoc loc) override {
    forms_.push_back(interp_.compile(
        form,
        [&slot_of](SymbolId v) -> std::optional<uint32_t> {
          int s = slot_of(v);
          if (s < 0) return std::nullopt;
          return static_cast<uint32_t>(s);
        },
        loc));
    return static_cast<uint32_t>(forms_.size() - 1);
  }
  Value run(uint32_t handle, const Value* slots) override { return interp_.run(forms_[handle], slots); }
  Value funcall(Value function, std::span<const Value> args, SourceLoc loc) override {
    return interp_.funcall(function, args, loc);
  }
  void set_state_view(const StateView* view) override { view_ = view; }
  void set_poll(std::function<void()> poll) override { interp_.set_poll(std::move(poll)); }
  [[nodiscard]] std::unique_ptr<Evaluator> fork() const override {
    std::unique_ptr<InterpreterEvaluator> copy(new InterpreterEvaluator(interp_.fork()));
    copy->forms_ = forms_;  // shared, immutable code
    return copy;
  }

 private:
  explicit InterpreterEvaluator(std::unique_ptr<lisp::Interpreter> own) : InterpreterEvaluator(*own) {
    own_ = std::move(own);
  }
  std::unique_ptr<lisp::Interpreter> own_;  // a fork's interpreter (declared first: destroyed last)
  lisp::Interpreter& interp_;
  std::vector<lisp::CompiledForm> forms_;
  const StateView* view_ = nullptr;
};

}  // namespace

std::unique_ptr<Evaluator> make_interpreter_evaluator(lisp::Interpreter& interpreter) {
  return std::make_unique<InterpreterEvaluator>(interpreter);
}

Planner::Planner(const Domain& domain, lisp::Interpreter& interpreter)
    : Planner(domain, make_interpreter_evaluator(interpreter)) {}

}  // namespace sc::shop
