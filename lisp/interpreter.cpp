#include "lisp/interpreter.hpp"

#include <iostream>
#include <utility>

#include "lisp/compiler.hpp"
#include "lisp/interpreter_state.hpp"
#include "lisp/nodes.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

// ------------------------------------------------------------------------- errors
void type_error(Value v, const char* type, SourceLoc loc) {
  throw Error(fmt::format("The value {} is not of type {}", print(v), type), loc);
}

void arg_count_error(SymbolId fn, size_t given, SourceLoc loc) {
  throw Error(fmt::format("invalid number of arguments to {}: {}", SymbolTable::global().name(fn), given), loc);
}

std::string describe_form(Value form) {
  std::string text = print(form);
  if (text.size() > 60 && form.is_cons()) text = fmt::format("({} …)", print(as_cons(form).car));
  return text;
}

// ------------------------------------------------------------------------- state
namespace {

// The spare value stack of this thread (State::acquire_stack). The pointer and the flag are
// trivially destructible, so an interpreter destroyed after the thread's spare was released
// (a static one, at exit) still finds them and frees its stack instead of keeping it.
thread_local Value* t_spare_stack = nullptr;
thread_local bool t_spare_closed = false;
struct SpareStackRelease {
  SpareStackRelease() = default;
  SpareStackRelease(const SpareStackRelease&) = delete;
  SpareStackRelease& operator=(const SpareStackRelease&) = delete;
  ~SpareStackRelease() {
    ::operator delete(std::exchange(t_spare_stack, nullptr));
    t_spare_closed = true;
  }
};
thread_local SpareStackRelease t_spare_release;

}  // namespace

Value* Interpreter::State::acquire_stack() {
  if (Value* spare = std::exchange(t_spare_stack, nullptr)) return spare;
  return static_cast<Value*>(::operator new(kStackSlots * sizeof(Value)));
}

void Interpreter::State::StackRelease::operator()(Value* p) const {
  if (t_spare_stack == nullptr && !t_spare_closed) {
    (void)&t_spare_release;  // constructed on first use, so that it releases the spare at thread exit
    t_spare_stack = p;
  } else {
    ::operator delete(p);
  }
}

Interpreter::State::State(Interpreter& owner)
    : self(owner), out(&std::cout) {}

void Interpreter::State::native(const char* name, NativeFn fn, uint16_t min_args, uint16_t max_args) {
  FunctionCell& c = cell(intern(name));
  c.kind = FunctionCell::Kind::Native;
  c.standard = true;
  c.native = fn;
  c.min_args = min_args;
  c.max_args = max_args;
}

void Interpreter::State::declare(SymbolId id, uint8_t flags) {
  var_flags.at(id) |= flags;
}

Value Interpreter::State::global_value(SymbolId id, SourceLoc loc) const {
  if (const Value v = bound_value(id); v != kUnbound) return v;
  throw Error(fmt::format("The variable {} is unbound", print(Value::symbol(id))), loc);
}

void Interpreter::State::set_global_value(SymbolId id, Value v, SourceLoc loc) {
  if (is_constant(id)) throw Error(fmt::format("{} is a constant and cannot be set", SymbolTable::global().name(id)), loc);
  global_cell(id) = v;
}

Value Interpreter::State::call(SymbolId fn, std::span<const Value> args, SourceLoc loc) {
  const FunctionCell* c = find_cell(fn);
  if (!c) throw Error(fmt::format("The function {} is undefined", print(Value::symbol(fn))), loc);
  return call_cell(*c, fn, args, loc);
}

Value Interpreter::State::call_cell(const FunctionCell& c, SymbolId fn, std::span<const Value> args, SourceLoc loc) {
  using K = FunctionCell::Kind;
  switch (c.kind) {
    case K::Native:
      if (args.size() < c.min_args || args.size() > c.max_args) arg_count_error(fn, args.size(), loc);
      return c.native(*this, args, loc);
    case K::Host: return c.host(args, loc);
    case K::Lambda: return call_lambda(*c.lambda, c.closure, args, loc);
    case K::HostSpecial:
    case K::Macro:
      throw Error(fmt::format("{} is a macro or special operator, not a function", SymbolTable::global().name(fn)), loc);
    case K::Undefined: break;
  }
  throw Error(fmt::format("The function {} is undefined", print(Value::symbol(fn))), loc);
}

