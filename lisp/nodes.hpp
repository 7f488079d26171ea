#pragma once
// Internal: the node classes shared by the compiler files (variables, calls, closures,
// sequencing). Control-flow and place nodes live next to their special-form compilers.
#include <vector>

#include "lisp/compiler.hpp"

namespace sc::lisp {

struct ConstNode final : Node {
  ConstNode(Value v, SourceLoc l) : Node(l), value(v) {}
  Value eval(State&, Ctx&) const override { return value; }
  Value value;
};

struct LocalRef final : Node {
  LocalRef(const VarInfo* v, SourceLoc l) : Node(l), var(v) {}
  Value eval(State&, Ctx& cx) const override {
    Value v = cx.frame[var->slot];
    return var->boxed ? as_cons(v).car : v;
  }
  bool eval_integer(State& st, Ctx& cx, int128& out, Value& other) const override {
    return split_integer(eval(st, cx), out, other);
  }
  const VarInfo* var;
};

// The element (row, column) of a rank-2 array when the subscripts are fixnums within its
// dimensions, else nullptr (negative fixnums wrap around and fail the bounds test).
inline const Value* element_in_bounds(Value array, Value row, Value column) {
  if (!array.is_kind(Kind::Vector) || !row.is_fixnum() || !column.is_fixnum()) return nullptr;
  const auto& vec = *static_cast<const Vector*>(array.as_object());
  if (vec.dimensions.size() != 2) return nullptr;
  const auto r = static_cast<uint64_t>(row.as_fixnum()), c = static_cast<uint64_t>(column.as_fixnum());
  if (r >= vec.dimensions[0] || c >= vec.dimensions[1]) return nullptr;
  return &vec.items[r * vec.dimensions[1] + c];
}

// An argument of a fast node (arithmetic, comparisons, AREF), read without a virtual call
// when it is a lexical variable, a constant, or (aref a i j) of three lexical variables:
// the leaves of most numeric helper code.
class Operand {
 public:
  explicit Operand(NodePtr n);
  Value eval(State& st, Ctx& cx) const {
    switch (kind_) {
      case Kind::Local: return local(0, cx);
      case Kind::Const: return constant_;
      case Kind::LocalAref2:
        if (const Value* e = element_in_bounds(local(0, cx), local(1, cx), local(2, cx))) return *e;
        break;  // the node reports the error
      case Kind::Other: break;
    }
    return node_->eval(st, cx);
  }
  bool eval_integer(State& st, Ctx& cx, int128& out, Value& other) const {
    if (kind_ == Kind::Other) return node_->eval_integer(st, cx, out, other);
    return split_integer(eval(st, cx), out, other);
  }
  // The lexical variable this operand reads, or nullptr.
  [[nodiscard]] const VarInfo* variable() const { return kind_ == Kind::Local ? vars_[0] : nullptr; }
  // The constant this operand is, or nullptr.
  [[nodiscard]] const Value* constant() const { return kind_ == Kind::Const ? &constant_ : nullptr; }
  // Reading it has no effects and gives the same value until a variable is assigned.
  [[nodiscard]] bool is_pure_read() const { return kind_ == Kind::Local || kind_ == Kind::Const; }

 private:
  enum class Kind : uint8_t { Local, Const, LocalAref2, Other };
  Value local(int k, const Ctx& cx) const {
    Value v = cx.frame[vars_[k]->slot];
    return vars_[k]->boxed ? as_cons(v).car : v;
  }
  NodePtr node_;
  Kind kind_ = Kind::Other;
  const VarInfo* vars_[3] = {nullptr, nullptr, nullptr};
  Value constant_;
};
// The three variables of (aref a i j) when the node is that AREF of lexical variables.
bool local_aref2(const Node* node, const VarInfo* (&vars)[3]);
// For DO: when `step` is (+ var 1) or (1+ var) and `end_test` is (>= var limit) with `limit`
// a lexical variable or a constant, the limit operand (owned by end_test); else nullptr.
const Operand* counting_loop_limit(const Node* end_test, const Node* step, const VarInfo* var);
inline std::vector<Operand> operands(std::vector<NodePtr> nodes) {
  std::vector<Operand> out;
  out.reserve(nodes.size());
  for (auto& n : nodes) out.emplace_back(std::move(n));
  return out;
}

struct CapturedRef final : Node {
  CapturedRef(uint32_t i, SourceLoc l) : Node(l), index(i) {}
  Value eval(State&, Ctx& cx) const override { return as_cons(cx.closure->captured[index]).car; }
  uint32_t index;
};

// A SHOP slot in an evaluated position: the slot's value is evaluated as a form.
struct ShopEval final : Node {
  ShopEval(uint32_t s, SourceLoc l) : Node(l), slot(s) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = cx.shop[slot];
    if (v.is_fixnum() || v.is_single() || v.is_nil()) return v;
    return st.eval_datum(v, loc);
  }
  uint32_t slot;
};
// The raw value of a SHOP slot (inside quoted data).
struct ShopRaw final : Node {
  ShopRaw(uint32_t s, SourceLoc l) : Node(l), slot(s) {}
  Value eval(State&, Ctx& cx) const override { return cx.shop[slot]; }
  uint32_t slot;
};
// Evaluates the value of `inner` as a form (SHOP slots captured by a closure).
struct DatumEval final : Node {
  DatumEval(NodePtr i, SourceLoc l) : Node(l), inner(std::move(i)) {}
  Value eval(State& st, Ctx& cx) const override { return st.eval_datum(inner->eval(st, cx), loc); }
  NodePtr inner;
};

