// Binding forms: LET, LET*, FLET, LABELS, DESTRUCTURING-BIND, MULTIPLE-VALUE-BIND (one
// variable), plus UNWIND-PROTECT and ASSERT.
#include "lisp/forms.hpp"
#include "lisp/nodes.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

namespace {

void store(Value* frame, const VarInfo* v, Value x) { frame[v->slot] = v->boxed ? Heap::global().cons(x, NIL) : x; }
void assign(Value* frame, const VarInfo* v, Value x) {
  if (v->boxed) as_cons_mut(frame[v->slot]).car = x;
  else frame[v->slot] = x;
}

struct Binding {
  const VarInfo* var = nullptr;  // lexical
  SymbolId special = 0;          // dynamic (when var is null)
  NodePtr init;
};

struct LetNode final : Node {
  LetNode(std::vector<Binding> b, bool seq, bool dyn, NodePtr bd, SourceLoc l)
      : Node(l), bindings(std::move(b)), sequential(seq), dynamic(dyn), body(std::move(bd)) {}
  Value eval(State& st, Ctx& cx) const override {
    if (!dynamic && sequential) {
      for (const auto& b : bindings) store(cx.frame, b.var, b.init->eval(st, cx));
      return body->eval(st, cx);
    }
    StackMark mark(st);
    Value* values = st.push(bindings.size(), loc);
    if (!dynamic) {
      for (size_t i = 0; i < bindings.size(); ++i) values[i] = bindings[i].init->eval(st, cx);
      for (size_t i = 0; i < bindings.size(); ++i) store(cx.frame, bindings[i].var, values[i]);
      return body->eval(st, cx);
    }
    if (!sequential)
      for (size_t i = 0; i < bindings.size(); ++i) values[i] = bindings[i].init->eval(st, cx);
    return bind_from(st, cx, values, 0);
  }
  // Special bindings nest C++ scopes so that they are undone on every exit.
  Value bind_from(State& st, Ctx& cx, Value* values, size_t i) const {
    if (i == bindings.size()) return body->eval(st, cx);
    const Binding& b = bindings[i];
    Value v = sequential ? b.init->eval(st, cx) : values[i];
    if (b.var) {
      store(cx.frame, b.var, v);
      return bind_from(st, cx, values, i + 1);
    }
    DynamicBinding guard(st, b.special, v);
    return bind_from(st, cx, values, i + 1);
  }
  std::vector<Binding> bindings;
  bool sequential;
  bool dynamic;
  NodePtr body;
};

NodePtr c_let_impl(Compiler& c, Value f, SourceLoc loc, bool sequential) {
  Value specs = nth_elem(f, 1);
  if (length(f) < 2 || !specs.is_list()) syntax_error(f, "(LET (bindings...) body...)", loc);
  size_t mark = c.visible_mark();
  std::vector<Binding> bindings;
  std::vector<std::pair<SymbolId, const VarInfo*>> pending;  // LET: visible only in the body
  bool dynamic = false;
  size_t i = 0;
  for (Value spec : ListRange(specs)) {
    SourceLoc sl = elem_loc(specs, i++, loc);
    Value var = spec.is_cons() ? as_cons(spec).car : spec;
    if (!var.is_symbol() || var.is_nil() || var == T || (spec.is_cons() && length(spec) > 2))
      syntax_error(f, "bindings of the form var or (var init)", sl);
    Binding b;
    b.init = spec.is_cons() ? c.form(nth_elem(spec, 1), elem_loc(spec, 1, sl)) : make_const(NIL, sl);
    SymbolId id = var.as_symbol();
    if (c.is_special(id)) {
      b.special = id;
      dynamic = true;
    } else {
      b.var = c.new_var(id);
      if (sequential) c.bind_visible(id, b.var);
      else pending.emplace_back(id, b.var);
    }
    bindings.push_back(std::move(b));
  }
  for (auto& [id, v] : pending) c.bind_visible(id, v);
  NodePtr body = c.body(cdr(cdr(f)), loc);
  c.restore_visible(mark);
  return std::make_unique<LetNode>(std::move(bindings), sequential, dynamic, std::move(body), loc);
}
NodePtr c_let(Compiler& c, Value f, SourceLoc loc) { return c_let_impl(c, f, loc, false); }
NodePtr c_let_star(Compiler& c, Value f, SourceLoc loc) { return c_let_impl(c, f, loc, true); }

struct LocalFunctionsNode final : Node {
  LocalFunctionsNode(std::vector<std::pair<const VarInfo*, NodePtr>> f, bool rec, NodePtr b, SourceLoc l)
      : Node(l), fns(std::move(f)), recursive(rec), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    if (recursive) {
      // The boxes exist before the closures are made, so each can see all of them.
      for (const auto& [var, maker] : fns) store(cx.frame, var, NIL);
      for (const auto& [var, maker] : fns) assign(cx.frame, var, maker->eval(st, cx));
    } else {
      StackMark mark(st);
      Value* made = st.push(fns.size(), loc);
      for (size_t i = 0; i < fns.size(); ++i) made[i] = fns[i].second->eval(st, cx);
      for (size_t i = 0; i < fns.size(); ++i) store(cx.frame, fns[i].first, made[i]);
    }
    return body->eval(st, cx);
  }
  std::vector<std::pair<const VarInfo*, NodePtr>> fns;
  bool recursive;
  NodePtr body;
};

