#include "lisp/nodes.hpp"

#include <cmath>

#include "lisp/numbers.hpp"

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

enum class FastOp { Add, Sub, Lt, Gt, Le, Ge, NumEq, Inc, Dec, Eq, Eql, Not, Car, Cdr };

template <FastOp op>
struct FastNode final : Node {
  FastNode(std::vector<NodePtr> a, SourceLoc l) : Node(l), args(std::move(a)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value a = args[0]->eval(st, cx);
    if constexpr (op == FastOp::Inc) {
      return a.is_fixnum() ? make_integer(a.as_fixnum() + 1) : num::add(a, Value::fixnum(1), loc);
    } else if constexpr (op == FastOp::Dec) {
      return a.is_fixnum() ? make_integer(a.as_fixnum() - 1) : num::sub(a, Value::fixnum(1), loc);
    } else if constexpr (op == FastOp::Not) {
      return boolean(a.is_nil());
    } else if constexpr (op == FastOp::Car || op == FastOp::Cdr) {
      if (a.is_cons()) return op == FastOp::Car ? as_cons(a).car : as_cons(a).cdr;
      if (a.is_nil()) return NIL;
      type_error(a, "LIST", loc);
    } else {
      Value b = args[1]->eval(st, cx);
      if constexpr (op != FastOp::Eq && op != FastOp::Eql) {
        if (a.is_single() && b.is_single()) {  // immediate single-floats: no allocation either
          float x = a.as_single(), y = b.as_single();
          if constexpr (op == FastOp::Lt) return boolean(x < y);
          if constexpr (op == FastOp::Gt) return boolean(x > y);
          if constexpr (op == FastOp::Le) return boolean(x <= y);
          if constexpr (op == FastOp::Ge) return boolean(x >= y);
          if constexpr (op == FastOp::NumEq) return boolean(x == y);
          float r = op == FastOp::Add ? x + y : x - y;
          if (std::isfinite(r)) return Value::single(r);
        }
      }
      bool both = a.is_fixnum() && b.is_fixnum();
      int64_t x = a.as_fixnum(), y = b.as_fixnum();
      if constexpr (op == FastOp::Add) return both ? make_integer(x + y) : num::add(a, b, loc);
      if constexpr (op == FastOp::Sub) return both ? make_integer(x - y) : num::sub(a, b, loc);
      if constexpr (op == FastOp::Lt) return boolean(both ? x < y : num::compare(a, b, loc) < 0);
      if constexpr (op == FastOp::Gt) return boolean(both ? x > y : num::compare(a, b, loc) > 0);
      if constexpr (op == FastOp::Le) return boolean(both ? x <= y : num::compare(a, b, loc) <= 0);
      if constexpr (op == FastOp::Ge) return boolean(both ? x >= y : num::compare(a, b, loc) >= 0);
      if constexpr (op == FastOp::NumEq) return boolean(both ? x == y : num::equal(a, b, loc));
      if constexpr (op == FastOp::Eq) return boolean(a == b);
      if constexpr (op == FastOp::Eql) return boolean(eql(a, b));
    }
  }
  std::vector<NodePtr> args;
};

template <FastOp op>
NodePtr fast(std::vector<NodePtr>& args, SourceLoc loc) {
  return std::make_unique<FastNode<op>>(std::move(args), loc);
}

}  // namespace

NodePtr make_fast_call(SymbolId fn, const State::FunctionCell&, std::vector<NodePtr> args, SourceLoc loc) {
  static const SymbolId plus = intern("+"), minus = intern("-"), lt = intern("<"), gt = intern(">"),
                        le = intern("<="), ge = intern(">="), numeq = intern("="), inc = intern("1+"),
                        dec = intern("1-"), eq = intern("EQ"), eqlf = intern("EQL"), notf = intern("NOT"),
                        null = intern("NULL"), carf = intern("CAR"), cdrf = intern("CDR"),
                        first = intern("FIRST"), rest = intern("REST");
  if (args.size() == 1) {
    if (fn == inc) return fast<FastOp::Inc>(args, loc);
    if (fn == dec) return fast<FastOp::Dec>(args, loc);
    if (fn == notf || fn == null) return fast<FastOp::Not>(args, loc);
    if (fn == carf || fn == first) return fast<FastOp::Car>(args, loc);
    if (fn == cdrf || fn == rest) return fast<FastOp::Cdr>(args, loc);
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
  }
  return nullptr;
}

}  // namespace sc::lisp
