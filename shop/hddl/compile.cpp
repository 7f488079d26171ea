#include "shop/hddl/compile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include "parsers/hddl/reader.hpp"
#include "shop/hddl/settled_goals.hpp"
#include "support/ascii.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::hddl {
namespace {

namespace h = parsers::hddl;
using lisp::NIL;
using parsers::hddl::folded;

Value list(const std::vector<Value>& items) { return lisp::list_from(items); }

// Lazy binding splits a method precondition only when its expected answers (the product of
// its binders' estimates) reach this: below it the levels cost more expansions than the
// answers they save, and the answer order of small preconditions stays SHOP's.
constexpr double kLazyAnswers = 1000;

// Variables in scope: HDDL name (lower case) -> the SHOP term standing for it.
using Substitution = std::map<std::string, Value>;

class Compiler {
 public:
  Compiler(const h::Domain& d, const h::Problem& p, const CompileOptions& o, Compiled& out) : d_(d), p_(p), o_(o), out_(out) {}

  void run() {
    for (const auto& t : d_.types) parent_[folded(t.name.text)] = folded(t.parent.text);
    for (const auto& m : d_.methods) methods_of_[folded(m.task.name.text)].push_back(&m);
    for (const auto* objects : {&d_.constants, &p_.objects})
      for (const auto& o : *objects) object_type_.emplace(folded(o.name.text), folded(o.type.text));
    for (const auto& a : d_.actions) {
      actions_[folded(a.name.text)] = &a;
      effect_predicates(a.effect);
    }
    if (o_.cycle_avoidance) find_recursion();
    for (const auto& f : p_.init) {
      auto& st = init_stats_[folded(f.predicate.text)];
      ++st.count;
      st.distinct.resize(std::max(st.distinct.size(), f.args.size()));
      for (size_t i = 0; i < f.args.size(); ++i) st.distinct[i].insert(folded(f.args[i].text));
    }
    for (const auto& c : d_.constants) count_type(c);
    for (const auto& o : p_.objects) count_type(o);
    // Constants and objects are spelled as declared (the goal and :init may write them otherwise).
    for (const auto& c : d_.constants) name(c.name);
    for (const auto& o : p_.objects) name(o.name);
    Domain& dom = out_.domain;
    dom.name = name(d_.name).as_symbol();
    dom.loc = d_.loc;
    dom.reductions_bind_task_variables = o_.deferred_binding;
    // PDDL equality, as SHOP3 gives PDDL domains: (:- (= ?x ?x) nil).
    const Value x = lisp::sym("?X");
    dom.axioms.push_back(Axiom{list({lisp::sym("="), x, x}), {Branch{lisp::sym("%SAME"), NIL, NIL, d_.loc}}, d_.loc});
    for (const auto& a : d_.actions) dom.operators.push_back(action(a));
    for (const auto& m : d_.methods) method(m);
    for (const auto& t : d_.tasks)
      if (recursive_.count(folded(t.name.text)) != 0) path_operators(t);
    for (const auto& t : d_.tasks)
      if (memo_tasks_.count(folded(t.name.text)) != 0) done_operator(t);
    root();
    dom.methods.insert(dom.methods.end(), binding_levels_.begin(), binding_levels_.end());
    Operator inop;  // SHOP3's !!INOP, which the engine expects every domain to have
    inop.head = list({lisp::sym("!!INOP")});
    inop.cost = Value::fixnum(0);
    inop.loc = d_.loc;
    dom.operators.push_back(inop);
    problem();
  }

 private:
  // The symbol of an HDDL name, recording its spelling.
  Value name(const h::Name& n, const std::string& prefix = "") {
    // Names recur at every reference: each spelling is upper-cased and interned once.
    const std::string* key = &n.text;
    std::string prefixed;
    if (!prefix.empty()) key = &(prefixed = prefix + n.text);
    if (auto it = names_.find(*key); it != names_.end()) return it->second;
    Value v = lisp::sym(ascii_upper(*key));
    out_.spelling.emplace(v.as_symbol(), n.text);
    names_.emplace(*key, v);
    return v;
  }
  void count_type(const h::Typed& o) {
    std::string t = folded(o.type.text);
    for (size_t guard = 0; guard <= parent_.size() + 1; ++guard) {
      ++type_size_[t];
      if (t == "object") break;
      auto it = parent_.find(t);
      t = it == parent_.end() ? "object" : it->second;
    }
  }
  Value type_predicate(const std::string& type) {
    if (auto it = type_predicates_.find(type); it != type_predicates_.end()) return it->second;
    return type_predicates_.emplace(type, lisp::sym("%" + ascii_upper(type))).first->second;
  }
  Value type_atom(const h::Name& type, Value term) { return list({type_predicate(type.text), term}); }

  Value term(const h::Name& n, const Substitution& s) {
    if (n.is_variable()) return s.at(folded(n.text));
    return name(n);
  }

