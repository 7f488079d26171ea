#pragma once
// The engine's only dependency on Lisp evaluation: compile a form once against the slots of
// a schema's binding frame, run it many times. "Substitute the bindings, then eval"
// semantics; an unbound SHOP variable is passed as the variable symbol itself.
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::lisp {
class Interpreter;
}

namespace sc::shop {

using lisp::SymbolId;
using lisp::Value;

// Read access to the planner's current state for Lisp helpers (query-current-state).
class StateView {
 public:
  virtual ~StateView() = default;
  // The atoms of `predicate` in SHOP3's list order (most recently inserted first).
  virtual std::vector<Value> atoms_of(SymbolId predicate) const = 0;
  // How far the current path has come: the plan's actions it reproduced while a plan is
  // verified, else its steps that are not internal (!!) operators. The HDDL failure memo (shop/hddl/state_key.hpp) keys on it.
  [[nodiscard]] virtual uint64_t progress() const { return 0; }
  // A hash of the current state's atoms, internal %name predicates left out (the HDDL
  // front end's state key); kept up to date by the state, so reading it costs nothing.
  [[nodiscard]] virtual uint64_t fingerprint() const { return 0; }
};

class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // `slot_of(var)` gives the frame slot of a SHOP variable (or -1: not a slot). Returns a
  // handle for run(). Throws sc::Error for forms outside the supported subset.
  virtual uint32_t compile(Value form, const std::function<int(SymbolId)>& slot_of, SourceLoc loc) = 0;
  virtual Value run(uint32_t handle, const Value* slots) = 0;
  // FUNCALL of a function designator (for :sort-by predicates).
  virtual Value funcall(Value function, std::span<const Value> args, SourceLoc loc) = 0;
  // The planner announces its state while planning (nullptr when done).
  virtual void set_state_view(const StateView* view) = 0;
  // While planning, a check of the search limits that long-running evaluation calls from
  // time to time (it throws LimitReached); empty when done. Evaluators whose forms always
  // finish quickly may ignore it.
  virtual void set_poll(std::function<void()> poll) { (void)poll; }
  // An evaluator for a planner on another thread: it runs every form this one has compiled,
  // under the same handle, with evaluation state of its own, so that a domain compiled
  // through this evaluator can be planned on several threads at once, each through its own
  // fork. Forms it compiles later (a problem's) are its own. Null when this evaluator
  // cannot fork; then the domain's planners must take turns on it. Fork while this
  // evaluator is not planning.
  [[nodiscard]] virtual std::unique_ptr<Evaluator> fork() const { return nullptr; }
};

// The production evaluator: lisp::Interpreter, with `query-current-state` registered. Its
// fork() evaluates on a lisp::Interpreter::fork of `interpreter` (see there for what the
// forks share), which must therefore outlive the forks and not load anything while they run.
std::unique_ptr<Evaluator> make_interpreter_evaluator(lisp::Interpreter& interpreter);

}  // namespace sc::shop