Value Interpreter::State::funcall(Value f, std::span<const Value> args, SourceLoc loc) {
  if (f.is_symbol()) return call(f.as_symbol(), args, loc);
  if (f.is_kind(Kind::Function)) {
    const Function& fn = as_function(f);
    if (fn.code) return call_lambda(*static_cast<const Lambda*>(fn.code), &fn, args, loc);
    return call(fn.name, args, loc);
  }
  type_error(f, "FUNCTION", loc);
}

Value Interpreter::State::call_lambda(const Lambda& fn, const Function* closure, std::span<const Value> args, SourceLoc loc) {
  // The C++ stack is the Lisp control stack: measure how much of it the nested calls use.
  char here;
  auto address = reinterpret_cast<uintptr_t>(&here);
  if (depth == 0) stack_base = address;
  if ((stack_base > address && stack_base - address > kStackBudget) || depth >= kMaxDepth)
    throw Error(fmt::format("Lisp control stack exhausted after {} nested calls", depth), loc);
  struct Depth {
    uint32_t& d;
    explicit Depth(uint32_t& x) : d(x) { ++d; }
    ~Depth() { --d; }
  } depth_guard(depth);
  tick();
  StackMark mark(*this);
  Value* frame = push(fn.frame_size, loc);
  Ctx cx{frame, closure, nullptr};
  auto bind = [&](const VarInfo* v, Value value) { frame[v->slot] = v->boxed ? Heap::global().cons(value, NIL) : value; };
  const LambdaList& p = fn.params;
  size_t n = args.size();
  size_t positional = p.required.size() + p.optional.size();
  if (n < p.required.size() || (n > positional && !p.rest && !p.has_keys)) arg_count_error(fn.name, n, loc);
  size_t i = 0;
  for (const VarInfo* v : p.required) bind(v, args[i++]);
  for (const auto& o : p.optional) {
    bool given = i < n;
    bind(o.var, given ? args[i] : (o.init ? o.init->eval(*this, cx) : NIL));
    if (o.supplied) bind(o.supplied, boolean(given));
    if (given) ++i;
  }
  if (p.rest) {
    Value rest = NIL;
    for (size_t j = n; j > i; --j) rest = Heap::global().cons(args[j - 1], rest);
    bind(p.rest, rest);
  }
  if (p.has_keys) {
    if ((n - i) % 2 != 0) throw Error(fmt::format("odd number of &KEY arguments to {}", SymbolTable::global().name(fn.name)), loc);
    if (!p.allow_other_keys) {
      static const SymbolId allow = well_known(":ALLOW-OTHER-KEYS");
      for (size_t j = i; j < n; j += 2) {
        bool known = args[j] == Value::symbol(allow);
        for (const auto& k : p.keys) known = known || args[j] == Value::symbol(k.keyword);
        if (!known)
          throw Error(fmt::format("unknown &KEY argument {} to {}", print(args[j]), SymbolTable::global().name(fn.name)), loc);
      }
    }
    for (const auto& k : p.keys) {
      const Value* found = nullptr;
      for (size_t j = i; j + 1 < n && !found; j += 2)
        if (args[j] == Value::symbol(k.keyword)) found = &args[j + 1];
      bind(k.var, found ? *found : (k.init ? k.init->eval(*this, cx) : NIL));
      if (k.supplied) bind(k.supplied, boolean(found != nullptr));
    }
  }
  for (const auto& [v, init] : p.aux) bind(v, init ? init->eval(*this, cx) : NIL);
  return fn.body->eval(*this, cx);
}

Value Interpreter::State::eval_datum(Value v, SourceLoc loc) {
  if (v.is_symbol()) {
    SymbolId id = v.as_symbol();
    if (id == S::NIL || id == S::T || SymbolTable::global().info(id).keyword) return v;
    return global_value(id, loc);
  }
  if (v.is_cons()) return eval_form(v, loc);
  return v;
}

Value Interpreter::State::eval_form(Value form, SourceLoc loc) {
  Code code;
  Compiler c(*this, nullptr, code);
  code.root = c.form(form, loc);
  StackMark mark(*this);
  Ctx cx{push(code.frame_size, loc), nullptr, nullptr};
  return code.root->eval(*this, cx);
}

void Interpreter::State::write(const std::string& text) {
  if (!text.empty()) at_line_start = text.back() == '\n';
  if (out) {
    *out << text;
    out->flush();
  }
}

// ------------------------------------------------------------------------- API
uint32_t CompiledForm::slots_needed() const { return code_ ? code_->slots_needed : 0; }
bool CompiledForm::is_constant() const { return code_ && code_->constant; }
Value CompiledForm::constant_value() const { return code_ ? code_->constant_value : NIL; }