  // Fresh SHOP variables for quantified HDDL variables (they may shadow outer names).
  std::vector<Value> bind_fresh(const std::vector<h::Typed>& vars, Substitution& s) {
    std::vector<Value> out;
    for (const auto& v : vars) {
      Value fresh = lisp::sym(fmt::format("{}.{}", ascii_upper(v.name.text), ++fresh_));
      s[folded(v.name.text)] = fresh;
      out.push_back(fresh);
    }
    return out;
  }
  Value bounds(const std::vector<h::Typed>& vars, const std::vector<Value>& terms) {
    std::vector<Value> atoms{lisp::sym("AND")};
    for (size_t i = 0; i < vars.size(); ++i) atoms.push_back(type_atom(vars[i].type, terms[i]));
    return list(atoms);
  }

  Value formula(const h::Formula& f, const Substitution& s) {
    using K = h::Formula::Kind;
    auto children = [&](const char* op) {
      std::vector<Value> items{lisp::sym(op)};
      for (const auto& c : f.children) items.push_back(formula(c, s));
      return list(items);
    };
    switch (f.kind) {
      case K::True: return list({lisp::sym("AND")});
      case K::Atom: {
        std::vector<Value> items{name(f.predicate)};
        for (const auto& a : f.args) items.push_back(term(a, s));
        return list(items);
      }
      case K::Equal: return list({lisp::sym("="), term(f.args[0], s), term(f.args[1], s)});
      case K::And: return children("AND");
      case K::Or: return children("OR");
      case K::Not: return children("NOT");
      case K::Imply: return children("IMPLY");
      case K::Forall:
      case K::Exists: {
        Substitution inner = s;
        auto vars = bind_fresh(f.variables, inner);
        return list({lisp::sym(f.kind == K::Forall ? "FORALL" : "EXISTS"), list(vars), bounds(f.variables, vars),
                     formula(f.children[0], inner)});
      }
    }
    return NIL;
  }

  Value effect(const h::Effect& e, const Substitution& s) {
    switch (e.kind) {
      case h::Effect::Add:
      case h::Effect::Delete: {
        std::vector<Value> items{name(e.predicate)};
        for (const auto& a : e.args) items.push_back(term(a, s));
        Value atom = list(items);
        return e.kind == h::Effect::Add ? atom : list({lisp::sym("NOT"), atom});
      }
      case h::Effect::And: {
        std::vector<Value> items{lisp::sym("AND")};
        for (const auto& c : e.children) items.push_back(effect(c, s));
        return list(items);
      }
      case h::Effect::Forall: {
        Substitution inner = s;
        auto vars = bind_fresh(e.variables, inner);
        return list({lisp::sym("FORALL"), list(vars), bounds(e.variables, vars), effect(e.children[0], inner)});
      }
      case h::Effect::When: return list({lisp::sym("WHEN"), formula(e.condition, s), effect(e.children[0], s)});
    }
    return NIL;
  }

  static Substitution parameters(const std::vector<h::Typed>& params, std::vector<Value>& vars) {
    Substitution s;
    for (const auto& p : params) {
      Value v = lisp::sym(ascii_upper(p.name.text));
      s[folded(p.name.text)] = v;
      vars.push_back(v);
    }
    return s;
  }

  Operator action(const h::Action& a) {
    Operator op;
    std::vector<Value> vars;
    Substitution s = parameters(a.parameters, vars);
    std::vector<Value> head{name(a.name, "!")};
    head.insert(head.end(), vars.begin(), vars.end());
    op.head = list(head);
    // The arguments are ground when the action runs: the precondition, then the types.
    std::vector<Value> pre{lisp::sym("AND"), formula(a.precondition, s)};
    for (size_t i = 0; i < vars.size(); ++i) pre.push_back(type_atom(a.parameters[i].type, vars[i]));
    op.precondition = list(pre);
    op.effect = effect(a.effect, s);
    op.pddl_action = true;
    op.cost = Value::single(1.0f);
    op.loc = a.loc;
    return op;
  }

  // Top-level conjuncts of a formula (nested ands flattened, trues dropped).
  static void conjuncts(const h::Formula& f, std::vector<const h::Formula*>& out) {
    if (f.kind == h::Formula::Kind::True) return;
    if (f.kind == h::Formula::Kind::And) {
      for (const auto& c : f.children) conjuncts(c, out);
      return;
    }
    out.push_back(&f);
  }

  // A set of method variables, as indices into the method's parameters (a variable
  // declared twice is its first index).
  struct VarSet {
    std::vector<bool> has;
    explicit VarSet(size_t n = 0) : has(n, false) {}
    bool insert(int i) {
      if (has[static_cast<size_t>(i)]) return false;
      has[static_cast<size_t>(i)] = true;
      return true;
    }
    [[nodiscard]] bool contains(int i) const { return has[static_cast<size_t>(i)]; }
  };
  // The method variables (parameter indices) that a formula's free variables stand for under
  // `sub` (a pulled-up formula's terms are method terms; quantified variables are not free),
  // in `out` in the order first met, each once.
  void free_method_vars(const h::Formula& f, const Substitution& sub, const std::map<uint64_t, int>& var_of,
                        const std::vector<std::string>& shadowed, std::vector<int>& out) const {
    for (const auto& a : f.args) {
      if (!a.is_variable()) continue;
      const std::string v = folded(a.text);
      if (std::find(shadowed.begin(), shadowed.end(), v) != shadowed.end()) continue;
      auto it = var_of.find(sub.at(v).bits());
      if (it != var_of.end() && std::find(out.begin(), out.end(), it->second) == out.end()) out.push_back(it->second);
    }
    if (f.variables.empty()) {
      for (const auto& c : f.children) free_method_vars(c, sub, var_of, shadowed, out);
      return;
    }
    std::vector<std::string> inner = shadowed;
    for (const auto& v : f.variables) inner.push_back(folded(v.name.text));
    for (const auto& c : f.children) free_method_vars(c, sub, var_of, inner, out);
  }

