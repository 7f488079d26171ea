#include "shop/loader/domain_parser.hpp"

#include <algorithm>
#include <set>

#include "shop/loader/pddl_translate.hpp"

namespace sc::shop::loader {
namespace {

using lisp::NIL;

std::string upper_name(Value v) { return v.is_symbol() ? lisp::symbol_name(v) : std::string(); }

Value generated_name(const std::string& prefix) {
  return Value::symbol(lisp::SymbolTable::global().gensym(prefix));
}

bool named_label(Value v) { return v.is_symbol() && !v.is_nil() && !is_variable(v); }

// A task or operator head: a non-empty list whose first element is a symbol.
void expect_head(const Elem& head, std::string_view what) {
  if (!head.value.is_cons() || !lisp::car(head.value).is_symbol() || lisp::car(head.value).is_nil())
    fail(head.loc, fmt::format("expected the head of {} as a list (name args...) but found {}", what, lisp::brief(head.value)));
  (void)elements(head.value, head.loc, what);
}

class DomainBuilder {
 public:
  DomainBuilder(Domain& domain, const DomainFeatures& features) : d_(domain), f_(features) {}

  void item(const Elem& it) {
    if (!it.value.is_cons() || !is_keyword(lisp::car(it.value)))
      fail(it.loc, fmt::format("expected a domain item such as (:operator ...), (:method ...) or (:- ...) but found {}",
                               lisp::brief(it.value)));
    const std::string key = upper_name(lisp::car(it.value));
    auto el = elements(it.value, it.loc, "a domain item");
    if (key == ":OPERATOR") return operator_item(el, it.loc);
    if (key == ":OP") return op_item(el, it.loc);
    if (key == ":METHOD") return method_item(el, it.loc);
    if (key == ":-") return axiom_item(el, it.loc);
    if (key == ":ACTION") return pddl_only(key, it.loc), action_item(el, it.loc);
    if (key == ":PDDL-METHOD") return pddl_only(key, it.loc), pddl_method_item(el, it.loc);
    if (key == ":PREDICATES" || key == ":REQUIREMENTS") return pddl_only(key, it.loc);
    if (key == ":STATIC") {
      if (!f_.static_preds) fail(it.loc, "(:static ...) needs a domain class with static predicates (e.g. :type pddl-domain)");
      return;
    }
    if (key == ":TYPES") return;  // handled before the other items (types_item)
    if (key == ":CONSTANTS" || key == ":FUNCTIONS" || key == ":DERIVED")
      fail(it.loc, fmt::format("unsupported domain item {}: PDDL constants, metric fluents and derived predicates are not "
                               "supported",
                               key));
    fail(it.loc, fmt::format("unknown domain item keyword {}; expected :operator, :op, :method, :-, :action, "
                             ":pddl-method, :types, :predicates, :requirements, :static or :include",
                             key));
  }

  void types_item(const Elem& it) {
    if (!f_.typing) fail(it.loc, "(:types ...) needs a PDDL typing domain class (e.g. :type pddl-domain)");
    auto el = elements(it.value, it.loc, "(:types ...)");
    std::vector<Elem> rest(el.begin() + 1, el.end());
    for (const auto& e : rest)
      if (!e.value.is_symbol()) fail(e.loc, fmt::format("expected a type name in (:types ...) but found {}", lisp::brief(e.value)));
    auto typed = parse_typed_list(rest);
    types_.insert(lisp::intern("OBJECT"));
    for (const auto& t : typed) types_.insert(t.name.as_symbol());
    // SHOP3 processes the types first and pushes one axiom per type onto each super-type's
    // list, so the super-type lists end up in reverse declaration order, after every other axiom.
    for (auto t = typed.rbegin(); t != typed.rend(); ++t) {
      Value x = lisp::sym("?X");
      Value head = lisp::list({t->type, x});
      Value body = lisp::list({t->name, x});
      type_axioms_.push_back(Axiom{head, {Branch{generated_name(upper_name(t->type)), body, NIL, t->loc}}, t->loc});
    }
  }

