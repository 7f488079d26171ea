#include "shop/hddl/compile.hpp"

#include <fmt/format.h>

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
    for (const auto& a : d_.actions) actions_[folded(a.name.text)] = &a;
    if (o_.cycle_avoidance) find_left_recursion();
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
      if (left_recursive_.count(folded(t.name.text)) != 0) visit_operators(t);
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
    if (!left_recursive_.empty()) op.effect = list({lisp::sym("AND"), op.effect, clear_marks()});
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

  // A method precondition: the task's argument types first (they are bound by the task), then
  // the positive atoms in the order written, each followed by the types of the variables it
  // binds, then the types of the variables still unbound (which enumerates their objects),
  // then everything else (negations, =, or, quantifiers), whose variables are all bound by then.
  Value precondition(const std::vector<h::Typed>& params, const Substitution& s, const std::set<std::string>& bound_by_head,
                     const std::vector<std::pair<const h::Formula*, const Substitution*>>& parts) {
    std::vector<Value> out{lisp::sym("AND")};
    std::set<std::string> bound = bound_by_head;
    std::map<std::string, const h::Name*> type_of;
    for (const auto& p : params) type_of[folded(p.name.text)] = &p.type;
    auto type_checks = [&](const std::set<std::string>& vars) {
      for (const auto& p : params)
        if (vars.count(folded(p.name.text)) != 0) out.push_back(type_atom(p.type, s.at(folded(p.name.text))));
    };
    type_checks(bound_by_head);
    std::vector<std::pair<const h::Formula*, const Substitution*>> rest;
    for (const auto& [f, sub] : parts) {
      if (f->kind != h::Formula::Kind::Atom) {
        rest.emplace_back(f, sub);
        continue;
      }
      out.push_back(formula(*f, *sub));
      std::set<std::string> fresh;
      // Only method variables count: a pulled-up atom's terms are already method terms.
      for (const auto& a : f->args) {
        if (!a.is_variable()) continue;
        Value t = sub->at(folded(a.text));
        for (const auto& p : params)
          if (s.at(folded(p.name.text)) == t && bound.insert(folded(p.name.text)).second) fresh.insert(folded(p.name.text));
      }
      type_checks(fresh);
    }
    std::set<std::string> unbound;
    for (const auto& p : params)
      if (bound.count(folded(p.name.text)) == 0) unbound.insert(folded(p.name.text));
    type_checks(unbound);
    for (const auto& [f, sub] : rest) out.push_back(formula(*f, *sub));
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
    // Pull-up: the first subtask's action precondition, its parameters renamed to the
    // subtask's arguments (quantified variables get fresh names when compiled).
    Substitution pulled;
    std::vector<const h::Formula*> extra;
    if (o_.pull_up && !m.subtasks.empty()) {
      auto it = actions_.find(folded(m.subtasks[0].name.text));
      if (it != actions_.end()) {
        const h::Action& a = *it->second;
        for (size_t i = 0; i < a.parameters.size(); ++i) pulled[folded(a.parameters[i].name.text)] = term(m.subtasks[0].args[i], s);
        conjuncts(a.precondition, extra);
        for (const auto* f : extra) parts.emplace_back(f, &pulled);
      }
    }
    Value pre = precondition(m.parameters, s, bound, parts);
    std::vector<Value> tasks = task_list(m.subtasks, s);
    const std::string task = folded(m.task.name.text);
    if (left_recursive_.count(task) != 0) {
      // Cycle avoidance: this task instance is not decomposed again while it is being
      // decomposed and no action has run since; a method that recurses through its first
      // subtask marks the instance for the time of that subtask.
      std::vector<Value> args(head.begin() + 1, head.end());
      pre = list({lisp::sym("AND"), list({lisp::sym("NOT"), mark(task, args)}), pre});
      if (!m.subtasks.empty() && reaches(folded(m.subtasks[0].name.text), task)) {
        std::vector<Value> visit{lisp::sym("!!%VISIT-" + ascii_upper(task))}, unvisit{lisp::sym("!!%UNVISIT-" + ascii_upper(task))};
        visit.insert(visit.end(), args.begin(), args.end());
        unvisit.insert(unvisit.end(), args.begin(), args.end());
        tasks.insert(tasks.begin(), list(visit));
        tasks.insert(tasks.begin() + 2, list(unvisit));
      }
    }
    Method out;
    out.head = list(head);
    out.loc = m.loc;
    out.branches.push_back(Branch{name(m.name), pre, list(tasks), m.loc});
    return out;
  }

  // Tasks that can recur as the first subtask of their own decomposition (left recursion):
  // their instance recurs in an unchanged state, where plain depth-first search loops.
  void find_left_recursion() {
    std::set<std::string> abstract;
    for (const auto& t : d_.tasks) abstract.insert(folded(t.name.text));
    for (const auto& m : d_.methods)
      if (!m.subtasks.empty() && abstract.count(folded(m.subtasks[0].name.text)) != 0)
        first_[folded(m.task.name.text)].insert(folded(m.subtasks[0].name.text));
    for (const auto& t : abstract)
      if (reaches(t, t, true)) left_recursive_.insert(t);
  }
  // Is `to` reachable from `from` through first subtasks (in at least one step when `strict`)?
  bool reaches(const std::string& from, const std::string& to, bool strict = false) const {
    std::set<std::string> seen;
    std::vector<std::string> todo;
    if (strict) {
      auto it = first_.find(from);
      if (it != first_.end()) todo.assign(it->second.begin(), it->second.end());
    } else {
      todo.push_back(from);
    }
    while (!todo.empty()) {
      std::string t = todo.back();
      todo.pop_back();
      if (t == to) return true;
      if (!seen.insert(t).second) continue;
      auto it = first_.find(t);
      if (it != first_.end()) todo.insert(todo.end(), it->second.begin(), it->second.end());
    }
    return false;
  }
  Value mark(const std::string& task, const std::vector<Value>& args) {
    std::vector<Value> items{lisp::sym("%VISITING-" + ascii_upper(task))};
    items.insert(items.end(), args.begin(), args.end());
    return list(items);
  }
  void visit_operators(const h::Signature& t) {
    const std::string task = folded(t.name.text);
    std::vector<Value> vars;
    for (size_t i = 0; i < t.parameters.size(); ++i) vars.push_back(lisp::sym(fmt::format("?A{}", i)));
    for (bool visit : {true, false}) {
      Operator op;
      std::vector<Value> head{lisp::sym((visit ? "!!%VISIT-" : "!!%UNVISIT-") + ascii_upper(task))};
      head.insert(head.end(), vars.begin(), vars.end());
      op.head = list(head);
      (visit ? op.add_list : op.delete_list) = list({mark(task, vars)});
      op.cost = Value::fixnum(0);
      op.loc = t.loc;
      out_.domain.operators.push_back(op);
    }
  }
  // The effect every action adds: no instance stays marked once the state changes.
  Value clear_marks() {
    std::vector<Value> items{lisp::sym("AND")};
    for (const auto& t : d_.tasks) {
      const std::string task = folded(t.name.text);
      if (left_recursive_.count(task) == 0) continue;
      std::vector<Value> vars;
      for (size_t i = 0; i < t.parameters.size(); ++i) vars.push_back(lisp::sym(fmt::format("?M.{}", ++fresh_)));
      Value atom = mark(task, vars);
      items.push_back(list({lisp::sym("FORALL"), list(vars), list({lisp::sym("AND"), atom}), list({lisp::sym("NOT"), atom})}));
    }
    return list(items);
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
  std::map<std::string, std::set<std::string>> first_;  // task -> abstract first subtasks of its methods
  std::set<std::string> left_recursive_;
};

}  // namespace

Compiled compile(const parsers::hddl::Domain& domain, const parsers::hddl::Problem& problem, const CompileOptions& options) {
  Compiled out;
  Compiler(domain, problem, options, out).run();
  return out;
}

}  // namespace sc::shop::hddl