struct GlobalRef final : Node {
  GlobalRef(SymbolId n, SourceLoc l) : Node(l), name(n) {}
  Value eval(State& st, Ctx&) const override { return st.global_value(name, loc); }
  SymbolId name;
};

struct LocalSet final : Node {
  LocalSet(const VarInfo* v, NodePtr x, SourceLoc l) : Node(l), var(v), value(std::move(x)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = value->eval(st, cx);
    if (var->boxed) as_cons_mut(cx.frame[var->slot]).car = v;
    else cx.frame[var->slot] = v;
    return v;
  }
  const VarInfo* var;
  NodePtr value;
};

struct CapturedSet final : Node {
  CapturedSet(uint32_t i, NodePtr x, SourceLoc l) : Node(l), index(i), value(std::move(x)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = value->eval(st, cx);
    as_cons_mut(cx.closure->captured[index]).car = v;
    return v;
  }
  uint32_t index;
  NodePtr value;
};

struct GlobalSet final : Node {
  GlobalSet(SymbolId n, NodePtr x, SourceLoc l) : Node(l), name(n), value(std::move(x)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = value->eval(st, cx);
    st.global_cell(name) = v;
    return v;
  }
  SymbolId name;
  NodePtr value;
};

struct PrognNode final : Node {
  PrognNode(std::vector<NodePtr> f, SourceLoc l) : Node(l), forms(std::move(f)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = NIL;
    for (const auto& f : forms) v = f->eval(st, cx);
    return v;
  }
  std::vector<NodePtr> forms;
};

struct BlockNode final : Node {
  BlockNode(const BlockTag* t, NodePtr b, SourceLoc l) : Node(l), tag(t), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override;
  const BlockTag* tag;
  NodePtr body;
};

// Creates a closure of a compiled lambda, filling its captured boxes.
struct MakeClosure final : Node {
  MakeClosure(const Lambda* f, SourceLoc l) : Node(l), fn(f) {}
  Value eval(State& st, Ctx& cx) const override;
  const Lambda* fn;
};

// Evaluated arguments on the value stack for the duration of a call.
template <typename F>
Value with_args(State& st, Ctx& cx, const std::vector<NodePtr>& args, SourceLoc loc, F&& f) {
  StackMark mark(st);
  Value* base = st.push(args.size(), loc);
  for (size_t i = 0; i < args.size(); ++i) base[i] = args[i]->eval(st, cx);
  return f(std::span<const Value>(base, args.size()));
}

struct CallNamed final : Node {
  CallNamed(SymbolId f, std::vector<NodePtr> a, SourceLoc l) : Node(l), fn(f), args(std::move(a)) {}
  Value eval(State& st, Ctx& cx) const override {
    return with_args(st, cx, args, loc, [&](std::span<const Value> a) { return st.call(fn, a, loc); });
  }
  SymbolId fn;
  std::vector<NodePtr> args;
};

// A call of a standard native function, resolved at compile time.
struct CallNative final : Node {
  CallNative(SymbolId f, const State::FunctionCell& c, std::vector<NodePtr> a, SourceLoc l)
      : Node(l), fn(f), native(c.native), min_args(c.min_args), max_args(c.max_args), args(std::move(a)) {}
  Value eval(State& st, Ctx& cx) const override {
    if (args.size() < min_args || args.size() > max_args) arg_count_error(fn, args.size(), loc);
    return with_args(st, cx, args, loc, [&](std::span<const Value> a) { return native(st, a, loc); });
  }
  SymbolId fn;
  State::NativeFn native;
  uint16_t min_args, max_args;
  std::vector<NodePtr> args;
};

// Calls the function value of `fn` (FUNCALL, local functions, ((lambda ...) ...)).
struct CallValue final : Node {
  CallValue(NodePtr f, std::vector<NodePtr> a, SourceLoc l) : Node(l), fn(std::move(f)), args(std::move(a)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value f = fn->eval(st, cx);
    return with_args(st, cx, args, loc, [&](std::span<const Value> a) { return st.funcall(f, a, loc); });
  }
  NodePtr fn;
  std::vector<NodePtr> args;
};

struct HostSpecialNode final : Node {
  HostSpecialNode(SymbolId f, Value fm, SourceLoc l) : Node(l), fn(f), form(fm) {}
  Value eval(State& st, Ctx&) const override;
  SymbolId fn;
  Value form;
};

// A quoted datum containing SHOP variables: rebuilt with the slot values at run time.
struct QuoteTemplate final : Node {
  // Returns null when the datum holds no SHOP slot (then it is a plain constant).
  static NodePtr build(Compiler& c, Value datum, SourceLoc loc);
  QuoteTemplate(Value d, SourceLoc l) : Node(l), datum(d) {}
  Value eval(State& st, Ctx& cx) const override;
  Value instantiate(State& st, Ctx& cx, Value d, size_t& next) const;
  Value datum;
  std::vector<SymbolId> hole_names;  // the SHOP variables, in depth-first order of occurrence
  std::vector<NodePtr> holes;        // their raw slot readers
};

// Specialised nodes for arithmetic and comparisons with fixnum fast paths (null if none).
NodePtr make_fast_call(SymbolId fn, const State::FunctionCell& cell, std::vector<NodePtr> args, SourceLoc loc);

}  // namespace sc::lisp
