#include "shop/hddl/compile.hpp"

#include <fmt/format.h>

#include <deque>
#include <map>
#include <set>

#include "parsers/hddl/reader.hpp"
#include "support/ascii.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::hddl {
namespace {

namespace h = parsers::hddl;
using lisp::NIL;
using parsers::hddl::folded;

Value list(const std::vector<Value>& items) { return lisp::list_from(items); }

// Variables in scope: HDDL name (lower case) -> the SHOP term standing for it.
using Substitution = std::map<std::string, Value>;

class Compiler {
 public:
  Compiler(const h::Domain& d, const h::Problem& p, const CompileOptions& o, Compiled& out) : d_(d), p_(p), o_(o), out_(out) {}

  void run() {
    for (const auto& t : d_.types) parent_[folded(t.name.text)] = folded(t.parent.text);
    for (const auto& a : d_.actions) {
      actions_[folded(a.name.text)] = &a;
      effect_predicates(a.effect);
    }
    for (const auto& p : d_.predicates)
      if (fluent_.count(folded(p.name.text)) != 0) out_.fluents.push_back(name(p.name).as_symbol());
    if (o_.cycle_avoidance) find_recursion();
    // Constants and objects are spelled as declared (the goal and :init may write them otherwise).
    for (const auto& c : d_.constants) name(c.name);
    for (const auto& o : p_.objects) name(o.name);
    Domain& dom = out_.domain;
    dom.name = name(d_.name).as_symbol();
    dom.loc = d_.loc;
    // PDDL equality, as SHOP3 gives PDDL domains: (:- (= ?x ?x) nil).
    const Value x = lisp::sym("?X");
    dom.axioms.push_back(Axiom{list({lisp::sym("="), x, x}), {Branch{lisp::sym("%SAME"), NIL, NIL, d_.loc}}, d_.loc});
    for (const auto& a : d_.actions) dom.operators.push_back(action(a));
    for (const auto& m : d_.methods) dom.methods.push_back(method(m));
    for (const auto& t : d_.tasks)
      if (recursive_.count(folded(t.name.text)) != 0) path_operators(t);
    root();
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
    Value v = lisp::sym(prefix + ascii_upper(n.text));
    out_.spelling.emplace(v.as_symbol(), n.text);
    return v;
  }
  Value type_predicate(const std::string& type) { return lisp::sym("%" + ascii_upper(type)); }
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

  // The method variables (HDDL names) that a formula's free variables stand for under `sub`
  // (a pulled-up formula's terms are method terms; quantified variables are not free).
  void free_method_vars(const h::Formula& f, const Substitution& sub, const std::map<uint64_t, std::string>& var_of,
                        std::set<std::string> shadowed, std::set<std::string>& out) const {
    for (const auto& a : f.args) {
      if (!a.is_variable() || shadowed.count(folded(a.text)) != 0) continue;
      auto it = var_of.find(sub.at(folded(a.text)).bits());
      if (it != var_of.end()) out.insert(it->second);
    }
    for (const auto& v : f.variables) shadowed.insert(folded(v.name.text));
    for (const auto& c : f.children) free_method_vars(c, sub, var_of, shadowed, out);
  }

