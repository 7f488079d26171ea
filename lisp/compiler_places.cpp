// Generalised places: SETF, INCF, DECF, PUSH, POP, PUSHNEW on variables, CAR/CDR/FIRST..
// TENTH/REST/NTH/CxxR, AREF/SVREF/ELT, GETHASH and SYMBOL-VALUE. Variable places are
// rewritten into SETQ forms; compound places evaluate their sub-forms once.
#include "lisp/forms.hpp"
#include "lisp/nodes.hpp"
#include "lisp/numbers.hpp"
#include "lisp/printer.hpp"
#include "lisp/sequences.hpp"

namespace sc::lisp {

namespace {

struct Place {
  enum class Kind : uint8_t { Car, Cdr, Nth, Aref, Gethash, SymbolValue, Elt };
  Kind kind;
  size_t cdrs = 0;  // CxxR / FIRST..TENTH: how many CDRs to take before the final CAR/CDR
  std::vector<NodePtr> subs;
  Value form;

  Value get(State& st, const Value* s, SourceLoc loc) const {
    switch (kind) {
      case Kind::Car:
      case Kind::Cdr: {
        Value c = walk(s[0], loc);
        if (c.is_nil()) return NIL;
        return kind == Kind::Car ? as_cons(c).car : as_cons(c).cdr;
      }
      case Kind::Nth: {
        Value c = nth_cell(s[1], s[0], loc);
        return c.is_cons() ? as_cons(c).car : NIL;
      }
      case Kind::Aref: return *array_cell(s, loc);
      case Kind::Elt: return *elt_cell(s, loc);
      case Kind::Gethash: {
        const Value* v = table(s[1], loc).find(s[0]);
        return v ? *v : (subs.size() > 2 ? s[2] : NIL);
      }
      case Kind::SymbolValue:
        if (!s[0].is_symbol()) type_error(s[0], "SYMBOL", loc);
        return st.global_value(s[0].as_symbol(), loc);
    }
    return NIL;
  }

  void set(State& st, const Value* s, Value v, SourceLoc loc) const {
    switch (kind) {
      case Kind::Car:
      case Kind::Cdr: {
        Value c = walk(s[0], loc);
        if (!c.is_cons()) type_error(c, "CONS", loc);
        (kind == Kind::Car ? as_cons_mut(c).car : as_cons_mut(c).cdr) = v;
        return;
      }
      case Kind::Nth: {
        Value c = nth_cell(s[1], s[0], loc);
        if (!c.is_cons()) throw Error(fmt::format("(SETF NTH): index {} is beyond the end of the list", print(s[0])), loc);
        as_cons_mut(c).car = v;
        return;
      }
      case Kind::Aref: *array_cell(s, loc) = v; return;
      case Kind::Elt: *elt_cell(s, loc) = v; return;
      case Kind::Gethash: table(s[1], loc).put(s[0], v); return;
      case Kind::SymbolValue:
        if (!s[0].is_symbol()) type_error(s[0], "SYMBOL", loc);
        st.set_global_value(s[0].as_symbol(), v, loc);
        return;
    }
  }