NodePtr c_local_functions(Compiler& c, Value f, SourceLoc loc, bool recursive) {
  Value defs = nth_elem(f, 1);
  if (length(f) < 2 || !defs.is_list()) syntax_error(f, "((name lambda-list body...)...) body...", loc);
  std::vector<std::pair<const VarInfo*, NodePtr>> fns;
  std::vector<std::pair<SymbolId, const VarInfo*>> names;
  for (Value d : ListRange(defs)) {
    if (!d.is_cons() || !car(d).is_symbol() || !nth_elem(d, 1).is_list())
      syntax_error(f, "local function definitions (name lambda-list body...)", loc);
    names.emplace_back(car(d).as_symbol(), c.new_var(car(d).as_symbol()));
  }
  if (recursive)
    for (auto& [id, v] : names) c.push_function(id, v);
  size_t i = 0;
  for (Value d : ListRange(defs)) {
    SourceLoc dl = elem_loc(defs, i, loc);
    fns.emplace_back(names[i].second, c.lambda(car(d).as_symbol(), nth_elem(d, 1), cdr(cdr(d)), dl, true));
    ++i;
  }
  if (!recursive)
    for (auto& [id, v] : names) c.push_function(id, v);
  NodePtr body = c.body(cdr(cdr(f)), loc);
  c.pop_functions(names.size());
  return std::make_unique<LocalFunctionsNode>(std::move(fns), recursive, std::move(body), loc);
}
NodePtr c_flet(Compiler& c, Value f, SourceLoc loc) { return c_local_functions(c, f, loc, false); }
NodePtr c_labels(Compiler& c, Value f, SourceLoc loc) { return c_local_functions(c, f, loc, true); }

// --------------------------------------------------------------- destructuring-bind
struct Pattern {
  struct Elem {
    const VarInfo* var = nullptr;
    std::unique_ptr<Pattern> nested;
  };
  std::vector<Elem> required;
  std::vector<std::pair<const VarInfo*, NodePtr>> optional;
  const VarInfo* rest = nullptr;
  std::vector<std::tuple<SymbolId, const VarInfo*, NodePtr>> keys;
  Value text;  // the lambda list, for messages
};

std::unique_ptr<Pattern> compile_pattern(Compiler& c, Value ll, Value f, SourceLoc loc) {
  static const SymbolId opt = well_known("&OPTIONAL"), rest = well_known("&REST"), body = well_known("&BODY"), key = well_known("&KEY");
  auto p = std::make_unique<Pattern>();
  p->text = ll;
  enum { Req, Opt, Rest, Key } mode = Req;
  auto var_of = [&](Value v) {
    if (!v.is_symbol() || v.is_nil()) syntax_error(f, "variables in the destructuring lambda list", loc);
    const VarInfo* vi = c.new_var(v.as_symbol());
    c.bind_visible(v.as_symbol(), vi);
    return vi;
  };
  Value cur = ll;
  while (cur.is_cons()) {
    Value item = as_cons(cur).car;
    cur = as_cons(cur).cdr;
    if (item.is_symbol() && (item.as_symbol() == opt)) { mode = Opt; continue; }
    if (item.is_symbol() && (item.as_symbol() == rest || item.as_symbol() == body)) { mode = Rest; continue; }
    if (item.is_symbol() && item.as_symbol() == key) { mode = Key; continue; }
    switch (mode) {
      case Req: {
        Pattern::Elem e;
        if (item.is_cons()) e.nested = compile_pattern(c, item, f, loc);
        else e.var = var_of(item);
        p->required.push_back(std::move(e));
        break;
      }
      case Opt: {
        NodePtr init = item.is_cons() ? c.form(nth_elem(item, 1), loc) : nullptr;
        p->optional.emplace_back(var_of(item.is_cons() ? car(item) : item), std::move(init));
        break;
      }
      case Rest: p->rest = var_of(item); break;
      case Key: {
        Value v = item.is_cons() ? car(item) : item;
        NodePtr init = item.is_cons() ? c.form(nth_elem(item, 1), loc) : nullptr;
        SymbolId kw = intern(":" + SymbolTable::global().name(v.as_symbol()));
        p->keys.emplace_back(kw, var_of(v), std::move(init));
        break;
      }
    }
  }
  if (!cur.is_nil()) p->rest = var_of(cur);  // dotted tail
  return p;
}

