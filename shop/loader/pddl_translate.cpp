#include "shop/loader/pddl_translate.hpp"

namespace sc::shop::loader {
namespace {

using lisp::NIL;

Value cons(Value a, Value b, SourceLoc loc = {}) { return lisp::Heap::global().cons(a, b, loc); }

// Variables and their types of a typed parameter list; every name must be a variable and
// every type declared (SHOP3 typed-list-vars).
std::vector<TypedName> typed_vars(Value list, SourceLoc where, const PddlContext& ctx) {
  if (!list.is_list()) fail(where, fmt::format("expected a typed variable list (?v - type ...) but found {}", lisp::brief(list)));
  auto typed = parse_typed_list(elements(list, where, "a typed variable list"));
  for (const auto& t : typed) {
    if (!is_variable(t.name)) fail(t.loc, fmt::format("expected a variable in a typed list but found {}", lisp::brief(t.name)));
    if (ctx.types != nullptr && ctx.types->count(t.type.as_symbol()) == 0)
      fail(t.loc, fmt::format("reference to undefined PDDL type {}", lisp::brief(t.type)));
  }
  return typed;
}

Value type_condition(const std::vector<TypedName>& vars) {
  std::vector<Value> conds;
  for (const auto& v : vars) conds.push_back(lisp::list({v.type, v.name}));
  if (conds.size() == 1) return conds[0];
  return cons(lisp::sym("AND"), lisp::list_from(conds));
}

Value quantified_rewrite(Value expr, std::string_view quantifier, SourceLoc where, const PddlContext& ctx);

Value rewrite_list(Value expr, std::string_view quantifier, SourceLoc where, const PddlContext& ctx) {
  if (!expr.is_cons()) return expr;
  const auto& c = lisp::as_cons(expr);
  SourceLoc here = c.car_loc.known() ? c.car_loc : where;
  return cons(quantified_rewrite(c.car, quantifier, here, ctx), rewrite_list(c.cdr, quantifier, where, ctx), c.car_loc);
}

// (q typed-list body) -> (q vars type-condition body'), recursively (translate-pddl-quantifier).
Value quantified_rewrite(Value expr, std::string_view quantifier, SourceLoc where, const PddlContext& ctx) {
  if (!expr.is_cons()) return expr;
  if (is_symbol_named(lisp::car(expr), quantifier)) {
    SourceLoc at = loc_or(expr, where);
    auto el = elements(expr, at, "a PDDL quantifier");
    if (el.size() != 3)
      fail(at, fmt::format("malformed PDDL {}: expected ({} (?v - type ...) formula) but found {}", quantifier,
                           quantifier, lisp::brief(expr)));
    auto vars = typed_vars(el[1].value, el[1].loc, ctx);
    std::vector<Value> names;
    for (const auto& v : vars) names.push_back(v.name);
    return lisp::list({el[0].value, lisp::list_from(names), type_condition(vars),
                       quantified_rewrite(el[2].value, quantifier, el[2].loc, ctx)});
  }
  return rewrite_list(expr, quantifier, where, ctx);
}

Value translate_precondition(Value pre, SourceLoc where, const PddlContext& ctx) {
  if (ctx.quantifiers) {
    if (!ctx.typing) fail(where, "PDDL quantifier translation needs a typing domain");
    pre = quantified_rewrite(pre, "EXISTS", where, ctx);
    pre = quantified_rewrite(pre, "FORALL", where, ctx);
  }
  return pre;
}

Value primitive_name(Value name) {
  const std::string& text = lisp::symbol_name(name);
  if (!text.empty() && text[0] == '!') return name;
  return lisp::sym("!" + text);
}

}  // namespace

std::vector<TypedName> parse_typed_list(const std::vector<Elem>& items) {
  std::vector<TypedName> out;
  size_t pending = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    if (is_symbol_named(items[i].value, "-")) {
      if (i + 1 >= items.size()) fail(items[i].loc, "a typed list ends with '-' and no type");
      for (size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = items[i + 1].value;
      pending = 0;
      ++i;
    } else {
      out.push_back({items[i].value, lisp::sym("OBJECT"), items[i].loc});
      ++pending;
    }
  }
  return out;
}

Operator translate_action(const Elem& name, const KeyArgs& keys, const PddlContext& ctx, SourceLoc loc) {
  Operator op;
  op.pddl_action = true;
  op.loc = loc;
  op.cost = Value::single(1.0f);
  std::vector<TypedName> params;
  if (auto* p = keys.find(":PARAMETERS")) params = typed_vars(p->value, p->loc, ctx);
  std::vector<Value> head{primitive_name(name.value)};
  for (const auto& v : params) head.push_back(v.name);
  op.head = lisp::list_from(head);
  Value pre;
  if (auto* p = keys.find(":PRECONDITION")) pre = translate_precondition(p->value, p->loc, ctx);
  if (ctx.typing) {
    // SHOP3 checks each parameter's type with ENFORCE, so an ill-typed task is an error.
    std::vector<Value> checks{lisp::sym("AND")};
    for (const auto& v : params) {
      Value quote = Value::symbol(lisp::S::QUOTE);
      checks.push_back(lisp::list({lisp::sym("ENFORCE"), lisp::list({v.type, v.name}),
                                   lisp::Heap::global().string("Parameter ~a unbound or ill-typed. Should be ~a"),
                                   lisp::list({quote, v.name}), lisp::list({quote, v.type})}));
    }
    pre = lisp::list({lisp::sym("AND"), lisp::list_from(checks), pre});
  }
  op.precondition = pre;
  if (auto* e = keys.find(":EFFECT")) {
    op.effect = e->value;
    if (ctx.conditional) {
      if (!ctx.typing) fail(e->loc, "PDDL quantifier translation needs a typing domain");
      op.effect = quantified_rewrite(e->value, "FORALL", e->loc, ctx);
    }
  }
  if (auto* c = keys.find(":COST")) op.cost = c->value;
  return op;
}

// (:pddl-method head [name] precondition task-net)
Method translate_pddl_method(const std::vector<Elem>& el, const PddlContext& ctx, SourceLoc loc) {
  if (el.size() < 4 || el.size() > 5)
    fail(loc, "malformed pddl-method: expected (:pddl-method (task args...) [name] precondition task-network)");
  if (!el[1].value.is_cons() || !lisp::car(el[1].value).is_symbol())
    fail(el[1].loc, fmt::format("expected the head of a pddl-method as (task args...) but found {}", lisp::brief(el[1].value)));
  Method m;
  m.head = el[1].value;
  m.loc = loc;
  const bool named = el[2].value.is_symbol();  // as SHOP3: (symbolp (third method)), so NIL counts as a name
  if (named && el.size() != 5) fail(loc, "malformed pddl-method: a name must be followed by a precondition and a task network");
  if (!named && el.size() != 4) fail(loc, "malformed pddl-method: expected a precondition and a task network");
  const Elem& pre = named ? el[3] : el[2];
  const Elem& tasks = named ? el[4] : el[3];
  Branch b;
  b.loc = pre.loc;
  b.name = named ? el[2].value
                 : Value::symbol(lisp::SymbolTable::global().gensym(lisp::symbol_name(lisp::car(m.head))));
  Value p = pre.value;
  if (p.is_cons() && is_symbol_named(lisp::car(p), ":SORT-BY")) {
    auto sb = elements(p, pre.loc, "(:sort-by ...)");
    if (sb.size() != 3 && sb.size() != 4) fail(pre.loc, "malformed :sort-by: expected (:sort-by key [predicate] goal)");
    std::vector<Value> parts;
    for (size_t i = 0; i + 1 < sb.size(); ++i) parts.push_back(sb[i].value);
    parts.push_back(translate_precondition(sb.back().value, sb.back().loc, ctx));
    p = lisp::list_from(parts);
  } else {
    p = translate_precondition(p, pre.loc, ctx);
  }
  b.precondition = p;
  // SHOP3's pddl-method task networks: NIL, (:ordered ...), (:task ...) or a single task.
  Value t = tasks.value;
  if (t.is_cons() && lisp::car(t).is_cons())
    fail(tasks.loc, fmt::format("illegal task network for a pddl-method: {} (write (:ordered ...))", lisp::brief(t)));
  if (t.is_cons() && is_symbol_named(lisp::car(t), ":UNORDERED"))
    fail(tasks.loc, "pddl-methods do not support :unordered task networks");
  b.task_list = t;
  m.branches.push_back(b);
  return m;
}

}  // namespace sc::shop::loader
