#include "lisp/nodes.hpp"

#include <cmath>
#include <optional>

#include "lisp/format.hpp"
#include "lisp/numbers.hpp"
#include "lisp/sequences.hpp"

namespace sc::lisp {

Value BlockNode::eval(State& st, Ctx& cx) const {
  try {
    return body->eval(st, cx);
  } catch (const ReturnFrom& r) {
    if (r.block != tag) throw;
    return r.value;
  }
}

Value MakeClosure::eval(State&, Ctx& cx) const {
  Value f = Heap::global().closure(fn, static_cast<uint32_t>(fn->captures.size()));
  Value* boxes = as_function(f).captured;
  for (size_t i = 0; i < fn->captures.size(); ++i) {
    const CaptureSource& c = fn->captures[i];
    switch (c.from) {
      case CaptureSource::From::FrameVar: boxes[i] = cx.frame[c.var->slot]; break;
      case CaptureSource::From::ParentCapture: boxes[i] = cx.closure->captured[c.index]; break;
      case CaptureSource::From::ShopSlot: boxes[i] = Heap::global().cons(cx.shop[c.index], NIL); break;
    }
  }
  return f;
}

Value HostSpecialNode::eval(State& st, Ctx&) const {
  const auto* cell = st.find_cell(fn);
  if (!cell || cell->kind != State::FunctionCell::Kind::HostSpecial)
    throw Error(fmt::format("the operator {} is no longer defined", SymbolTable::global().name(fn)), loc);
  return cell->special(form, loc);
}

// ------------------------------------------------------------------ quote templates
namespace {
void collect_holes(Compiler& c, Value d, SourceLoc loc, std::vector<std::pair<SymbolId, NodePtr>>& holes) {
  while (true) {
    if (d.is_symbol()) {
      if (!SymbolTable::global().info(d.as_symbol()).variable) return;
      VarRef r = c.resolve(d.as_symbol());
      if (r.kind == VarRef::Kind::Shop) holes.emplace_back(d.as_symbol(), std::make_unique<ShopRaw>(r.index, loc));
      else if (r.kind == VarRef::Kind::CapturedShop)
        holes.emplace_back(d.as_symbol(), std::make_unique<CapturedRef>(r.index, loc));
      return;
    }
    if (!d.is_cons()) return;
    collect_holes(c, as_cons(d).car, loc, holes);
    d = as_cons(d).cdr;
  }
}
}  // namespace

NodePtr QuoteTemplate::build(Compiler& c, Value datum, SourceLoc loc) {
  std::vector<std::pair<SymbolId, NodePtr>> holes;
  collect_holes(c, datum, loc, holes);
  if (holes.empty()) return nullptr;
  auto t = std::make_unique<QuoteTemplate>(datum, loc);
  for (auto& [id, node] : holes) {
    t->hole_names.push_back(id);
    t->holes.push_back(std::move(node));
  }
  return t;
}

Value QuoteTemplate::instantiate(State& st, Ctx& cx, Value d, size_t& next) const {
  if (d.is_symbol()) {
    if (next < holes.size() && hole_names[next] == d.as_symbol()) return holes[next++]->eval(st, cx);
    return d;
  }
  if (!d.is_cons()) return d;
  const Cons& c = as_cons(d);
  Value head = instantiate(st, cx, c.car, next);
  Value tail = instantiate(st, cx, c.cdr, next);
  return Heap::global().cons(head, tail, c.car_loc);
}

Value QuoteTemplate::eval(State& st, Ctx& cx) const {
  size_t next = 0;
  return instantiate(st, cx, datum, next);
}

// ------------------------------------------------------------------ fast arithmetic
namespace {

enum class FastOp { Add, Sub, Lt, Gt, Le, Ge, NumEq, Inc, Dec, Eq, Eql, Equal, Not, Car, Cdr, Second, Third };

constexpr bool is_arithmetic(FastOp op) {
  return op == FastOp::Add || op == FastOp::Sub || op == FastOp::Inc || op == FastOp::Dec;
}
constexpr bool is_comparison(FastOp op) {
  return op == FastOp::Lt || op == FastOp::Gt || op == FastOp::Le || op == FastOp::Ge || op == FastOp::NumEq;
}

template <FastOp op>
struct FastNode final : Node {
  FastNode(std::vector<NodePtr> a, SourceLoc l) : Node(l), args(operands(std::move(a))) {}