  // A method precondition ordered for depth-first search (docs/hddl.md, "literal order"):
  // the task's argument types first (the task binds them); then, repeatedly, the positive
  // atom with the fewest unbound variables (the first written among equals), each followed
  // by the types of the variables it binds; then the types of the variables still unbound
  // (which enumerates their objects). Every other conjunct (not, =, or, imply, quantifiers)
  // comes as soon as all its variables are bound, so it filters early and means what HDDL
  // means (a SHOP `not` over unbound variables would not).
  Value precondition(const std::vector<h::Typed>& params, const Substitution& s, const std::set<std::string>& bound_by_head,
                     const std::vector<std::pair<const h::Formula*, const Substitution*>>& parts) {
    std::vector<Value> out{lisp::sym("AND")};
    std::set<std::string> bound = bound_by_head;
    std::map<uint64_t, std::string> var_of;
    for (const auto& p : params) var_of[s.at(folded(p.name.text)).bits()] = folded(p.name.text);
    auto type_checks = [&](const std::set<std::string>& vars) {
      for (const auto& p : params)
        if (vars.count(folded(p.name.text)) != 0) out.push_back(type_atom(p.type, s.at(folded(p.name.text))));
    };
    struct Part {
      const h::Formula* f;
      const Substitution* sub;
      std::set<std::string> vars;
      bool done = false;
    };
    std::vector<Part> atoms, rest;
    for (const auto& [f, sub] : parts) {
      Part part{f, sub, {}};
      free_method_vars(*f, *sub, var_of, {}, part.vars);
      (f->kind == h::Formula::Kind::Atom ? atoms : rest).push_back(std::move(part));
    }
    auto unbound_count = [&](const Part& p) {
      size_t n = 0;
      for (const auto& v : p.vars) n += bound.count(v) == 0 ? 1 : 0;
      return n;
    };
    auto ready_rest = [&] {
      if (!o_.literal_order) return;
      for (auto& r : rest)
        if (!r.done && unbound_count(r) == 0) {
          out.push_back(formula(*r.f, *r.sub));
          r.done = true;
        }
    };
    auto bind = [&](const std::set<std::string>& vars) {
      std::set<std::string> fresh;
      for (const auto& v : vars)
        if (bound.insert(v).second) fresh.insert(v);
      type_checks(fresh);
      ready_rest();
    };
    type_checks(bound_by_head);
    ready_rest();
    for (size_t emitted = 0; emitted < atoms.size(); ++emitted) {
      Part* best = nullptr;
      for (auto& a : atoms)
        if (!a.done && (best == nullptr || (o_.literal_order && unbound_count(a) < unbound_count(*best)))) best = &a;
      out.push_back(formula(*best->f, *best->sub));
      best->done = true;
      bind(best->vars);
    }
    for (const auto& p : params)
      if (bound.count(folded(p.name.text)) == 0) bind({folded(p.name.text)});
    for (auto& r : rest)
      if (!r.done) out.push_back(formula(*r.f, *r.sub));
    return list(out);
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

  // Does a formula mention only static predicates (no action changes them) and equality?
  bool is_static(const h::Formula& f) const {
    if (f.kind == h::Formula::Kind::Atom && fluent_.count(folded(f.predicate.text)) != 0) return false;
    for (const auto& c : f.children)
      if (!is_static(c)) return false;
    return true;
  }

  Method method(const h::Method& m) {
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
    Value pre = precondition(m.parameters, s, bound, parts);
    std::vector<Value> tasks = task_list(m.subtasks, s);
    const std::string task = folded(m.task.name.text);
    if (recursive_.count(task) != 0 && recurses(m)) {
      // Cycle avoidance: while this instance is decomposed by a method that can lead back to
      // it, the path holds (%ON-PATH-T args key), key the state's fingerprint when the method
      // was chosen; an instance whose mark with the current key is on the path is not
      // decomposed again by such a method.
      std::vector<Value> args(head.begin() + 1, head.end());
      const Value key = lisp::sym("?%KEY");
      args.push_back(key);
      pre = list({lisp::sym("AND"), list({lisp::sym("ASSIGN"), key, list({lisp::sym("%STATE-KEY")})}),
                  list({lisp::sym("NOT"), mark(task, args)}), pre});
      std::vector<Value> enter{lisp::sym("!!%ENTER-" + ascii_upper(task))}, leave{lisp::sym("!!%LEAVE-" + ascii_upper(task))};
      enter.insert(enter.end(), args.begin(), args.end());
      leave.insert(leave.end(), args.begin(), args.end());
      tasks.insert(tasks.begin(), list(enter));
      tasks.push_back(list(leave));
    }
    Method out;
    out.head = list(head);
    out.loc = m.loc;
    out.branches.push_back(Branch{name(m.name), pre, list(tasks), m.loc});
    return out;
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
  void root() {
    std::vector<Value> vars;
    Substitution s = parameters(p_.htn_parameters, vars);
    out_.root_task = lisp::intern("%ROOT");
    out_.goal_action = lisp::intern("!!%GOAL");
    std::vector<Value> tasks = task_list(p_.htn, s);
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
    m.branches.push_back(Branch{lisp::sym("%ROOT-METHOD"), precondition(p_.htn_parameters, s, {}, none), list(tasks), p_.loc});
    out_.domain.methods.push_back(m);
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
    std::set<std::pair<std::string, std::string>> seen;
    auto add_types = [&](const h::Typed& o) {
      std::string t = folded(o.type.text);
      for (size_t guard = 0; guard <= parent_.size() + 1; ++guard) {
        if (seen.emplace(t, folded(o.name.text)).second) {
          pr.state.push_back(list({type_predicate(t), name(o.name)}));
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
  std::map<std::string, const h::Action*> actions_;
  uint32_t fresh_ = 0;
  std::set<std::string> fluent_;    // predicates some action changes
  std::set<std::string> abstract_;  // the abstract tasks
  std::map<std::string, std::set<std::string>> calls_;  // task -> abstract subtasks of its methods
  std::set<std::string> recursive_;
};

}  // namespace

Compiled compile(const parsers::hddl::Domain& domain, const parsers::hddl::Problem& problem, const CompileOptions& options) {
  Compiled out;
  Compiler(domain, problem, options, out).run();
  return out;
}

}  // namespace sc::shop::hddl