Interpreter::Interpreter() : state_(std::make_unique<State>(*this)) {
  State& st = *state_;
  register_number_builtins(st);
  register_list_builtins(st);
  register_sequence_builtins(st);
  register_data_builtins(st);
  register_format_builtins(st);
  auto constant = [&](const char* name, Value v) {
    SymbolId id = intern(name);
    st.global_cell(id) = v;
    st.declare(id, State::kSpecial | State::kConstant);
  };
  constant("NIL", NIL);
  constant("T", T);
  constant("MOST-POSITIVE-FIXNUM", make_integer(int128{(int64_t{1} << 62) - 1}));  // SBCL x86-64
  constant("MOST-NEGATIVE-FIXNUM", make_integer(int128{-(int64_t{1} << 62)}));
  constant("PI", Heap::global().make_double(3.141592653589793));
  constant("MOST-POSITIVE-SINGLE-FLOAT", Value::single(3.4028235e38f));
  constant("MOST-POSITIVE-DOUBLE-FLOAT", Heap::global().make_double(1.7976931348623157e308));
  for (const char* name : {"*LOAD-TRUENAME*", "*COMPILE-FILE-TRUENAME*", "*LOAD-PATHNAME*"}) {
    st.global_cell(intern(name)) = NIL;
    st.declare(intern(name), State::kSpecial);
  }
}

Interpreter::~Interpreter() = default;

Interpreter::Interpreter(Forked) : state_(std::make_unique<State>(*this)) {}

std::unique_ptr<Interpreter> Interpreter::fork() const {
  std::unique_ptr<Interpreter> copy(new Interpreter(Forked{}));
  State& to = copy->state();
  to.cells = state_->cells;
  to.globals = state_->globals;
  to.var_flags = state_->var_flags;
  to.out = state_->out;
  to.at_line_start = state_->at_line_start;
  return copy;
}

Value Interpreter::eval(Value form, SourceLoc loc) { return state_->eval_form(form, loc); }

CompiledForm Interpreter::compile(Value form, const SlotResolver& slots, SourceLoc loc) {
  auto code = std::make_shared<Code>();
  Compiler c(*state_, &slots, *code);
  code->root = c.form(form, loc);
  if (auto* k = dynamic_cast<const ConstNode*>(code->root.get())) {
    code->constant = true;
    code->constant_value = k->value;
  }
  return CompiledForm(std::move(code));
}

Value Interpreter::run(const CompiledForm& form, const Value* slots) {
  if (form.empty()) return NIL;
  const Code& code = *form.code_;
  if (code.frame_size == 0) {
    Ctx cx{nullptr, nullptr, slots};
    return code.root->eval(*state_, cx);
  }
  StackMark mark(*state_);
  Ctx cx{state_->push(code.frame_size, code.root->loc), nullptr, slots};
  return code.root->eval(*state_, cx);
}

Value Interpreter::funcall(Value function, std::span<const Value> args, SourceLoc loc) {
  return state_->funcall(function, args, loc);
}

void Interpreter::define_function(SymbolId name, Builtin fn) {
  State::FunctionCell& c = state_->cell(name);
  if (c.standard)
    throw Error(fmt::format("cannot redefine the Common Lisp function {}", SymbolTable::global().name(name)));
  c = {};
  c.kind = State::FunctionCell::Kind::Host;
  c.host = std::move(fn);
}

void Interpreter::define_special(SymbolId name, Special fn) {
  State::FunctionCell& c = state_->cell(name);
  if (c.standard)
    throw Error(fmt::format("cannot redefine the Common Lisp function {}", SymbolTable::global().name(name)));
  c = {};
  c.kind = State::FunctionCell::Kind::HostSpecial;
  c.special = std::move(fn);
}

bool Interpreter::fboundp(SymbolId name) const { return state_->find_cell(name) != nullptr; }

void Interpreter::set_global(SymbolId name, Value value) {
  state_->global_cell(name) = value;
  state_->declare(name, State::kSpecial);
}

std::optional<Value> Interpreter::global(SymbolId name) const {
  if (const Value v = state_->bound_value(name); v != kUnbound) return v;
  return std::nullopt;
}

void Interpreter::set_output(std::ostream* out) { state_->out = out; }
void Interpreter::set_poll(std::function<void()> poll) { state_->poll = std::move(poll); }

void Interpreter::load_toplevel(Value form, SourceLoc loc) { state_->eval_form(form, loc); }

}  // namespace sc::lisp