  Value eval(State& st, Ctx& cx) const override {
    if constexpr (is_arithmetic(op)) {
      int128 n = 0;
      Value other;
      return eval_integer(st, cx, n, other) ? make_integer(n) : other;
    } else if constexpr (is_comparison(op)) {
      int128 x = 0, y = 0;
      Value a, b;
      const bool ia = args[0].eval_integer(st, cx, x, a);
      const bool ib = args[1].eval_integer(st, cx, y, b);
      if (ia && ib) return boolean(compare(x, y));
      if (!ia && !ib && a.is_single() && b.is_single()) return boolean(compare(a.as_single(), b.as_single()));
      if (ia) a = make_integer(x);
      if (ib) b = make_integer(y);
      if constexpr (op == FastOp::NumEq) return boolean(num::equal(a, b, loc));
      return boolean(compare(num::compare(a, b, loc), 0));
    } else {
      Value a = args[0].eval(st, cx);
      if constexpr (op == FastOp::Not) return boolean(a.is_nil());
      if constexpr (op == FastOp::Car || op == FastOp::Cdr) {
        if (a.is_cons()) return op == FastOp::Car ? as_cons(a).car : as_cons(a).cdr;
        if (a.is_nil()) return NIL;
        type_error(a, "LIST", loc);
      }
      if constexpr (op == FastOp::Second || op == FastOp::Third) {
        // (second l) is (car (cdr l)): NIL past the end, an error for a non-list cell.
        for (int skip = op == FastOp::Second ? 1 : 2; skip > 0; --skip) {
          if (a.is_cons()) a = as_cons(a).cdr;
          else if (!a.is_nil()) type_error(a, "LIST", loc);
        }
        if (a.is_cons()) return as_cons(a).car;
        if (a.is_nil()) return NIL;
        type_error(a, "LIST", loc);
      }
      if constexpr (op == FastOp::Eq || op == FastOp::Eql || op == FastOp::Equal) {
        Value b = args[1].eval(st, cx);
        if constexpr (op == FastOp::Eq) return boolean(a == b);
        if constexpr (op == FastOp::Eql) return boolean(eql(a, b));
        return boolean(equal(a, b));
      }
    }
  }

  // Integer arithmetic in int128 without boxing; anything else (floats, ratios, an int128
  // overflow, which num:: reports) takes the generic path.
  bool eval_integer(State& st, Ctx& cx, int128& out, Value& other) const override {
    if constexpr (!is_arithmetic(op)) {
      return split_integer(eval(st, cx), out, other);
    } else {
      int128 x = 0, y = 0;
      Value a, b;
      const bool ia = args[0].eval_integer(st, cx, x, a);
      bool ib = true;
      if constexpr (op == FastOp::Inc || op == FastOp::Dec) y = 1;
      else ib = args[1].eval_integer(st, cx, y, b);
      if (ia && ib) {
        const bool overflow = op == FastOp::Add || op == FastOp::Inc ? __builtin_add_overflow(x, y, &out)
                                                                      : __builtin_sub_overflow(x, y, &out);
        if (!overflow) return true;
      }
      if constexpr (op == FastOp::Add || op == FastOp::Sub) {
        if (!ia && !ib && a.is_single() && b.is_single()) {  // immediate single-floats: no allocation
          const float r = op == FastOp::Add ? a.as_single() + b.as_single() : a.as_single() - b.as_single();
          if (std::isfinite(r)) {
            other = Value::single(r);
            return false;
          }
        }
      }
      a = ia ? make_integer(x) : a;
      b = ib ? make_integer(y) : b;
      other = op == FastOp::Add || op == FastOp::Inc ? num::add(a, b, loc) : num::sub(a, b, loc);
      return split_integer(other, out, other);
    }
  }