  // A method precondition ordered for depth-first search (docs/hddl.md, "literal order"):
  // the task's argument types first (the task binds them); then, repeatedly, the positive
  // atom with the fewest unbound variables (the first written among equals), each followed
  // by the types of the variables it binds; then the types of the variables still unbound
  // (which enumerates their objects). Every other conjunct (not, =, or, imply, quantifiers)
  // comes as soon as all its variables are bound, so it filters early and means what HDDL
  // means (a SHOP `not` over unbound variables would not).
  // The conjuncts come in segments, a new one at each conjunct that binds variables after
  // the first that does (see lazy binding in method()).
  struct Segment {
    std::vector<Value> conjuncts;
    std::vector<std::string> binds;  // the method variables its conjuncts bind, in order
    double answers = 1;              // the product of its binders' expected answers
  };
  // The answers an atom is expected to have with the method variables in `bound` bound:
  // the initial state's atoms of its predicate over the distinct values at its bound places.
  double answers(const h::Formula& f, const Substitution& sub, const std::map<uint64_t, int>& var_of, const VarSet& bound) const {
    auto it = init_stats_.find(folded(f.predicate.text));
    if (it == init_stats_.end()) return 0;
    double n = static_cast<double>(it->second.count);
    for (size_t i = 0; i < f.args.size() && i < it->second.distinct.size(); ++i) {
      bool is_bound = true;
      if (f.args[i].is_variable()) {
        auto v = var_of.find(sub.at(folded(f.args[i].text)).bits());
        is_bound = v == var_of.end() || bound.contains(v->second);
      }
      if (is_bound) n /= static_cast<double>(std::max<size_t>(1, it->second.distinct[i].size()));
    }
    return n;
  }
  // `deferrable`: variables that may be left unbound when no conjunct mentions them (deferred
  // binding, see deferrable()).
  std::vector<Segment> precondition(const std::vector<h::Typed>& params, const Substitution& s, const std::set<std::string>& bound_by_head,
                                    const std::vector<std::pair<const h::Formula*, const Substitution*>>& parts,
                                    const std::set<std::string>& deferrable) {
    std::vector<Segment> segments(1);
    std::vector<Value>* out = &segments.back().conjuncts;
    const size_t n = params.size();
    std::vector<std::string> names(n);  // folded
    std::vector<int> index(n);          // the first parameter of the same name
    std::map<uint64_t, int> var_of;
    for (size_t i = 0; i < n; ++i) {
      names[i] = folded(params[i].name.text);
      index[i] = static_cast<int>(std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) - names.begin());
      var_of[s.at(names[i]).bits()] = index[i];
    }
    VarSet bound(n), head(n);
    for (size_t i = 0; i < n; ++i)
      if (bound_by_head.count(names[i]) != 0) {
        bound.insert(index[i]);
        head.insert(index[i]);
      }
    auto type_checks = [&](const VarSet& vars) {
      for (size_t i = 0; i < n; ++i)
        if (vars.contains(index[i])) out->push_back(type_atom(params[i].type, s.at(names[i])));
    };
    struct Part {
      const h::Formula* f;
      const Substitution* sub;
      std::vector<int> vars;
      bool done = false;
    };
    std::vector<Part> atoms, rest;
    for (const auto& [f, sub] : parts) {
      Part part{f, sub, {}};
      free_method_vars(*f, *sub, var_of, {}, part.vars);
      (f->kind == h::Formula::Kind::Atom ? atoms : rest).push_back(std::move(part));
    }
    auto unbound_count = [&](const Part& p) {
      size_t k = 0;
      for (const int v : p.vars) k += bound.contains(v) ? 0 : 1;
      return k;
    };
    auto ready_rest = [&] {
      if (!o_.literal_order) return;
      for (auto& r : rest)
        if (!r.done && unbound_count(r) == 0) {
          out->push_back(formula(*r.f, *r.sub));
          r.done = true;
        }
    };
    // `conjunct` binds the variables of `vars` not bound yet, with `expected` answers; one
    // that may have several starts a new segment when the current one has such a binder.
    auto bind = [&](Value conjunct, const std::vector<int>& vars, double expected, bool is_type_check = false) {
      VarSet fresh(n);
      bool any = false;
      for (const int v : vars)
        if (bound.insert(v)) {
          fresh.insert(v);
          any = true;
        }
      if (any && expected > 1.5) {
        if (segments.back().answers > 1.5) {
          segments.emplace_back();
          out = &segments.back().conjuncts;
        }
        segments.back().answers *= expected;
      }
      out->push_back(conjunct);
      for (size_t i = 0; i < n; ++i)
        if (fresh.contains(index[i])) segments.back().binds.push_back(names[i]);
      if (!is_type_check) type_checks(fresh);
      ready_rest();
    };
    type_checks(head);
    ready_rest();
    for (size_t emitted = 0; emitted < atoms.size(); ++emitted) {
      Part* best = nullptr;
      for (auto& a : atoms)
        if (!a.done && (best == nullptr || (o_.literal_order && unbound_count(a) < unbound_count(*best)))) best = &a;
      best->done = true;
      bind(formula(*best->f, *best->sub), best->vars, answers(*best->f, *best->sub, var_of, bound));
    }
    auto mentioned = [&](int v) {
      for (const auto* list : {&atoms, &rest})
        for (const auto& part : *list)
          if (std::find(part.vars.begin(), part.vars.end(), v) != part.vars.end()) return true;
      return false;
    };
    for (size_t i = 0; i < n; ++i)
      if (!bound.contains(index[i]) && (deferrable.count(names[i]) == 0 || mentioned(index[i])))
        bind(type_atom(params[i].type, s.at(names[i])), {index[i]}, static_cast<double>(type_size_[folded(params[i].type.text)]), true);
    for (auto& r : rest)
      if (!r.done) out->push_back(formula(*r.f, *r.sub));
    return segments;
  }
  static Value conjunction(const std::vector<Segment>& segments) {
    std::vector<Value> all{lisp::sym("AND")};
    for (const auto& seg : segments) all.insert(all.end(), seg.conjuncts.begin(), seg.conjuncts.end());
    return list(all);
  }