  void finish() {
    for (auto& ax : type_axioms_) d_.axioms.push_back(std::move(ax));
    const lisp::SymbolId inop = lisp::intern("!!INOP");
    bool has_inop = std::any_of(d_.operators.begin(), d_.operators.end(), [&](const Operator& op) { return op.name() == inop; });
    if (!has_inop) {
      Operator op;
      op.head = lisp::list({Value::symbol(inop)});
      op.cost = Value::fixnum(0);
      op.loc = d_.loc;
      d_.operators.push_back(op);
    }
  }

 private:
  void pddl_only(const std::string& key, SourceLoc loc) const {
    if (!f_.pddl)
      fail(loc, fmt::format("{} needs a PDDL domain class: write (defdomain (name :type pddl-domain) ...)", key));
  }

  void add_operator(Operator op) {
    for (const auto& other : d_.operators)
      if (other.name() == op.name())
        fail(op.loc, fmt::format("there is more than one operator named {}", lisp::symbol_name(lisp::car(op.head))));
    d_.operators.push_back(std::move(op));
  }

  static void expect_primitive_name(const Elem& head) {
    if (!lisp::symbol_info(lisp::car(head.value)).primitive)
      fail(head.loc, fmt::format("operator name {} must start with '!'", lisp::brief(lisp::car(head.value))));
  }

  // SHOP3 process-operator: 4 = SHOP1 (head del add), 5 with numeric last = SHOP1 with cost,
  // 5 = SHOP2 (head pre del add), 6 = SHOP2 with cost.
  void operator_item(const std::vector<Elem>& el, SourceLoc loc) {
    if (el.size() < 4 || el.size() > 6)
      fail(loc, fmt::format("malformed operator: expected (:operator (!name args...) precondition delete-list add-list "
                            "[cost]) but found {} elements after :operator",
                            el.size() - 1));
    expect_head(el[1], "an operator");
    expect_primitive_name(el[1]);
    Operator op;
    op.head = el[1].value;
    op.loc = loc;
    op.cost = Value::single(1.0f);
    if (el.size() == 4 || (el.size() == 5 && el[4].value.is_number())) {
      op.delete_list = effect_list(el[2]);
      op.add_list = effect_list(el[3]);
      if (el.size() == 5) op.cost = el[4].value;
    } else {
      op.precondition = el[2].value;
      op.delete_list = effect_list(el[3]);
      op.add_list = effect_list(el[4]);
      if (el.size() == 6) op.cost = el[5].value;
    }
    add_operator(std::move(op));
  }

  // A delete or add list: a list of atoms / forall / :protection items, or a single variable.
  static Value effect_list(const Elem& e) {
    if (is_variable(e.value) || e.value.is_nil()) return e.value;
    if (!e.value.is_cons())
      fail(e.loc, fmt::format("expected a list of atoms as delete or add list but found {}", lisp::brief(e.value)));
    for (const auto& item : elements(e.value, e.loc, "a delete or add list")) {
      if (is_variable(item.value)) continue;
      if (!item.value.is_cons() || !lisp::car(item.value).is_symbol())
        fail(item.loc, fmt::format("expected an atom (predicate args...) in a delete or add list but found {}", lisp::brief(item.value)));
      if (is_symbol_named(lisp::car(item.value), "FORALL")) {
        auto fa = elements(item.value, item.loc, "a forall effect");
        if (fa.size() != 4)
          fail(item.loc, fmt::format("malformed forall effect: expected (forall (?v...) bounds atoms) but found {}", lisp::brief(item.value)));
        if (!fa[1].value.is_list())
          fail(fa[1].loc, "the first argument to a forall effect should be a list of variables");
        for (const auto& v : elements(fa[1].value, fa[1].loc, "forall variables"))
          if (!is_variable(v.value)) fail(v.loc, fmt::format("expected a variable in a forall variable list but found {}", lisp::brief(v.value)));
      }
    }
    return e.value;
  }