  Value walk(Value c, SourceLoc loc) const {
    for (size_t i = 0; i < cdrs; ++i) {
      if (!c.is_list()) type_error(c, "LIST", loc);
      c = cdr(c);
    }
    if (!c.is_list()) type_error(c, "LIST", loc);
    return c;
  }
  static Value nth_cell(Value l, Value index, SourceLoc loc) {
    if (!index.is_fixnum() || index.as_fixnum() < 0) type_error(index, "UNSIGNED-BYTE", loc);
    for (int64_t i = index.as_fixnum(); i > 0 && l.is_cons(); --i) l = as_cons(l).cdr;
    return l;
  }
  static HashTable& table(Value h, SourceLoc loc) {
    if (!h.is_kind(lisp::Kind::HashTable)) type_error(h, "HASH-TABLE", loc);
    return as_hash_table(h);
  }
  Value* array_cell(const Value* s, SourceLoc loc) const {
    return &array_element(s[0], std::span<const Value>(s + 1, subs.size() - 1), loc);
  }
  static Value* elt_cell(const Value* s, SourceLoc loc) {
    if (s[0].is_list()) {
      Value c = nth_cell(s[0], s[1], loc);
      if (!c.is_cons()) throw Error(fmt::format("index {} is out of bounds for ELT", print(s[1])), loc);
      return &as_cons_mut(c).car;
    }
    return &array_element(s[0], std::span<const Value>(s + 1, 1), loc);
  }
};

std::unique_ptr<Place> compile_place(Compiler& c, Value f, SourceLoc loc) {
  static const std::vector<std::pair<std::string, std::pair<Place::Kind, size_t>>> accessors = [] {
    std::vector<std::pair<std::string, std::pair<Place::Kind, size_t>>> a = {
        {"CAR", {Place::Kind::Car, 0}},   {"CDR", {Place::Kind::Cdr, 0}},    {"REST", {Place::Kind::Cdr, 0}},
        {"CADR", {Place::Kind::Car, 1}},  {"CDDR", {Place::Kind::Cdr, 1}},   {"CADDR", {Place::Kind::Car, 2}},
        {"CDDDR", {Place::Kind::Cdr, 2}}, {"CADDDR", {Place::Kind::Car, 3}}};
    const char* ordinals[] = {"FIRST", "SECOND", "THIRD", "FOURTH", "FIFTH", "SIXTH", "SEVENTH", "EIGHTH", "NINTH", "TENTH"};
    for (size_t i = 0; i < 10; ++i) a.push_back({ordinals[i], {Place::Kind::Car, i}});
    return a;
  }();
  if (!f.is_cons() || !car(f).is_symbol()) return nullptr;
  const std::string& head = SymbolTable::global().name(car(f).as_symbol());
  auto p = std::make_unique<Place>();
  p->form = f;
  size_t nargs = length(f) - 1;
  auto need = [&](size_t lo, size_t hi) {
    if (nargs < lo || nargs > hi) syntax_error(f, "a place with the right number of arguments", loc);
  };
  bool found = false;
  for (const auto& [name, kind] : accessors) {
    if (name != head) continue;
    need(1, 1);
    p->kind = kind.first;
    p->cdrs = kind.second;
    found = true;
  }
  if (!found) {
    if (head == "NTH") need(2, 2), p->kind = Place::Kind::Nth;
    else if (head == "AREF" || head == "SVREF" || head == "ROW-MAJOR-AREF") need(1, 8), p->kind = Place::Kind::Aref;
    else if (head == "ELT" || head == "CHAR" || head == "SCHAR") need(2, 2), p->kind = Place::Kind::Elt;
    else if (head == "GETHASH") need(2, 3), p->kind = Place::Kind::Gethash;
    else if (head == "SYMBOL-VALUE") need(1, 1), p->kind = Place::Kind::SymbolValue;
    else return nullptr;
  }
  p->subs = c.forms(cdr(f), loc);
  return p;
}

// SETF / INCF / PUSH ... of a compound place.
struct PlaceNode final : Node {
  enum class Op : uint8_t { Set, Inc, Dec, Push, Pop, PushNew };
  PlaceNode(Op o, std::unique_ptr<Place> p, NodePtr a, std::vector<NodePtr> k, SourceLoc l)
      : Node(l), op(o), place(std::move(p)), arg(std::move(a)), keys(std::move(k)) {}
  Value eval(State& st, Ctx& cx) const override {
    StackMark mark(st);
    // CL evaluates PUSH's item before the place's sub-forms; INCF's delta after them.
    Value item = (op == Op::Push || op == Op::PushNew) ? arg->eval(st, cx) : NIL;
    size_t n = place->subs.size();
    Value* s = st.push(n, loc);
    for (size_t i = 0; i < n; ++i) s[i] = place->subs[i]->eval(st, cx);
    switch (op) {
      case Op::Set: {
        Value v = arg->eval(st, cx);
        place->set(st, s, v, loc);
        return v;
      }
      case Op::Inc:
      case Op::Dec: {
        Value old = place->get(st, s, loc);
        Value delta = arg ? arg->eval(st, cx) : Value::fixnum(1);
        Value v = op == Op::Inc ? num::add(old, delta, loc) : num::sub(old, delta, loc);
        place->set(st, s, v, loc);
        return v;
      }
      case Op::Push: {
        Value v = Heap::global().cons(item, place->get(st, s, loc));
        place->set(st, s, v, loc);
        return v;
      }
      case Op::Pop: {
        Value old = place->get(st, s, loc);
        if (!old.is_list()) type_error(old, "LIST", loc);
        place->set(st, s, cdr(old), loc);
        return car(old);
      }
      case Op::PushNew: {
        Value* a = st.push(2 + keys.size(), loc);
        a[0] = item;
        a[1] = place->get(st, s, loc);
        for (size_t i = 0; i < keys.size(); ++i) a[2 + i] = keys[i]->eval(st, cx);
        Value v = st.call(intern("ADJOIN"), std::span<const Value>(a, 2 + keys.size()), loc);
        place->set(st, s, v, loc);
        return v;
      }
    }
    return NIL;
  }
  Op op;
  std::unique_ptr<Place> place;
  NodePtr arg;
  std::vector<NodePtr> keys;
};

bool is_variable_place(Value p) { return p.is_symbol() && !p.is_nil() && p != T; }

[[noreturn]] void bad_place(Value f, Value place, SourceLoc loc) {
  throw Error(fmt::format("unsupported place {} in {}", print(place), describe_form(f)), loc);
}

NodePtr c_setf(Compiler& c, Value f, SourceLoc loc) {
  Value rest = cdr(f);
  if (length(rest) % 2 != 0) syntax_error(f, "an even number of arguments", loc);
  std::vector<NodePtr> steps;
  size_t i = 1;
  while (rest.is_cons()) {
    Value place = car(rest);
    Value value = nth_elem(rest, 1);
    SourceLoc pl = elem_loc(f, i, loc);
    if (is_variable_place(place)) {
      steps.push_back(c.form(list({sym("SETQ"), place, value}), pl));
    } else {
      auto p = compile_place(c, place, pl);
      if (!p) bad_place(f, place, pl);
      steps.push_back(std::make_unique<PlaceNode>(PlaceNode::Op::Set, std::move(p), c.form(value, elem_loc(f, i + 1, loc)),
                                                  std::vector<NodePtr>{}, pl));
    }
    rest = cdr(cdr(rest));
    i += 2;
  }
  if (steps.empty()) return make_const(NIL, loc);
  if (steps.size() == 1) return std::move(steps.front());
  return std::make_unique<PrognNode>(std::move(steps), loc);
}

NodePtr c_modify(Compiler& c, Value f, SourceLoc loc, PlaceNode::Op op) {
  using Op = PlaceNode::Op;
  bool item_first = op == Op::Push || op == Op::PushNew;
  size_t n = length(f);
  if (n < 2 || (op == Op::Pop && n != 2) || (item_first && n < 3) || ((op == Op::Inc || op == Op::Dec) && n > 3))
    syntax_error(f, "a place and its arguments", loc);
  Value place = item_first ? nth_elem(f, 2) : nth_elem(f, 1);
  Value arg = item_first ? nth_elem(f, 1) : nth_elem(f, 2);
  Value keys = item_first ? cdr(cdr(cdr(f))) : NIL;
  if (is_variable_place(place)) {
    Value update;
    switch (op) {
      case Op::Inc: update = list({sym("+"), place, n == 3 ? arg : Value::fixnum(1)}); break;
      case Op::Dec: update = list({sym("-"), place, n == 3 ? arg : Value::fixnum(1)}); break;
      case Op::Push: update = list({sym("CONS"), arg, place}); break;
      case Op::PushNew: update = Heap::global().cons(sym("ADJOIN"), Heap::global().cons(arg, Heap::global().cons(place, keys))); break;
      case Op::Pop:
        return c.form(list({sym("PROG1"), list({sym("CAR"), place}), list({sym("SETQ"), place, list({sym("CDR"), place})})}), loc);
      case Op::Set: break;
    }
    return c.form(list({sym("SETQ"), place, update}), loc);
  }
  auto p = compile_place(c, place, loc);
  if (!p) bad_place(f, place, loc);
  NodePtr a = (op == Op::Pop || ((op == Op::Inc || op == Op::Dec) && n == 2)) ? nullptr : c.form(arg, loc);
  return std::make_unique<PlaceNode>(op, std::move(p), std::move(a), c.forms(keys, loc), loc);
}
NodePtr c_incf(Compiler& c, Value f, SourceLoc loc) { return c_modify(c, f, loc, PlaceNode::Op::Inc); }
NodePtr c_decf(Compiler& c, Value f, SourceLoc loc) { return c_modify(c, f, loc, PlaceNode::Op::Dec); }
NodePtr c_push(Compiler& c, Value f, SourceLoc loc) { return c_modify(c, f, loc, PlaceNode::Op::Push); }
NodePtr c_pop(Compiler& c, Value f, SourceLoc loc) { return c_modify(c, f, loc, PlaceNode::Op::Pop); }
NodePtr c_pushnew(Compiler& c, Value f, SourceLoc loc) { return c_modify(c, f, loc, PlaceNode::Op::PushNew); }

}  // namespace

void register_place_forms(SpecialTable& t) {
  t[well_known("SETF")] = c_setf;
  t[well_known("INCF")] = c_incf;
  t[well_known("DECF")] = c_decf;
  t[well_known("PUSH")] = c_push;
  t[well_known("POP")] = c_pop;
  t[well_known("PUSHNEW")] = c_pushnew;
}

}  // namespace sc::lisp