  std::vector<Value> task_list(const std::vector<h::TaskCall>& calls, const Substitution& s) {
    std::vector<Value> out;
    for (const auto& c : calls) {
      const bool primitive = actions_.count(folded(c.name.text)) != 0;
      std::vector<Value> items{name(c.name, primitive ? "!" : "")};
      for (const auto& a : c.args) items.push_back(term(a, s));
      out.push_back(list(items));
    }
    return out;
  }

  // The action a task call starts with (itself, or through tasks with one method whose
  // first subtask it is), its parameters mapped in `sub` to the caller's terms where the
  // chain passes them on; nullptr when there is no such single action.
  const h::Action* starting_action(const h::TaskCall& call, const Substitution& caller, Substitution& sub, int depth) const {
    auto mapped = [&](const h::Name& arg) -> std::optional<Value> {
      if (!arg.is_variable()) return lisp::sym(ascii_upper(arg.text));
      auto it = caller.find(folded(arg.text));
      if (it == caller.end()) return std::nullopt;
      return it->second;
    };
    auto act = actions_.find(folded(call.name.text));
    if (act != actions_.end()) {
      for (size_t j = 0; j < act->second->parameters.size(); ++j)
        if (auto v = mapped(call.args[j])) sub[folded(act->second->parameters[j].name.text)] = *v;
      return act->second;
    }
    const auto& methods = methods_of(folded(call.name.text));
    if (methods.size() != 1) return nullptr;
    const h::Method* only = methods[0];
    if (only->subtasks.empty() || depth > 8) return nullptr;
    Substitution inner;
    for (size_t j = 0; j < only->task.args.size(); ++j)
      if (only->task.args[j].is_variable())
        if (auto v = mapped(call.args[j])) inner[folded(only->task.args[j].text)] = *v;
    return starting_action(only->subtasks[0], inner, sub, depth + 1);
  }
  static bool all_mapped(const h::Formula& f, const Substitution& sub) {
    for (const auto& a : f.args)
      if (a.is_variable() && sub.count(folded(a.text)) == 0) return false;
    return true;
  }
  void reachable_actions(const std::string& task, std::set<const h::Action*>& out) const {
    std::set<std::string> seen;
    std::vector<std::string> todo{task};
    while (!todo.empty()) {
      std::string t = todo.back();
      todo.pop_back();
      if (!seen.insert(t).second) continue;
      auto act = actions_.find(t);
      if (act != actions_.end()) {
        out.insert(act->second);
        continue;
      }
      for (const h::Method* m : methods_of(t))
        for (const auto& c : m->subtasks) todo.push_back(folded(c.name.text));
    }
  }
  const std::vector<const h::Method*>& methods_of(const std::string& task) const {
    static const std::vector<const h::Method*> none;
    auto it = methods_of_.find(task);
    return it == methods_of_.end() ? none : it->second;
  }
  bool subtype_or_same(std::string t, const std::string& of) const {
    for (size_t guard = 0; guard <= parent_.size() + 1; ++guard) {
      if (t == of || of == "object") return true;
      if (t == "object") return false;
      auto it = parent_.find(t);
      t = it == parent_.end() ? "object" : it->second;
    }
    return false;
  }
  // The declared type of a term of `params` (a variable) or of a constant or object.
  std::string type_of(const h::Name& n, const std::vector<h::Typed>& params) const {
    for (const auto& p : params)
      if (h::same_name(p.name.text, n.text)) return folded(p.type.text);
    auto it = object_type_.find(folded(n.text));  // constants first, then objects
    return it == object_type_.end() ? "object" : it->second;
  }
  // May one of `actions` add or delete an atom like `f` (an atom of `owner`'s precondition)?
  bool may_change(const h::Formula& f, const h::Action& owner, const std::set<const h::Action*>& actions) const {
    for (const auto* a : actions)
      if (effect_may_match(a->effect, *a, a->parameters, f, owner)) return true;
    return false;
  }
  bool effect_may_match(const h::Effect& e, const h::Action& a, const std::vector<h::Typed>& scope, const h::Formula& f, const h::Action& owner) const {
    if (e.kind == h::Effect::Add || e.kind == h::Effect::Delete) {
      if (!h::same_name(e.predicate.text, f.predicate.text) || e.args.size() != f.args.size()) return false;
      for (size_t i = 0; i < e.args.size(); ++i) {
        const std::string te = type_of(e.args[i], scope), tf = type_of(f.args[i], owner.parameters);
        if (!subtype_or_same(te, tf) && !subtype_or_same(tf, te)) return false;
      }
      return true;
    }
    std::vector<h::Typed> inner;  // a forall's variables join the scope
    if (!e.variables.empty()) {
      inner = scope;
      inner.insert(inner.end(), e.variables.begin(), e.variables.end());
    }
    for (const auto& c : e.children)
      if (effect_may_match(c, a, e.variables.empty() ? scope : inner, f, owner)) return true;
    return false;
  }