  void op_item(const std::vector<Elem>& el, SourceLoc loc) {
    if (el.size() < 2) fail(loc, "malformed :op: expected (:op (!name args...) :precond p :delete d :add a [:cost c])");
    expect_head(el[1], "an operator");
    expect_primitive_name(el[1]);
    auto keys = keyword_args(el, 2, loc, "(:op ...)");
    Operator op;
    op.head = el[1].value;
    op.loc = loc;
    op.cost = Value::single(1.0f);
    if (auto* p = keys.find(":PRECOND")) {
      Value pre = p->value;
      // SHOP3 process-op: an implicit conjunction ((a) (b)) becomes (and (a) (b)), ((a)) becomes (a).
      if (pre.is_cons() && lisp::car(pre).is_list() && !lisp::car(pre).is_nil() && lisp::car(lisp::car(pre)).is_symbol())
        pre = lisp::length(pre) == 1 ? lisp::car(pre) : lisp::Heap::global().cons(lisp::sym("AND"), pre, p->loc);
      op.precondition = pre;
    }
    if (auto* a = keys.find(":ADD")) op.add_list = effect_list(*a);
    if (auto* dl = keys.find(":DELETE")) op.delete_list = effect_list(*dl);
    if (auto* c = keys.find(":COST")) op.cost = c->value;
    add_operator(std::move(op));
  }

  void method_item(const std::vector<Elem>& el, SourceLoc loc) {
    if (el.size() < 2) fail(loc, "malformed method: expected (:method (task args...) [name] precondition task-list ...)");
    size_t head_at = 1;
    Value label;
    if (el[1].value.is_symbol()) {  // (:method label (task ...) ...)
      label = el[1].value;
      head_at = 2;
      if (el.size() < 3) fail(loc, "malformed method: the label is not followed by a task head");
    }
    expect_head(el[head_at], "a method");
    Method m;
    m.head = el[head_at].value;
    m.loc = loc;
    std::vector<Elem> tail(el.begin() + static_cast<long>(head_at) + 1, el.end());
    if (f_.pure_logic) {
      size_t body = tail.size() - ((!tail.empty() && tail[0].value.is_symbol()) ? 1 : 0);
      if (body > 2)
        fail(loc, "methods with if-then-else branches are not allowed in a pure-logic domain (pure-logic-domain-mixin)");
    }
    const std::string task = upper_name(lisp::car(m.head));
    const bool singleton = tail.size() == 1 || (tail.size() == 2 && named_label(tail[0].value));
    Value method_id = label;
    if (method_id.is_nil()) {
      if (singleton && named_label(tail[0].value)) method_id = tail[0].value;
      else method_id = generated_name("METH-" + task);
    }
    size_t i = 0;
    for (int counter = 0; i < tail.size(); ++counter) {
      Branch b;
      b.loc = tail[i].loc;
      if (named_label(tail[i].value)) {
        b.name = tail[i].value;
        ++i;
        if (i >= tail.size()) fail(b.loc, fmt::format("method branch {} has no precondition and task list", lisp::brief(b.name)));
      } else if (singleton) {
        b.name = method_id;
      } else {
        b.name = generated_name(fmt::format("{}{}--", upper_name(method_id), counter));
      }
      b.precondition = tail[i++].value;
      if (i < tail.size()) b.task_list = tail[i++].value;
      m.branches.push_back(b);
    }
    if (m.branches.empty()) fail(loc, fmt::format("method for {} has no precondition and task list", task));
    d_.methods.push_back(std::move(m));
  }

  static bool rest_shop2_axiom(const std::vector<Elem>& el, size_t from) {
    size_t n = el.size() - from;
    if (n < 2 || n == 3) return false;
    bool pair = !el[from].value.is_cons() && el[from + 1].value.is_list();
    if (n == 2) return pair;
    return pair && rest_shop2_axiom(el, from + 2);
  }