struct DestructuringNode final : Node {
  DestructuringNode(std::unique_ptr<Pattern> p, NodePtr v, NodePtr b, SourceLoc l)
      : Node(l), pattern(std::move(p)), value(std::move(v)), body(std::move(b)) {}
  [[noreturn]] void mismatch(const Pattern& p, Value v, const char* what) const {
    throw Error(fmt::format("error while parsing arguments to DESTRUCTURING-BIND: {} in {} to satisfy lambda list {}",
                            what, print(v), print(p.text)),
                loc);
  }
  void match(State& st, Ctx& cx, const Pattern& p, Value v) const {
    Value cur = v;
    for (const auto& e : p.required) {
      if (!cur.is_cons()) mismatch(p, v, "too few elements");
      if (e.nested) match(st, cx, *e.nested, as_cons(cur).car);
      else store(cx.frame, e.var, as_cons(cur).car);
      cur = as_cons(cur).cdr;
    }
    for (const auto& [var, init] : p.optional) {
      if (cur.is_cons()) {
        store(cx.frame, var, as_cons(cur).car);
        cur = as_cons(cur).cdr;
      } else {
        store(cx.frame, var, init ? init->eval(st, cx) : NIL);
      }
    }
    if (p.rest) store(cx.frame, p.rest, cur);
    for (const auto& [kw, var, init] : p.keys) {
      Value found = kUnbound;
      for (Value k = cur; k.is_cons() && as_cons(k).cdr.is_cons(); k = cdr(cdr(k)))
        if (car(k) == Value::symbol(kw) && found == kUnbound) found = car(cdr(k));
      store(cx.frame, var, found != kUnbound ? found : (init ? init->eval(st, cx) : NIL));
    }
    if (!p.rest && p.keys.empty() && !cur.is_nil()) mismatch(p, v, "too many elements");
  }
  Value eval(State& st, Ctx& cx) const override {
    match(st, cx, *pattern, value->eval(st, cx));
    return body->eval(st, cx);
  }
  std::unique_ptr<Pattern> pattern;
  NodePtr value;
  NodePtr body;
};

NodePtr c_destructuring_bind(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 3 || !nth_elem(f, 1).is_list()) syntax_error(f, "(DESTRUCTURING-BIND lambda-list form body...)", loc);
  NodePtr value = c.form(nth_elem(f, 2), elem_loc(f, 2, loc));
  size_t mark = c.visible_mark();
  auto pattern = compile_pattern(c, nth_elem(f, 1), f, loc);
  NodePtr body = c.body(cdr(cdr(cdr(f))), loc);
  c.restore_visible(mark);
  return std::make_unique<DestructuringNode>(std::move(pattern), std::move(value), std::move(body), loc);
}

// Only the primary value exists in the subset, so only one variable can be bound honestly.
NodePtr c_multiple_value_bind(Compiler& c, Value f, SourceLoc loc) {
  Value vars = nth_elem(f, 1);
  if (length(f) < 3 || !vars.is_list()) syntax_error(f, "(MULTIPLE-VALUE-BIND (vars...) form body...)", loc);
  if (length(vars) != 1)
    return compile_unsupported(f, ": only the primary value of a form is supported (bind one variable)", loc);
  Value let = list({sym("LET"), list({list({car(vars), nth_elem(f, 2)})})});
  as_cons_mut(cdr(let)).cdr = cdr(cdr(cdr(f)));
  return c.form(let, loc);
}

struct UnwindProtectNode final : Node {
  UnwindProtectNode(NodePtr p, NodePtr c, SourceLoc l) : Node(l), protected_form(std::move(p)), cleanup(std::move(c)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v;
    try {
      v = protected_form->eval(st, cx);
    } catch (...) {
      cleanup->eval(st, cx);
      throw;
    }
    cleanup->eval(st, cx);
    return v;
  }
  NodePtr protected_form, cleanup;
};

NodePtr c_unwind_protect(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 2) syntax_error(f, "(UNWIND-PROTECT form cleanup...)", loc);
  return std::make_unique<UnwindProtectNode>(c.form(nth_elem(f, 1), elem_loc(f, 1, loc)), c.body(cdr(cdr(f)), loc), loc);
}

struct AssertNode final : Node {
  AssertNode(NodePtr t, Value f, SourceLoc l) : Node(l), test(std::move(t)), form(f) {}
  Value eval(State& st, Ctx& cx) const override {
    if (!truthy(test->eval(st, cx))) throw Error(fmt::format("The assertion {} failed.", print(form)), loc);
    return NIL;
  }
  NodePtr test;
  Value form;
};

NodePtr c_assert(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 2) syntax_error(f, "(ASSERT test)", loc);
  return std::make_unique<AssertNode>(c.form(nth_elem(f, 1), elem_loc(f, 1, loc)), nth_elem(f, 1), loc);
}

}  // namespace

void register_binding_forms(SpecialTable& t) {
  t[well_known("LET")] = c_let;
  t[well_known("LET*")] = c_let_star;
  t[well_known("FLET")] = c_flet;
  t[well_known("LABELS")] = c_labels;
  t[well_known("DESTRUCTURING-BIND")] = c_destructuring_bind;
  t[well_known("MULTIPLE-VALUE-BIND")] = c_multiple_value_bind;
  t[well_known("UNWIND-PROTECT")] = c_unwind_protect;
  t[well_known("ASSERT")] = c_assert;
}

}  // namespace sc::lisp