  // Deferred binding: a variable that no precondition conjunct mentions is only passed on to
  // subtasks. Enumerating its type in the method (the fallback of literal order) makes every
  // earlier subtask be searched again for each object. When the first subtask that takes it
  // is an abstract task that is not recursive, and every method of that task has at each of
  // its places a variable of the same type or a subtype (or a constant of such a type), the
  // variable is left unbound: that method's type checks of its task's arguments, which come
  // first in its precondition, bind it, to objects of the variable's type only. The set of
  // decompositions is unchanged; the binding is made where the variable is first used.
  std::set<std::string> deferrable(const std::vector<h::Typed>& params, const std::vector<h::TaskCall>& subtasks) const {
    std::set<std::string> out;
    if (!o_.deferred_binding) return out;
    for (const auto& p : params) {
      const std::string v = folded(p.name.text), type = folded(p.type.text);
      const h::TaskCall* first = nullptr;
      for (const auto& c : subtasks) {
        for (const auto& a : c.args)
          if (a.is_variable() && h::same_name(a.text, v)) first = &c;
        if (first != nullptr) break;
      }
      if (first == nullptr) continue;
      const std::string first_task = folded(first->name.text);
      if (actions_.count(first_task) != 0 || recursive_.count(first_task) != 0) continue;
      bool typed = true;
      const auto& methods = methods_of(first_task);
      for (const h::Method* m : methods)
        for (size_t i = 0; i < first->args.size() && i < m->task.args.size(); ++i)
          if (first->args[i].is_variable() && h::same_name(first->args[i].text, v) && !subtype_or_same(type_of(m->task.args[i], m->parameters), type))
            typed = false;
      const bool any = !methods.empty();
      if (any && typed) out.insert(v);
    }
    return out;
  }

  // Does a formula mention only static predicates (no action changes them) and equality?
  bool is_static(const h::Formula& f) const {
    if (f.kind == h::Formula::Kind::Atom && fluent_.count(folded(f.predicate.text)) != 0) return false;
    for (const auto& c : f.children)
      if (!is_static(c)) return false;
    return true;
  }