  template <class T>
  static bool compare(T x, T y) {
    if constexpr (op == FastOp::Lt) return x < y;
    if constexpr (op == FastOp::Gt) return x > y;
    if constexpr (op == FastOp::Le) return x <= y;
    if constexpr (op == FastOp::Ge) return x >= y;
    return x == y;
  }

  std::vector<Operand> args;
};

// (aref array i [j]), rank 1 or 2: the element is read in place when the subscripts are
// fixnums within bounds, else array_element reports the error (the all-pairs shortest-path
// helpers' inner loop is three of these).
template <size_t rank>
struct FastAref final : Node {
  FastAref(std::vector<NodePtr> a, SourceLoc l) : Node(l), array(std::move(a[0])), i(std::move(a[1])) {
    if constexpr (rank == 2) j.emplace(std::move(a[2]));
  }
  Value eval(State& st, Ctx& cx) const override {
    Value v = array.eval(st, cx);
    Value sub[rank];
    sub[0] = i.eval(st, cx);
    if constexpr (rank == 1) {
      if (v.is_kind(Kind::Vector) && sub[0].is_fixnum()) {
        const auto& vec = *static_cast<const Vector*>(v.as_object());
        if (vec.dimensions.empty() && static_cast<uint64_t>(sub[0].as_fixnum()) < vec.items.size())
          return vec.items[static_cast<size_t>(sub[0].as_fixnum())];
      }
    } else {
      sub[1] = j->eval(st, cx);
      if (const Value* e = element_in_bounds(v, sub[0], sub[1])) return *e;
    }
    return array_element(v, std::span<const Value>(sub, rank), loc);  // the element or its error
  }
  bool eval_integer(State& st, Ctx& cx, int128& out, Value& other) const override {
    return split_integer(eval(st, cx), out, other);
  }
  Operand array, i;
  std::optional<Operand> j;
};

template <FastOp op>
NodePtr fast(std::vector<NodePtr>& args, SourceLoc loc) {
  return std::make_unique<FastNode<op>>(std::move(args), loc);
}

}  // namespace

bool local_aref2(const Node* node, const VarInfo* (&vars)[3]) {
  const auto* aref = dynamic_cast<const FastAref<2>*>(node);
  if (aref == nullptr) return false;
  vars[0] = aref->array.variable();
  vars[1] = aref->i.variable();
  vars[2] = aref->j->variable();
  return vars[0] != nullptr && vars[1] != nullptr && vars[2] != nullptr;
}

const Operand* counting_loop_limit(const Node* end_test, const Node* step, const VarInfo* var) {
  const auto is_one = [](const Operand& o) { return o.constant() != nullptr && *o.constant() == Value::fixnum(1); };
  bool increments = false;
  if (const auto* add = dynamic_cast<const FastNode<FastOp::Add>*>(step)) {
    increments = (add->args[0].variable() == var && is_one(add->args[1])) ||
                 (add->args[1].variable() == var && is_one(add->args[0]));
  } else if (const auto* inc = dynamic_cast<const FastNode<FastOp::Inc>*>(step)) {
    increments = inc->args[0].variable() == var;
  }
  const auto* ge = dynamic_cast<const FastNode<FastOp::Ge>*>(end_test);
  if (!increments || ge == nullptr || ge->args[0].variable() != var || !ge->args[1].is_pure_read()) return nullptr;
  return &ge->args[1];
}

Operand::Operand(NodePtr n) : node_(std::move(n)) {
  if (const auto* local = dynamic_cast<const LocalRef*>(node_.get())) {
    kind_ = Kind::Local;
    vars_[0] = local->var;
  } else if (const auto* k = dynamic_cast<const ConstNode*>(node_.get())) {
    kind_ = Kind::Const;
    constant_ = k->value;
  } else if (local_aref2(node_.get(), vars_)) {
    kind_ = Kind::LocalAref2;
  }
}

namespace {

// (intern (format nil control args...)) builds the name in C++ and interns it. The string
// FORMAT would return is garbage nothing can reach, and the Lisp heap is never freed: a
// domain that names a new object this way in a precondition kept one string per name per
// plan (the restaurant and RACE domains, about 1 KB a plan).
struct InternFormatted final : Node {
  // `format_args` are FORMAT's: NIL, the control string, its arguments.
  InternFormatted(std::vector<NodePtr> format_args, SourceLoc format_loc, SourceLoc l)
      : Node(l), args(std::move(format_args)), format_at(format_loc) {}
  Value eval(State& st, Ctx& cx) const override {
    return with_args(st, cx, args, format_at, [&](std::span<const Value> a) {
      if (!a[1].is_string()) type_error(a[1], "STRING", format_at);
      return sym(format_string(st, as_string(a[1]), a.subspan(2), format_at));
    });
  }
  std::vector<NodePtr> args;
  SourceLoc format_at;
};

// The node for (intern (format nil ...)), else nullptr. Both functions are the standard ones
// (a CallNative is made only for those), and INTERN has no package argument.
NodePtr intern_formatted(std::vector<NodePtr>& args, SourceLoc loc) {
  static const SymbolId formatf = well_known("FORMAT");
  if (args.size() != 1) return nullptr;
  auto* call = dynamic_cast<CallNative*>(args[0].get());
  if (call == nullptr || call->fn != formatf || call->args.size() < 2) return nullptr;
  const auto* destination = dynamic_cast<const ConstNode*>(call->args[0].get());
  if (destination == nullptr || !destination->value.is_nil()) return nullptr;
  return std::make_unique<InternFormatted>(std::move(call->args), call->loc, loc);
}

}  // namespace

NodePtr make_fast_call(SymbolId fn, const State::FunctionCell&, std::vector<NodePtr> args, SourceLoc loc) {
  static const SymbolId plus = well_known("+"), minus = well_known("-"), lt = well_known("<"), gt = well_known(">"),
                        le = well_known("<="), ge = well_known(">="), numeq = well_known("="), inc = well_known("1+"),
                        dec = well_known("1-"), eq = well_known("EQ"), eqlf = well_known("EQL"), notf = well_known("NOT"),
                        null = well_known("NULL"), carf = well_known("CAR"), cdrf = well_known("CDR"),
                        first = well_known("FIRST"), rest = well_known("REST"), aref = well_known("AREF"),
                        second = well_known("SECOND"), cadr = well_known("CADR"), third = well_known("THIRD"),
                        caddr = well_known("CADDR"), equalf = well_known("EQUAL"), internf = well_known("INTERN");
  if (fn == internf) return intern_formatted(args, loc);
  if (fn == aref && args.size() == 2) return std::make_unique<FastAref<1>>(std::move(args), loc);
  if (fn == aref && args.size() == 3) return std::make_unique<FastAref<2>>(std::move(args), loc);
  if (args.size() == 1) {
    if (fn == inc) return fast<FastOp::Inc>(args, loc);
    if (fn == dec) return fast<FastOp::Dec>(args, loc);
    if (fn == notf || fn == null) return fast<FastOp::Not>(args, loc);
    if (fn == carf || fn == first) return fast<FastOp::Car>(args, loc);
    if (fn == cdrf || fn == rest) return fast<FastOp::Cdr>(args, loc);
    if (fn == second || fn == cadr) return fast<FastOp::Second>(args, loc);
    if (fn == third || fn == caddr) return fast<FastOp::Third>(args, loc);
  }
  if (args.size() == 2) {
    if (fn == plus) return fast<FastOp::Add>(args, loc);
    if (fn == minus) return fast<FastOp::Sub>(args, loc);
    if (fn == lt) return fast<FastOp::Lt>(args, loc);
    if (fn == gt) return fast<FastOp::Gt>(args, loc);
    if (fn == le) return fast<FastOp::Le>(args, loc);
    if (fn == ge) return fast<FastOp::Ge>(args, loc);
    if (fn == numeq) return fast<FastOp::NumEq>(args, loc);
    if (fn == eq) return fast<FastOp::Eq>(args, loc);
    if (fn == eqlf) return fast<FastOp::Eql>(args, loc);
    if (fn == equalf) return fast<FastOp::Equal>(args, loc);
  }
  return nullptr;
}

}  // namespace sc::lisp