  // SHOP3 regularize-axiom: SHOP2 style is name/body pairs; otherwise each list is a body
  // (named <head><n>--) and a symbol labels the body after it.
  void axiom_item(const std::vector<Elem>& el, SourceLoc loc) {
    if (el.size() < 2) fail(loc, "malformed axiom: expected (:- (predicate args...) body...)");
    expect_head(el[1], "an axiom");
    Axiom ax;
    ax.head = el[1].value;
    ax.loc = loc;
    const std::string pred = upper_name(lisp::car(ax.head));
    if (el.size() > 3 && rest_shop2_axiom(el, 2)) {
      for (size_t i = 2; i < el.size(); i += 2) ax.branches.push_back(Branch{el[i].value, el[i + 1].value, NIL, el[i].loc});
    } else {
      int counter = 0;
      for (size_t i = 2; i < el.size();) {
        ++counter;
        if (el[i].value.is_list()) {
          ax.branches.push_back(Branch{generated_name(fmt::format("{}{}--", pred, counter)), el[i].value, NIL, el[i].loc});
          ++i;
        } else {
          if (i + 1 >= el.size()) fail(el[i].loc, fmt::format("axiom branch label {} has no body", lisp::brief(el[i].value)));
          ax.branches.push_back(Branch{el[i].value, el[i + 1].value, NIL, el[i].loc});
          i += 2;
        }
      }
    }
    d_.axioms.push_back(std::move(ax));
  }

  [[nodiscard]] PddlContext pddl_context() const { return PddlContext{f_.typing, f_.quantifiers, f_.conditional, &types_}; }

  void action_item(const std::vector<Elem>& el, SourceLoc loc) {
    if (el.size() < 2 || !el[1].value.is_symbol() || el[1].value.is_nil())
      fail(loc, "malformed action: expected (:action name :parameters (...) :precondition p :effect e)");
    auto keys = keyword_args(el, 2, loc, "(:action ...)");
    for (const auto& [k, e] : keys.items)
      if (k != ":PARAMETERS" && k != ":PRECONDITION" && k != ":EFFECT" && k != ":COST")
        fail(e.loc, fmt::format("unknown keyword {} in (:action ...); expected :parameters, :precondition, :effect or :cost", k));
    Operator op = translate_action(el[1], keys, pddl_context(), loc);
    add_operator(std::move(op));
  }

  void pddl_method_item(const std::vector<Elem>& el, SourceLoc loc) {
    d_.methods.push_back(translate_pddl_method(el, pddl_context(), loc));
  }