  // Compiles one HDDL method: its SHOP method, and its binding levels into binding_levels_.
  void method(const h::Method& m) {
    std::vector<Value> vars;
    Substitution s = parameters(m.parameters, vars);
    std::vector<Value> head{name(m.task.name)};
    std::set<std::string> bound;
    for (const auto& a : m.task.args) {
      head.push_back(term(a, s));
      if (a.is_variable()) bound.insert(folded(a.text));
    }
    std::vector<const h::Formula*> own;
    conjuncts(m.precondition, own);
    std::vector<std::pair<const h::Formula*, const Substitution*>> parts;
    for (const auto* f : own) parts.emplace_back(f, &s);
    // Pull-up: the first subtask's whole action precondition (it runs in the state the
    // method is chosen in) and the static conjuncts of every later action subtask (true now
    // exactly when true then), their parameters renamed to the subtask's arguments
    // (quantified variables get fresh names when compiled).
    std::deque<Substitution> pulled;
    std::vector<const h::Formula*> extra;
    if (o_.pull_up)
      for (size_t i = 0; i < m.subtasks.size(); ++i) {
        auto it = actions_.find(folded(m.subtasks[i].name.text));
        if (it == actions_.end()) continue;
        const h::Action& a = *it->second;
        Substitution& sub = pulled.emplace_back();
        for (size_t j = 0; j < a.parameters.size(); ++j) sub[folded(a.parameters[j].name.text)] = term(m.subtasks[i].args[j], s);
        extra.clear();
        conjuncts(a.precondition, extra);
        for (const auto* f : extra)
          if (i == 0 || is_static(*f)) parts.emplace_back(f, &sub);
      }
    // Invariant pull-up: an atom of the action a later subtask starts with, whose arguments
    // are the method's terms, when no action the earlier subtasks can reach may add or
    // delete an atom of its predicate with arguments of compatible types: it holds when
    // the method is chosen exactly when it holds as that action runs.
    if (o_.pull_up)
      for (size_t i = 0; i < m.subtasks.size(); ++i) {
        if (i == 0 && actions_.count(folded(m.subtasks[0].name.text)) != 0) continue;  // pulled up whole above
        Substitution& sub = pulled.emplace_back();
        const h::Action* a = starting_action(m.subtasks[i], s, sub, 0);
        if (a == nullptr) continue;
        std::set<const h::Action*> before;
        for (size_t k = 0; k < i; ++k) reachable_actions(folded(m.subtasks[k].name.text), before);
        extra.clear();
        conjuncts(a->precondition, extra);
        for (const auto* f : extra)
          if (f->kind == h::Formula::Kind::Atom && !is_static(*f) && all_mapped(*f, sub) && !may_change(*f, *a, before))
            parts.emplace_back(f, &sub);
      }
    std::vector<Segment> segments = precondition(m.parameters, s, bound, parts, deferrable(m.parameters, m.subtasks));
    double all = 1;
    for (const auto& seg : segments) all *= seg.answers;
    if (!o_.lazy_binding || all < kLazyAnswers) segments = {Segment{std::vector<Value>(1, conjunction(segments)), {}}};
    std::vector<Value> tasks = task_list(m.subtasks, s);
    const std::string task = folded(m.task.name.text);
    std::vector<Value> passed(head.begin() + 1, head.end());  // what the next binding level receives
    if (recursive_.count(task) != 0 && recurses(m)) {
      // Cycle avoidance: while this instance is decomposed by a method that can lead back to
      // it, the path holds (%ON-PATH-T args key), key the state's fingerprint when the method
      // was chosen; an instance whose mark with the current key is on the path is not
      // decomposed again by such a method.
      std::vector<Value> args(head.begin() + 1, head.end());
      const Value key = lisp::sym("?%KEY");
      args.push_back(key);
      auto& first = segments.front().conjuncts;
      const Value assign = list({lisp::sym("ASSIGN"), key, list({lisp::sym("%STATE-KEY")})});
      passed.push_back(key);
      first.insert(first.begin(), {assign, list({lisp::sym("NOT"), mark(task, args)})});
      std::vector<Value> enter{lisp::sym("!!%ENTER-" + ascii_upper(task))}, leave{lisp::sym("!!%LEAVE-" + ascii_upper(task))};
      enter.insert(enter.end(), args.begin(), args.end());
      leave.insert(leave.end(), args.begin(), args.end());
      tasks.insert(tasks.begin(), list(enter));
      // A tail call (only the last subtask leads back) leaves its mark until backtracking:
      // a !!%LEAVE after it would stay pending for the whole recursion, and the engine's
      // cost per step grows with the pending network (Towers: 32767 nested instances).
      if (!tail_recursive(m)) tasks.push_back(list(leave));
      if (o_.failure_memo && !tail_recursive(m)) {
        // Failure memo (left and middle recursion), beside the marks: (%VISIT method args
        // key progress) records the instance under this state for this method at this
        // point of the path and fails if it is recorded already; !!%DONE-T, after the
        // subtasks, erases the record. A record that is left belongs to an instance whose
        // decomposition by this method never completed there (or is still under way); the
        // table is not undone by backtracking, so the marks, which are, keep the cycle cut
        // exact when backtracking re-enters a completed instance. The progress counts the
        // path's actions (internal operators such as the marks' are not counted), so
        // nesting depth does not make the same instance a new record.
        const Value at = lisp::sym("?%AT");
        std::vector<Value> call{lisp::sym("CALL"), lisp::sym("%VISIT"), Value::fixnum(method_index_)};
        std::vector<Value> done{lisp::sym("!!%DONE-" + ascii_upper(task)), Value::fixnum(method_index_)};
        // Quoted: a CALL evaluates its arguments after substituting the bindings (SHOP3).
        for (const Value& a : args) call.push_back(list({lisp::sym("QUOTE"), a}));
        call.push_back(list({lisp::sym("QUOTE"), at}));
        done.insert(done.end(), args.begin(), args.end());
        done.push_back(at);
        first.insert(first.begin() + 2, {list({lisp::sym("ASSIGN"), at, list({lisp::sym("%PROGRESS")})}), list(call)});
        tasks.push_back(list(done));
        passed.push_back(at);
        memo_tasks_.insert(task);
      }
    }
    // Lazy binding: SHOP computes every answer of a method precondition before it tries the
    // first, so free variables bound by independent conjuncts multiply (Childsnack's
    // sandwich x bread x content x tray). Each further segment becomes the precondition of
    // an internal one-method task that receives the variables bound so far: the answers of
    // a level are computed only when the levels before it have been chosen.
    Value head_value = list(head);
    Value branch = name(m.name);
    for (size_t k = 0; k < segments.size(); ++k) {
      Value subtasks = list(tasks);
      if (k + 1 < segments.size()) {
        for (const auto& v : segments[k].binds) passed.push_back(s.at(v));
        std::vector<Value> next{lisp::sym(fmt::format("%BIND-{}-{}", method_index_, k + 1))};
        next.insert(next.end(), passed.begin(), passed.end());
        subtasks = list({list(next)});
        out_.hidden_tasks.insert(next[0].as_symbol());
      }
      Method level;
      level.head = head_value;
      level.loc = m.loc;
      std::vector<Value> pre{lisp::sym("AND")};
      pre.insert(pre.end(), segments[k].conjuncts.begin(), segments[k].conjuncts.end());
      level.branches.push_back(Branch{branch, list(pre), subtasks, m.loc});
      (k == 0 ? out_.domain.methods : binding_levels_).push_back(level);
      if (k + 1 < segments.size()) {
        head_value = lisp::car(subtasks);
        branch = lisp::car(head_value);
      }
    }
    ++method_index_;
  }

