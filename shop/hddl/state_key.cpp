#include "shop/hddl/state_key.hpp"

#include <cstdint>
#include <unordered_set>

namespace sc::shop::hddl {
namespace {

uint64_t mix(uint64_t x) {  // splitmix64's finaliser
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// An atom (pred args...) of symbols and numbers: its elements' tagged words, in order.
uint64_t atom_hash(Value atom) {
  uint64_t h = 0x51ed270b27a3c5f1ULL;
  for (Value v = atom; v.is_cons(); v = lisp::cdr(v)) h = mix(h ^ lisp::car(v).bits());
  return h;
}

class StateKeyEvaluator : public Evaluator {
 public:
  explicit StateKeyEvaluator(lisp::Interpreter& interpreter) : inner_(make_interpreter_evaluator(interpreter)) {
    interpreter.define_function(lisp::intern("%STATE-KEY"), [this](std::span<const Value>, SourceLoc) {
      return Value::fixnum(static_cast<int64_t>((view_ != nullptr ? view_->fingerprint() : 0) >> 4));
    });
    // The failure memo's table (compile.hpp): (%VISIT method args... key progress) records
    // and answers whether it was new, (%LEFT method args... key progress) erases;
    // (%PROGRESS) is how far the path has come (StateView::progress). Kept by the evaluator,
    // outside the search's trails, so backtracking leaves it.
    interpreter.define_function(lisp::intern("%PROGRESS"), [this](std::span<const Value>, SourceLoc) {
      return Value::fixnum(view_ != nullptr ? static_cast<int64_t>(view_->progress()) : 0);
    });
    auto record = [](std::span<const Value> args) {
      uint64_t h = 0x2545f4914f6cdd1dULL;
      for (Value v : args) h = mix(h ^ (v.is_cons() ? atom_hash(v) : v.bits()));
      return h;
    };
    interpreter.define_function(lisp::intern("%VISIT"), [this, record](std::span<const Value> args, SourceLoc) {
      return visited_.insert(record(args)).second ? Value::fixnum(1) : lisp::NIL;
    });
    interpreter.define_function(lisp::intern("%LEFT"), [this, record](std::span<const Value> args, SourceLoc) {
      visited_.erase(record(args));
      return Value::fixnum(1);
    });
  }
  uint32_t compile(Value form, const std::function<int(SymbolId)>& slot_of, SourceLoc loc) override {
    return inner_->compile(form, slot_of, loc);
  }
  Value run(uint32_t handle, const Value* slots) override { return inner_->run(handle, slots); }
  Value funcall(Value function, std::span<const Value> args, SourceLoc loc) override { return inner_->funcall(function, args, loc); }
  void set_state_view(const StateView* view) override {
    view_ = view;
    inner_->set_state_view(view);
  }
  void set_poll(std::function<void()> poll) override { inner_->set_poll(std::move(poll)); }

 private:
  std::unique_ptr<Evaluator> inner_;
  const StateView* view_ = nullptr;
  std::unordered_set<uint64_t> visited_;  // failure memo records (hashes)
};

}  // namespace

std::unique_ptr<Evaluator> make_evaluator(lisp::Interpreter& interpreter) {
  return std::make_unique<StateKeyEvaluator>(interpreter);
}

}  // namespace sc::shop::hddl