  Domain& d_;
  DomainFeatures f_;
  std::set<lisp::SymbolId> types_{lisp::intern("OBJECT")};
  std::vector<Axiom> type_axioms_;
};

void expand_includes(const std::vector<Elem>& items, const IncludeResolver& include, std::vector<Elem>& out, int depth) {
  for (const auto& it : items) {
    if (it.value.is_cons() && is_symbol_named(lisp::car(it.value), ":INCLUDE")) {
      auto el = elements(it.value, it.loc, "(:include ...)");
      if (el.size() < 2 || el.size() > 3 || !el[1].value.is_symbol())
        fail(it.loc, "malformed include: expected (:include domain-name [pathname])");
      if (depth > 20) fail(it.loc, "includes nested more than 20 deep (an include cycle?)");
      auto included = include(el[1].value, el.size() == 3 ? el[2].value : NIL, it.loc);
      expand_includes(included, include, out, depth + 1);
    } else {
      out.push_back(it);
    }
  }
}

}  // namespace

DomainClasses::DomainClasses() {
  DomainFeatures pddl;
  pddl.pddl = true;
  DomainFeatures full = pddl;
  full.typing = full.equality = full.quantifiers = full.conditional = full.static_preds = true;
  DomainFeatures pure;
  pure.pure_logic = true;
  base_["DOMAIN"] = {};
  base_["SIMPLE-PDDL-DOMAIN"] = pddl;
  base_["PDDL-DOMAIN"] = full;
  DomainFeatures adl = pddl;
  adl.typing = adl.equality = adl.quantifiers = adl.conditional = true;
  base_["ADL-DOMAIN"] = adl;
  base_["PURE-LOGIC-DOMAIN-MIXIN"] = pure;
}

void DomainClasses::define(const std::string& name, const std::vector<std::string>& supers, SourceLoc loc) {
  for (const auto& s : supers) (void)features(s, loc);
  supers_[name] = supers;
}

DomainFeatures DomainClasses::features(const std::string& name, SourceLoc loc) const {
  if (auto b = base_.find(name); b != base_.end()) return b->second;
  auto s = supers_.find(name);
  if (s == supers_.end())
    fail(loc, fmt::format("unknown domain class {}; expected DOMAIN, SIMPLE-PDDL-DOMAIN, PDDL-DOMAIN, ADL-DOMAIN or a class "
                          "defined with defclass from them",
                          name));
  DomainFeatures f;
  for (const auto& super : s->second) {
    DomainFeatures g = features(super, loc);
    f.pddl |= g.pddl;
    f.typing |= g.typing;
    f.equality |= g.equality;
    f.quantifiers |= g.quantifiers;
    f.conditional |= g.conditional;
    f.static_preds |= g.static_preds;
    f.pure_logic |= g.pure_logic;
  }
  return f;
}

Domain parse_defdomain(Value form, SourceLoc loc, const DomainClasses& classes, const IncludeResolver& include) {
  auto el = elements(form, loc, "defdomain");
  if (el.size() != 3) fail(loc, "malformed defdomain: expected (defdomain name-or-(name options...) (items...))");
  Domain d;
  d.loc = loc;
  std::string type = "DOMAIN";
  if (el[1].value.is_symbol() && !el[1].value.is_nil()) {
    d.name = el[1].value.as_symbol();
  } else if (el[1].value.is_cons() && lisp::car(el[1].value).is_symbol()) {
    auto opts = elements(el[1].value, el[1].loc, "defdomain name and options");
    d.name = opts[0].value.as_symbol();
    auto keys = keyword_args(opts, 1, el[1].loc, "defdomain options");
    if (auto* t = keys.find(":TYPE")) {
      Value tv = t->value;
      if (tv.is_cons() && lisp::car(tv).as_symbol() == lisp::S::QUOTE) tv = second(tv);
      if (!tv.is_symbol()) fail(t->loc, fmt::format("expected a domain class name after :type but found {}", lisp::brief(tv)));
      type = lisp::symbol_name(tv);
      d.type = tv.as_symbol();
    }
  } else {
    fail(el[1].loc, fmt::format("expected a domain name or (name options...) but found {}", lisp::brief(el[1].value)));
  }
  const DomainFeatures features = classes.features(type, el[1].loc);
  if (!el[2].value.is_list()) fail(el[2].loc, fmt::format("expected the list of domain items but found {}", lisp::brief(el[2].value)));
  std::vector<Elem> items;
  expand_includes(elements(el[2].value, el[2].loc, "the domain items"), include, items, 0);

  DomainBuilder builder(d, features);
  if (features.equality) {
    Value x = lisp::sym("?X");
    d.axioms.push_back(Axiom{lisp::list({lisp::sym("="), x, x}), {Branch{generated_name("="), NIL, NIL, loc}}, loc});
  }
  // Types are known before any action or method is parsed (SHOP3 moves :types last and parses in reverse).
  for (const auto& it : items)
    if (it.value.is_cons() && is_symbol_named(lisp::car(it.value), ":TYPES")) builder.types_item(it);
  for (const auto& it : items) builder.item(it);
  builder.finish();
  return d;
}

}  // namespace sc::shop::loader