  void effect_predicates(const h::Effect& e) {
    if (e.kind == h::Effect::Add || e.kind == h::Effect::Delete) fluent_.insert(folded(e.predicate.text));
    for (const auto& c : e.children) effect_predicates(c);
  }

  // Tasks that can recur in their own decomposition (through any subtask position).
  void find_recursion() {
    for (const auto& t : d_.tasks) abstract_.insert(folded(t.name.text));
    for (const auto& m : d_.methods)
      for (const auto& c : m.subtasks)
        if (abstract_.count(folded(c.name.text)) != 0) calls_[folded(m.task.name.text)].insert(folded(c.name.text));
    for (const auto& t : abstract_)
      if (reaches(t, t, true)) recursive_.insert(t);
  }
  // Can one of the method's subtasks lead back to the method's task?
  bool recurses(const h::Method& m) const {
    for (const auto& c : m.subtasks)
      if (abstract_.count(folded(c.name.text)) != 0 && reaches(folded(c.name.text), folded(m.task.name.text))) return true;
    return false;
  }
  // Does only the method's last subtask lead back to its task?
  bool tail_recursive(const h::Method& m) const {
    const std::string task = folded(m.task.name.text);
    for (size_t i = 0; i < m.subtasks.size(); ++i) {
      const std::string sub = folded(m.subtasks[i].name.text);
      if (abstract_.count(sub) != 0 && reaches(sub, task) && i + 1 < m.subtasks.size()) return false;
    }
    return true;
  }
  // Is `to` reachable from `from` through subtasks (in at least one step when `strict`)?
  bool reaches(const std::string& from, const std::string& to, bool strict = false) const {
    std::set<std::string> seen;
    std::vector<std::string> todo;
    if (strict) {
      auto it = calls_.find(from);
      if (it != calls_.end()) todo.assign(it->second.begin(), it->second.end());
    } else {
      todo.push_back(from);
    }
    while (!todo.empty()) {
      std::string t = todo.back();
      todo.pop_back();
      if (t == to) return true;
      if (!seen.insert(t).second) continue;
      auto it = calls_.find(t);
      if (it != calls_.end()) todo.insert(todo.end(), it->second.begin(), it->second.end());
    }
    return false;
  }
  Value mark(const std::string& task, const std::vector<Value>& args) {
    std::vector<Value> items{lisp::sym("%ON-PATH-" + ascii_upper(task))};
    items.insert(items.end(), args.begin(), args.end());
    return list(items);
  }
  void path_operators(const h::Signature& t) {
    const std::string task = folded(t.name.text);
    std::vector<Value> vars;
    for (size_t i = 0; i <= t.parameters.size(); ++i) vars.push_back(lisp::sym(fmt::format("?A{}", i)));
    for (bool enter : {true, false}) {
      Operator op;
      std::vector<Value> head{lisp::sym((enter ? "!!%ENTER-" : "!!%LEAVE-") + ascii_upper(task))};
      head.insert(head.end(), vars.begin(), vars.end());
      op.head = list(head);
      (enter ? op.add_list : op.delete_list) = list({mark(task, vars)});
      op.cost = Value::fixnum(0);
      op.loc = t.loc;
      out_.domain.operators.push_back(op);
    }
  }
  // !!%DONE-T method args... key progress: erases the failure memo's record (state_key.hpp).
  void done_operator(const h::Signature& t) {
    std::vector<Value> head{lisp::sym("!!%DONE-" + ascii_upper(t.name.text))}, call{lisp::sym("CALL"), lisp::sym("%LEFT")};
    for (size_t i = 0; i < t.parameters.size() + 3; ++i) {
      head.push_back(lisp::sym(fmt::format("?A{}", i)));
      call.push_back(list({lisp::sym("QUOTE"), head.back()}));
    }
    Operator op;
    op.head = list(head);
    op.precondition = list({lisp::sym("AND"), list(call)});
    op.cost = Value::fixnum(0);
    op.loc = t.loc;
    out_.domain.operators.push_back(op);
  }
  void root() {
    std::vector<Value> vars;
    Substitution s = parameters(p_.htn_parameters, vars);
    out_.root_task = lisp::intern("%ROOT");
    out_.goal_action = lisp::intern("!!%GOAL");
    std::vector<Value> tasks = task_list(p_.htn, s);
    if (o_.settled_goals) settled_checks(s, tasks);
    Operator goal;
    goal.head = list({Value::symbol(out_.goal_action)});
    goal.precondition = p_.goal ? formula(*p_.goal, s) : NIL;
    goal.cost = Value::fixnum(0);
    goal.loc = p_.loc;
    out_.domain.operators.push_back(goal);
    tasks.push_back(goal.head);
    Method m;
    m.head = list({Value::symbol(out_.root_task)});
    m.loc = p_.loc;
    std::vector<std::pair<const h::Formula*, const Substitution*>> none;
    m.branches.push_back(Branch{lisp::sym("%ROOT-METHOD"), conjunction(precondition(p_.htn_parameters, s, {}, none, deferrable(p_.htn_parameters, p_.htn))), list(tasks), p_.loc});
    out_.domain.methods.push_back(m);
  }

