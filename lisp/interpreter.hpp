#pragma once
// The evaluator of the Common Lisp subset that SHOP2/SHOP3 domain, helper and problem files
// use (documented in docs/lisp-subset.md). Forms are compiled into a tree of nodes with
// resolved variables and function cells, then run; `eval` is compile + run in the global
// environment. SHOP's `eval` / `call` / `assign` / cost / :sort-by expressions are compiled
// ONCE with a SlotResolver that maps SHOP variables (?x) to slots of the engine's binding
// array, and run many times without consing or re-parsing.
//
// Slot semantics are exactly those of SHOP's "substitute the bindings into the form, then
// call Lisp's eval": a slot in an evaluated position evaluates the slot's value as a form
// (numbers, strings, keywords, T and NIL are self-evaluating; a symbol is a global variable
// reference, so a slot holding the symbol B raises "The variable B is unbound" as SBCL does;
// a list is evaluated), while a slot inside a quoted datum yields the value itself. An
// unbound SHOP variable is represented by the variable symbol itself: a resolver that
// returns no slot for ?x, or a slot holding the symbol ?X, makes '?x the symbol ?X and an
// evaluated ?x an unbound-variable error.
//
// Every error (unsupported form, unbound variable, undefined function, wrong type, `error`
// called by user code) is an sc::Error carrying the location of the offending form.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::lisp {

class Interpreter;
struct Code;  // compiled node tree (lisp/compiled.hpp); opaque to users

// A host function: receives the evaluated arguments and the location of the call form.
using Builtin = std::function<Value(std::span<const Value> args, SourceLoc loc)>;
// A host special operator: receives the whole unevaluated form (head included) and its
// location. The SHOP loader registers defdomain, defproblem, make-problem, ... this way, so
// they work at top level and inside functions the file defines and calls.
using Special = std::function<Value(Value form, SourceLoc loc)>;
// Maps a SHOP variable symbol (name starting with '?') to a slot index, or no slot.
using SlotResolver = std::function<std::optional<uint32_t>(SymbolId variable)>;

// A compiled form. Cheap to copy (shared, immutable code); valid as long as the Interpreter
// that compiled it, and runs on it or on any fork() of it.
class CompiledForm {
 public:
  CompiledForm() = default;
  [[nodiscard]] bool empty() const { return code_ == nullptr; }
  // The highest slot index the form reads plus one (the binding array must be this long).
  [[nodiscard]] uint32_t slots_needed() const;
  // True when the form's value never changes (a self-evaluating datum or a quoted datum
  // without SHOP variables); then constant_value() is that value.
  [[nodiscard]] bool is_constant() const;
  [[nodiscard]] Value constant_value() const;

 private:
  friend class Interpreter;
  explicit CompiledForm(std::shared_ptr<const Code> code) : code_(std::move(code)) {}
  std::shared_ptr<const Code> code_;
};

class Interpreter {
 public:
  Interpreter();
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // An interpreter for another thread that starts where this one is: the same function
  // definitions (the code of defuns and macros is shared, never copied), global values and
  // declarations, and its own value stack, dynamic bindings, output position and poll.
  // CompiledForms of this interpreter run on the fork with the fork's state, so a global
  // that a helper sets changes the fork's value only. This interpreter must outlive the fork
  // and must not load or define anything while a fork exists. Shared as they are: the data
  // the globals point to (a helper that changes it in place, a PUTHASH into a table made at
  // load time, is not isolated) and host functions (one that keeps state of its own must be
  // defined again on the fork).
  [[nodiscard]] std::unique_ptr<Interpreter> fork() const;

  // ---- evaluation
  // Evaluates `form` in the global environment. `loc` is where the form itself was read
  // (sub-forms carry their own locations in their cons cells).
  Value eval(Value form, SourceLoc loc = {});
  // A top-level form of a loaded file: defun, defvar, defparameter, defconstant, defmacro,
  // setf/setq of globals, progn, eval-when (:execute / :load-toplevel bodies run),
  // in-package / defpackage / declaim / defclass (accepted and ignored: one namespace),
  // host specials (defdomain, defproblem, ...) and ordinary calls.
  void load_toplevel(Value form, SourceLoc loc);

  // ---- the compiler for SHOP's hot path
  CompiledForm compile(Value form, const SlotResolver& slots, SourceLoc loc = {});
  // Runs a compiled form; `slots` must hold slots_needed() values (may be null when 0).
  Value run(const CompiledForm& form, const Value* slots);

  // ---- functions
  // Calls a function designator (a symbol naming a function, #'name, or a closure), as
  // FUNCALL does; used for :sort-by predicates.
  Value funcall(Value function, std::span<const Value> args, SourceLoc loc = {});
  // Host extension points. Redefining a Common Lisp function of the subset is an error.
  void define_function(SymbolId name, Builtin fn);
  void define_special(SymbolId name, Special fn);
  [[nodiscard]] bool fboundp(SymbolId name) const;

  // ---- global (special) variables
  void set_global(SymbolId name, Value value);
  [[nodiscard]] std::optional<Value> global(SymbolId name) const;

  // Where `format t`, `print`, `princ`, `terpri` write (default: std::cout).
  void set_output(std::ostream* out);
  // Called every few thousand loop iterations and function calls while Lisp code runs, so
  // that a host's limits can stop a helper that loops (by throwing); empty: no calls.
  void set_poll(std::function<void()> poll);

  // Implementation state (function cells, global values, the value stack); defined in
  // lisp/interpreter_state.hpp.
  struct State;
  State& state() { return *state_; }

 private:
  struct Forked {};
  explicit Interpreter(Forked);
  std::unique_ptr<State> state_;
};

// Common Lisp truth: everything but NIL is true.
inline bool truthy(Value v) { return !v.is_nil(); }

}  // namespace sc::lisp