  // Settled goal literals (settled_goals.hpp): before the k-th task of the initial network,
  // !!%SETTLED-k checks the goal literals that no task from there on can change.
  void settled_checks(const Substitution& s, std::vector<Value>& tasks) {
    const auto settled = settled_goal_literals(d_, p_);
    for (size_t k = settled.size(); k-- > 0;) {
      if (settled[k].empty()) continue;
      std::vector<Value> literals{lisp::sym("AND")};
      for (const h::Formula* f : settled[k]) literals.push_back(formula(*f, s));
      Operator check;
      check.head = list({lisp::sym(fmt::format("!!%SETTLED-{}", k))});
      check.precondition = list(literals);
      check.cost = Value::fixnum(0);
      check.loc = p_.loc;
      out_.domain.operators.push_back(check);
      tasks.insert(tasks.begin() + static_cast<std::ptrdiff_t>(k), check.head);
    }
  }

  void problem() {
    Problem& pr = out_.problem;
    pr.name = name(p_.name).as_symbol();
    pr.domain = out_.domain.name;
    pr.loc = p_.loc;
    Substitution none;
    for (const auto& f : p_.init) {
      pr.state.push_back(formula(f, none));
      pr.state_locs.push_back(f.loc);
    }
    // Types as static predicates: every object is in its type and all the type's ancestors.
    std::set<std::pair<uint64_t, uint64_t>> seen;  // (type predicate, object) symbols
    auto add_types = [&](const h::Typed& o) {
      std::string t = folded(o.type.text);
      const Value object = name(o.name);
      for (size_t guard = 0; guard <= parent_.size() + 1; ++guard) {
        const Value type = type_predicate(t);
        if (seen.emplace(type.bits(), object.bits()).second) {
          pr.state.push_back(list({type, object}));
          pr.state_locs.push_back(o.name.loc);
        }
        if (t == "object") break;
        auto it = parent_.find(t);
        t = it == parent_.end() ? "object" : it->second;
      }
    };
    for (const auto& c : d_.constants) add_types(c);
    for (const auto& o : p_.objects) add_types(o);
    pr.tasks = list({list({Value::symbol(out_.root_task)})});
    pr.tasks_loc = p_.loc;
  }

  const h::Domain& d_;
  const h::Problem& p_;
  const CompileOptions& o_;
  Compiled& out_;
  std::map<std::string, std::string> parent_;
  std::unordered_map<std::string, Value> names_;
  std::unordered_map<std::string, Value> type_predicates_;  // type as written -> %TYPE  // spelling (with its prefix) -> symbol, see name()
  std::map<std::string, const h::Action*> actions_;
  std::map<std::string, std::vector<const h::Method*>> methods_of_;  // task -> its methods, in declaration order
  std::map<std::string, std::string> object_type_;  // constant or object -> its declared type (a constant's first)
  uint32_t fresh_ = 0;
  std::set<std::string> fluent_;    // predicates some action changes
  std::set<std::string> abstract_;  // the abstract tasks
  std::map<std::string, std::set<std::string>> calls_;  // task -> abstract subtasks of its methods
  std::set<std::string> recursive_;
  std::set<std::string> memo_tasks_;  // recursive tasks with a failure-memo method (!!%DONE-T)
  struct InitStats {
    size_t count = 0;
    std::vector<std::set<std::string>> distinct;  // per argument place
  };
  std::map<std::string, InitStats> init_stats_;  // per predicate, over the problem's :init
  std::map<std::string, size_t> type_size_;      // objects and constants of each type (subtypes included)
  std::vector<Method> binding_levels_;  // the internal tasks' methods (lazy binding)
  uint32_t method_index_ = 0;
};

}  // namespace

Compiled compile(const parsers::hddl::Domain& domain, const parsers::hddl::Problem& problem, const CompileOptions& options) {
  Compiled out;
  Compiler(domain, problem, options, out).run();
  return out;
}

}  // namespace sc::shop::hddl
