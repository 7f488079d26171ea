#include "parsers/hddl/reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "parsers/hddl/sexpr.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers::hddl {
namespace {

[[noreturn]] void fail(SourceLoc loc, const std::string& message) { throw Error(message, loc); }

// Declared names, kept as written and looked up case-insensitively without folding a copy.
struct FoldedHash {
  using is_transparent = void;
  size_t operator()(std::string_view s) const {
    uint64_t h = 1469598103934665603ull;  // FNV-1a over the lower-case bytes
    for (const char c : s) h = (h ^ static_cast<unsigned char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c)) * 1099511628211ull;
    return static_cast<size_t>(h);
  }
};
struct FoldedEqual {
  using is_transparent = void;
  bool operator()(std::string_view a, std::string_view b) const { return same_name(a, b); }
};
using NameSet = std::unordered_set<std::string, FoldedHash, FoldedEqual>;
using NameArity = std::unordered_map<std::string, size_t, FoldedHash, FoldedEqual>;

bool is_keyword(const Sexpr& s, const char* k) { return s.is_atom() && same_name(s.atom, k); }

const Sexpr& expect_list(const Sexpr& s, const std::string& what) {
  if (!s.is_list) fail(s.loc, fmt::format("expected {} but found {}", what, describe(s)));
  return s;
}

Name expect_name(const Sexpr& s, const std::string& what) {
  if (!s.is_atom() || s.atom[0] == ':' || s.atom[0] == '?')
    fail(s.loc, fmt::format("expected {} but found {}", what, describe(s)));
  return {std::string(s.atom), s.loc};
}

Name expect_term(const Sexpr& s, const std::string& what) {
  if (!s.is_atom() || s.atom[0] == ':') fail(s.loc, fmt::format("expected {} but found {}", what, describe(s)));
  return {std::string(s.atom), s.loc};
}

// The value after a keyword: items[i] is the keyword; fails when nothing follows.
const Sexpr& value_after(const Sexpr& list, size_t i) {
  if (i + 1 >= list.items.size())
    fail(list.items[i].loc, fmt::format("expected a value after {} but found the end of the list", list.items[i].atom));
  return list.items[i + 1];
}

// Names with optional "- type" groups: a b - t1 c - t2 d (d is an object).
std::vector<Typed> typed_list(const Sexpr& list, size_t start, bool variables, const std::string& what) {
  std::vector<Typed> out;
  size_t untyped_from = 0;
  for (size_t i = start; i < list.items.size(); ++i) {
    const Sexpr& s = list.items[i];
    if (s.is_atom() && s.atom == "-") {
      if (i + 1 >= list.items.size()) fail(s.loc, "expected a type after '-' but found the end of the list");
      const Sexpr& t = list.items[i + 1];
      if (t.is_list && !t.items.empty() && is_keyword(t.items[0], "either"))
        fail(t.loc, "(either ...) types are not supported: expected one type name");
      Name type = expect_name(t, "a type name after '-'");
      if (untyped_from == out.size()) fail(s.loc, fmt::format("expected {} before '- {}'", what, type.text));
      for (size_t k = untyped_from; k < out.size(); ++k) out[k].type = type;
      untyped_from = out.size();
      ++i;
      continue;
    }
    Name n = variables ? expect_term(s, what) : expect_name(s, what);
    if (variables && !n.is_variable()) fail(s.loc, fmt::format("expected {} but found '{}'", what, s.atom));
    out.push_back({n, {"object", n.loc}});
  }
  return out;
}

class Reader {
 public:
  explicit Reader(Domain& d) : d_(d) {}
  // For the problem reader: the finished domain's names (the domain is read, not copied).
  void index_domain(const Domain& d) {
    domain_ = &d;
    for (const auto& t : d.types) {
      types_.insert(t.name.text);
      types_.insert(t.parent.text);
    }
    types_.insert("object");
    for (const auto& c : d.constants) constants_.insert(c.name.text);
    for (const auto& p : d.predicates) predicates_[p.name.text] = p.parameters.size();
    for (const auto& t : d.tasks) tasks_[t.name.text] = t.parameters.size();
    for (const auto& a : d.actions) tasks_[a.name.text] = a.parameters.size();
  }

  void read_domain(const Sexpr& top) {
    const Sexpr& def = define_header(top, "domain", d_.name);
    d_.loc = def.loc;
    types_.insert("object");
    // Tasks and actions may be used before they are declared: methods are checked after.
    for (size_t i = 2; i < def.items.size(); ++i) {
      const Sexpr& sec = expect_list(def.items[i], "a domain section such as (:types ...) or (:method ...)");
      if (sec.items.empty() || !sec.items[0].is_atom())
        fail(sec.loc, fmt::format("expected a domain section keyword but found {}", sec.items.empty() ? "'()'" : describe(sec.items[0])));
      const std::string key = folded(sec.items[0].atom);
      if (key == ":requirements") {
        for (size_t k = 1; k < sec.items.size(); ++k) {
          const Sexpr& r = sec.items[k];
          if (!r.is_atom() || r.atom[0] != ':') fail(r.loc, fmt::format("expected a requirement keyword but found {}", describe(r)));
          d_.requirements.push_back({std::string(r.atom), r.loc});
        }
      } else if (key == ":types") {
        for (auto& t : typed_list(sec, 1, false, "a type name")) {
          types_.insert(t.name.text);
          types_.insert(t.type.text);
          d_.types.push_back({t.name, t.type});
        }
      } else if (key == ":constants") {
        for (auto& c : typed_list(sec, 1, false, "a constant name")) {
          constants_.insert(c.name.text);
          d_.constants.push_back(c);
        }
      } else if (key == ":predicates") {
        for (size_t k = 1; k < sec.items.size(); ++k) {
          Signature s = signature(expect_list(sec.items[k], "a predicate declaration (name ?v - type ...)"), "a predicate name");
          predicates_[s.name.text] = s.parameters.size();
          d_.predicates.push_back(std::move(s));
        }
      } else if (key == ":task") {
        Signature s;
        s.loc = sec.loc;
        if (sec.items.size() < 2) fail(sec.loc, "expected a task name after :task");
        s.name = expect_name(sec.items[1], "a task name");
        for (size_t k = 2; k < sec.items.size(); k += 2) {
          if (!is_keyword(sec.items[k], ":parameters"))
            fail(sec.items[k].loc, fmt::format("expected :parameters but found {}", describe(sec.items[k])));
          s.parameters = typed_list(expect_list(value_after(sec, k), "a parameter list (?v - type ...)"), 0, true, "a variable");
        }
        tasks_[s.name.text] = s.parameters.size();
        d_.tasks.push_back(std::move(s));
      } else if (key == ":action") {
        actions_.push_back(&sec);
        Action a;
        a.loc = sec.loc;
        if (sec.items.size() < 2) fail(sec.loc, "expected an action name after :action");
        a.name = expect_name(sec.items[1], "an action name");
        tasks_[a.name.text] = 0;  // arity filled in below
        d_.actions.push_back(std::move(a));
      } else if (key == ":method") {
        methods_.push_back(&sec);
      } else {
        fail(sec.items[0].loc, fmt::format("expected :requirements, :types, :constants, :predicates, :task, :method or :action but found '{}'",
                                           sec.items[0].atom));
      }
    }
    for (size_t k = 0; k < actions_.size(); ++k) read_action(*actions_[k], d_.actions[k]);
    for (const Sexpr* m : methods_) d_.methods.push_back(read_method(*m));
  }

  void read_problem(const Sexpr& top, Problem& p) {
    const Sexpr& def = define_header(top, "problem", p.name);
    p.loc = def.loc;
    for (size_t i = 2; i < def.items.size(); ++i) {
      const Sexpr& sec = expect_list(def.items[i], "a problem section such as (:objects ...) or (:init ...)");
      if (sec.items.empty() || !sec.items[0].is_atom())
        fail(sec.loc, fmt::format("expected a problem section keyword but found {}", sec.items.empty() ? "'()'" : describe(sec.items[0])));
      const std::string key = folded(sec.items[0].atom);
      if (key == ":domain") {
        if (sec.items.size() != 2) fail(sec.loc, "expected (:domain NAME)");
        p.domain = expect_name(sec.items[1], "the domain name");
        if (!same_name(p.domain.text, domain_->name.text))
          fail(p.domain.loc, fmt::format("expected the domain '{}' (read from the domain file) but found '{}'", domain_->name.text, p.domain.text));
      } else if (key == ":requirements") {
        continue;
      } else if (key == ":objects") {
        for (auto& o : typed_list(sec, 1, false, "an object name")) {
          check_type(o.type);
          constants_.insert(o.name.text);
          p.objects.push_back(o);
        }
      } else if (key == ":htn") {
        if (p.has_htn) fail(sec.loc, "expected one :htn section but found a second");
        p.has_htn = true;
        read_htn(sec, p);
      } else if (key == ":init") {
        Scope none;
        for (size_t k = 1; k < sec.items.size(); ++k) {
          Formula f = formula(sec.items[k], none);
          if (f.kind != Formula::Kind::Atom) fail(f.loc, "expected a ground atom (predicate object ...) in :init");
          p.init.push_back(std::move(f));
        }
      } else if (key == ":goal") {
        if (sec.items.size() != 2) fail(sec.loc, "expected (:goal FORMULA)");
        Scope none;
        p.goal = formula(sec.items[1], none);
      } else {
        fail(sec.items[0].loc, fmt::format("expected :domain, :objects, :htn, :init or :goal but found '{}'", sec.items[0].atom));
      }
    }
    if (!p.has_htn) fail(def.loc, "expected an (:htn ...) section: HDDL problems give their initial task network");
  }

 private:
  // Variables in scope, as written (a dozen at most: a linear case-insensitive search).
  struct Scope {
    std::vector<std::string> names;
    void insert(const std::string& v) { names.push_back(v); }
    [[nodiscard]] size_t count(std::string_view v) const {
      return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return same_name(n, v); }) ? 1 : 0;
    }
  };

  const Sexpr& define_header(const Sexpr& top, const char* what, Name& name) {
    if (!top.is_list || top.items.empty() || !is_keyword(top.items[0], "define"))
      fail(top.loc, fmt::format("expected (define ({} NAME) ...) but found {}", what, describe(top)));
    if (top.items.size() < 2) fail(top.loc, fmt::format("expected ({} NAME) after define", what));
    const Sexpr& head = top.items[1];
    if (!head.is_list || head.items.size() != 2 || !is_keyword(head.items[0], what))
      fail(head.loc, fmt::format("expected ({} NAME) but found {}", what, describe(head)));
    name = expect_name(head.items[1], fmt::format("the {} name", what));
    return top;
  }

  void check_type(const Name& t) {
    if (types_.count(t.text) == 0) fail(t.loc, fmt::format("expected a declared type but found '{}'", t.text));
  }

  Signature signature(const Sexpr& list, const std::string& what) {
    Signature s;
    s.loc = list.loc;
    if (list.items.empty()) fail(list.loc, fmt::format("expected {} but found '()'", what));
    s.name = expect_name(list.items[0], what);
    s.parameters = typed_list(list, 1, true, "a variable");
    for (const auto& p : s.parameters) check_type(p.type);
    return s;
  }

  std::vector<Typed> parameters(const Sexpr& s, Scope& scope) {
    auto out = typed_list(expect_list(s, "a parameter list (?v - type ...)"), 0, true, "a variable");
    for (const auto& v : out) {
      check_type(v.type);
      scope.insert(v.name.text);
    }
    return out;
  }

  void check_term(const Name& t, const Scope& scope) {
    if (t.is_variable()) {
      if (scope.count(t.text) == 0) fail(t.loc, fmt::format("expected a declared variable but found '{}'", t.text));
    } else if (constants_.count(t.text) == 0) {
      fail(t.loc, fmt::format("expected a variable, a constant or an object but found the undeclared name '{}'", t.text));
    }
  }

  std::vector<Name> terms(const Sexpr& list, size_t from, const Scope& scope) {
    std::vector<Name> out;
    for (size_t k = from; k < list.items.size(); ++k) {
      out.push_back(expect_term(list.items[k], "a variable or a constant"));
      check_term(out.back(), scope);
    }
    return out;
  }

  Formula atom(const Sexpr& s, const Scope& scope) {
    Formula f;
    f.kind = Formula::Kind::Atom;
    f.loc = s.loc;
    f.predicate = expect_name(s.items[0], "a predicate or a connective (and, or, not, imply, forall, exists, =)");
    auto it = predicates_.find(f.predicate.text);
    if (it == predicates_.end()) fail(f.predicate.loc, fmt::format("expected a declared predicate but found '{}'", f.predicate.text));
    f.args = terms(s, 1, scope);
    if (f.args.size() != it->second)
      fail(s.loc, fmt::format("expected {} arguments for predicate '{}' but found {}", it->second, f.predicate.text, f.args.size()));
    return f;
  }

  Formula formula(const Sexpr& s, const Scope& scope) {
    Formula f;
    f.loc = s.loc;
    if (!s.is_list) fail(s.loc, fmt::format("expected a formula in parentheses but found {}", describe(s)));
    if (s.items.empty()) return f;  // () is true
    const Sexpr& head = s.items[0];
    if (!head.is_atom()) fail(head.loc, fmt::format("expected a predicate or a connective but found {}", describe(head)));
    const std::string h = folded(head.atom);
    auto arity = [&](size_t n) {
      if (s.items.size() != n + 1) fail(s.loc, fmt::format("expected ({} ...) with {} argument{} but found {}", h, n, n == 1 ? "" : "s", s.items.size() - 1));
    };
    if (h == "and" || h == "or") {
      f.kind = h == "and" ? Formula::Kind::And : Formula::Kind::Or;
      for (size_t k = 1; k < s.items.size(); ++k) f.children.push_back(formula(s.items[k], scope));
    } else if (h == "not") {
      arity(1);
      f.kind = Formula::Kind::Not;
      f.children.push_back(formula(s.items[1], scope));
    } else if (h == "imply") {
      arity(2);
      f.kind = Formula::Kind::Imply;
      f.children.push_back(formula(s.items[1], scope));
      f.children.push_back(formula(s.items[2], scope));
    } else if (h == "forall" || h == "exists") {
      arity(2);
      f.kind = h == "forall" ? Formula::Kind::Forall : Formula::Kind::Exists;
      Scope inner = scope;
      f.variables = parameters(s.items[1], inner);
      f.children.push_back(formula(s.items[2], inner));
    } else if (h == "=") {
      arity(2);
      f.kind = Formula::Kind::Equal;
      f.args = terms(s, 1, scope);
    } else {
      return atom(s, scope);
    }
    return f;
  }

  Effect effect(const Sexpr& s, const Scope& scope) {
    Effect e;
    e.loc = s.loc;
    if (!s.is_list) fail(s.loc, fmt::format("expected an effect in parentheses but found {}", describe(s)));
    if (s.items.empty()) return e;  // () is no effect
    const std::string h = s.items[0].is_atom() ? folded(s.items[0].atom) : "";
    if (h == "and") {
      for (size_t k = 1; k < s.items.size(); ++k) e.children.push_back(effect(s.items[k], scope));
    } else if (h == "not") {
      if (s.items.size() != 2 || !s.items[1].is_list || s.items[1].items.empty())
        fail(s.loc, "expected (not (predicate ...)) as a delete effect");
      Formula a = atom(s.items[1], scope);
      e.kind = Effect::Delete;
      e.predicate = a.predicate;
      e.args = a.args;
    } else if (h == "forall") {
      if (s.items.size() != 3) fail(s.loc, "expected (forall (?v - type ...) effect)");
      e.kind = Effect::Forall;
      Scope inner = scope;
      e.variables = parameters(s.items[1], inner);
      e.children.push_back(effect(s.items[2], inner));
    } else if (h == "when") {
      if (s.items.size() != 3) fail(s.loc, "expected (when condition effect)");
      e.kind = Effect::When;
      e.condition = formula(s.items[1], scope);
      e.children.push_back(effect(s.items[2], scope));
    } else if (h == "increase" || h == "decrease" || h == "assign") {
      fail(s.loc, fmt::format("numeric effects ({} ...) are not supported: expected an atom, not, and, forall or when", h));
    } else {
      Formula a = atom(s, scope);
      e.kind = Effect::Add;
      e.predicate = a.predicate;
      e.args = a.args;
    }
    return e;
  }

  TaskCall task_call(const Sexpr& s, const Scope& scope, bool with_id) {
    TaskCall t;
    t.loc = s.loc;
    const Sexpr* call = &s;
    if (with_id && s.is_list && s.items.size() == 2 && s.items[0].is_atom() && s.items[1].is_list) {
      t.id = expect_name(s.items[0], "a subtask id");
      call = &s.items[1];
    }
    if (!call->is_list || call->items.empty())
      fail(call->loc, fmt::format("expected a task (name args...) but found {}", describe(*call)));
    t.name = expect_name(call->items[0], "a task name");
    auto it = tasks_.find(t.name.text);
    if (it == tasks_.end()) fail(t.name.loc, fmt::format("expected a declared task or action but found '{}'", t.name.text));
    t.args = terms(*call, 1, scope);
    if (t.args.size() != it->second)
      fail(call->loc, fmt::format("expected {} arguments for task '{}' but found {}", it->second, t.name.text, t.args.size()));
    return t;
  }

  std::vector<TaskCall> network(const Sexpr& s, const Scope& scope) {
    const Sexpr& list = expect_list(s, "a task network (and (id (task ...)) ...)");
    std::vector<TaskCall> out;
    if (list.items.empty()) return out;
    if (is_keyword(list.items[0], "and")) {
      for (size_t k = 1; k < list.items.size(); ++k) out.push_back(task_call(list.items[k], scope, true));
    } else {
      out.push_back(task_call(list, scope, true));
    }
    return out;
  }

  // Sorts `tasks` by the (< a b) constraints of `ordering`; fails unless they give one total order.
  void order(std::vector<TaskCall>& tasks, const Sexpr* ordering, SourceLoc where) {
    std::map<std::string, size_t> index;
    for (size_t i = 0; i < tasks.size(); ++i) {
      if (tasks[i].id.text.empty()) fail(tasks[i].loc, "expected (id (task ...)): subtasks ordered by :ordering need ids");
      if (!index.emplace(folded(tasks[i].id.text), i).second)
        fail(tasks[i].id.loc, fmt::format("expected distinct subtask ids but '{}' is used twice", tasks[i].id.text));
    }
    std::vector<std::set<size_t>> after(tasks.size());
    std::vector<size_t> before_count(tasks.size(), 0);
    if (ordering != nullptr) {
      const Sexpr& list = expect_list(*ordering, "orderings (and (< id1 id2) ...)");
      std::vector<const Sexpr*> pairs;
      if (!list.items.empty() && is_keyword(list.items[0], "and")) {
        for (size_t k = 1; k < list.items.size(); ++k) pairs.push_back(&list.items[k]);
      } else if (!list.items.empty()) {
        pairs.push_back(&list);
      }
      for (const Sexpr* p : pairs) {
        if (!p->is_list || p->items.size() != 3 || !p->items[0].is_atom() || (p->items[0].atom != "<" && p->items[0].atom != ">"))
          fail(p->loc, fmt::format("expected an ordering (< id1 id2) but found {}", describe(*p)));
        size_t ab[2];
        for (int k = 0; k < 2; ++k) {
          const Sexpr& id = p->items[static_cast<size_t>(k) + 1];
          auto it = id.is_atom() ? index.find(folded(id.atom)) : index.end();
          if (it == index.end()) fail(id.loc, fmt::format("expected a subtask id but found {}", describe(id)));
          ab[k] = it->second;
        }
        if (p->items[0].atom == ">") std::swap(ab[0], ab[1]);
        if (after[ab[0]].insert(ab[1]).second) ++before_count[ab[1]];
      }
    }
    std::vector<TaskCall> sorted;
    std::vector<bool> done(tasks.size(), false);
    while (sorted.size() < tasks.size()) {
      std::vector<size_t> ready;
      for (size_t i = 0; i < tasks.size(); ++i)
        if (!done[i] && before_count[i] == 0) ready.push_back(i);
      if (ready.empty()) fail(where, "expected a total order of the subtasks but the :ordering constraints form a cycle");
      if (ready.size() > 1)
        fail(where, fmt::format("expected a total order of the subtasks but '{}' and '{}' are not ordered (this planner reads total-order HDDL)",
                                tasks[ready[0]].id.text, tasks[ready[1]].id.text));
      done[ready[0]] = true;
      for (size_t j : after[ready[0]]) --before_count[j];
      sorted.push_back(tasks[ready[0]]);
    }
    tasks = std::move(sorted);
  }

  // The task network keys shared by methods and :htn, from items[start].
  std::vector<TaskCall> task_network_keys(const Sexpr& sec, size_t i, const Scope& scope, const Sexpr*& ordering,
                                          bool& ordered, bool& have) {
    const std::string key = folded(sec.items[i].atom);
    const Sexpr& v = value_after(sec, i);
    if (key == ":ordered-subtasks" || key == ":ordered-tasks") {
      ordered = true;
    } else if (key == ":subtasks" || key == ":tasks") {
      ordered = false;
    } else if (key == ":ordering") {
      ordering = &v;
      return {};
    } else if (key == ":constraints") {
      if (!v.is_list || !v.items.empty()) fail(v.loc, "variable constraints are not supported: expected :constraints ()");
      return {};
    }
    if (have) fail(sec.items[i].loc, "expected one subtask list but found a second");
    have = true;
    return network(v, scope);
  }

  void finish_network(std::vector<TaskCall>& tasks, bool ordered, const Sexpr* ordering, SourceLoc where) {
    if (ordered) {
      if (ordering != nullptr) fail(ordering->loc, "expected no :ordering beside :ordered-subtasks");
      return;
    }
    if (tasks.size() > 1 || ordering != nullptr) order(tasks, ordering, where);
  }

  void read_htn(const Sexpr& sec, Problem& p) {
    Scope scope;
    const Sexpr* ordering = nullptr;
    bool ordered = false, have = false;
    for (size_t i = 1; i < sec.items.size(); i += 2) {
      const Sexpr& k = sec.items[i];
      if (!k.is_atom() || k.atom[0] != ':') fail(k.loc, fmt::format("expected a keyword such as :parameters or :subtasks but found {}", describe(k)));
      if (same_name(k.atom, ":parameters")) {
        p.htn_parameters = parameters(value_after(sec, i), scope);
        continue;
      }
      const std::string key = folded(k.atom);
      if (key != ":ordered-subtasks" && key != ":ordered-tasks" && key != ":subtasks" && key != ":tasks" && key != ":ordering" &&
          key != ":constraints")
        fail(k.loc, fmt::format("expected :parameters, :subtasks, :ordered-subtasks or :ordering but found '{}'", k.atom));
      auto tasks = task_network_keys(sec, i, scope, ordering, ordered, have);
      if (!tasks.empty()) p.htn = std::move(tasks);
    }
    finish_network(p.htn, ordered, ordering, sec.loc);
  }

  void read_action(const Sexpr& sec, Action& a) {
    Scope scope;
    for (size_t i = 2; i < sec.items.size(); i += 2) {
      const Sexpr& k = sec.items[i];
      if (!k.is_atom() || k.atom[0] != ':') fail(k.loc, fmt::format("expected :parameters, :precondition or :effect but found {}", describe(k)));
      const std::string key = folded(k.atom);
      const Sexpr& v = value_after(sec, i);
      if (key == ":parameters") {
        a.parameters = parameters(v, scope);
        tasks_[a.name.text] = a.parameters.size();
      } else if (key == ":precondition") {
        a.precondition = formula(v, scope);
      } else if (key == ":effect") {
        a.effect = effect(v, scope);
      } else {
        fail(k.loc, fmt::format("expected :parameters, :precondition or :effect but found '{}'", k.atom));
      }
    }
  }

  Method read_method(const Sexpr& sec) {
    Method m;
    m.loc = sec.loc;
    if (sec.items.size() < 2) fail(sec.loc, "expected a method name after :method");
    m.name = expect_name(sec.items[1], "a method name");
    Scope scope;
    const Sexpr* ordering = nullptr;
    bool ordered = false, have = false, have_task = false;
    for (size_t i = 2; i < sec.items.size(); i += 2) {
      const Sexpr& k = sec.items[i];
      if (!k.is_atom() || k.atom[0] != ':') fail(k.loc, fmt::format("expected a method keyword such as :task or :subtasks but found {}", describe(k)));
      const std::string key = folded(k.atom);
      const Sexpr& v = value_after(sec, i);
      if (key == ":parameters") {
        m.parameters = parameters(v, scope);
      } else if (key == ":task") {
        m.task = task_call(v, scope, false);
        if (!std::any_of(d_.tasks.begin(), d_.tasks.end(), [&](const Signature& t) { return same_name(t.name.text, m.task.name.text); }))
          fail(m.task.name.loc, fmt::format("expected an abstract task (declared with :task) but found '{}'", m.task.name.text));
        have_task = true;
      } else if (key == ":precondition") {
        m.precondition = formula(v, scope);
      } else if (key == ":ordered-subtasks" || key == ":ordered-tasks" || key == ":subtasks" || key == ":tasks" || key == ":ordering" ||
                 key == ":constraints") {
        auto tasks = task_network_keys(sec, i, scope, ordering, ordered, have);
        if (!tasks.empty()) m.subtasks = std::move(tasks);
      } else {
        fail(k.loc, fmt::format("expected :parameters, :task, :precondition, :subtasks, :ordered-subtasks or :ordering but found '{}'", k.atom));
      }
    }
    if (!have_task) fail(sec.loc, fmt::format("expected a :task in method '{}'", m.name.text));
    finish_network(m.subtasks, ordered, ordering, sec.loc);
    return m;
  }

  Domain& d_;
  const Domain* domain_ = &d_;  // the domain a problem is read against (index_domain)
  NameSet types_, constants_;
  NameArity predicates_, tasks_;
  std::vector<const Sexpr*> actions_, methods_;
};

// The one top-level form of a file.
const Sexpr& single_form(const std::vector<Sexpr>& forms, uint32_t file, const char* what) {
  if (forms.empty()) fail(SourceManager::global().locate(file, 0), fmt::format("expected (define ({} NAME) ...) but found the end of the file", what));
  if (forms.size() > 1) fail(forms[1].loc, fmt::format("expected the end of the file after the {} definition but found {}", what, describe(forms[1])));
  return forms[0];
}

}  // namespace

namespace {
char fold(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }
}  // namespace

std::string folded(std::string_view name) {
  std::string out(name.size(), '\0');
  for (size_t i = 0; i < name.size(); ++i) out[i] = fold(name[i]);
  return out;
}

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (fold(a[i]) != fold(b[i])) return false;
  return true;
}

FileKind sniff(const std::string& text) {
  // The first two tokens after '(' : "define" then "(domain" / "(problem".
  size_t i = 0;
  auto skip = [&] {
    for (;;) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r' || text[i] == '\f')) ++i;
      if (i < text.size() && text[i] == ';') {
        while (i < text.size() && text[i] != '\n') ++i;
        continue;
      }
      return;
    }
  };
  auto word = [&] {
    skip();
    size_t start = i;
    while (i < text.size() && text[i] != '(' && text[i] != ')' && text[i] != ' ' && text[i] != '\t' && text[i] != '\n' && text[i] != '\r' &&
           text[i] != ';')
      ++i;
    return folded(text.substr(start, i - start));
  };
  auto open = [&] {
    skip();
    if (i < text.size() && text[i] == '(') {
      ++i;
      return true;
    }
    return false;
  };
  if (!open() || word() != "define" || !open()) return FileKind::NotHddl;
  const std::string kind = word();
  if (kind == "domain") return FileKind::Domain;
  if (kind == "problem") return FileKind::Problem;
  return FileKind::NotHddl;
}

Domain read_domain(uint32_t file) {
  const auto forms = read_sexprs(file);
  Domain d;
  Reader r(d);
  r.read_domain(single_form(forms, file, "domain"));
  return d;
}

Problem read_problem(uint32_t file, const Domain& domain) {
  const auto forms = read_sexprs(file);
  Domain unused;  // the problem reader writes no domain
  Reader r(unused);
  r.index_domain(domain);
  Problem p;
  r.read_problem(single_form(forms, file, "problem"), p);
  return p;
}

Domain read_domain_file(const std::string& path) { return read_domain(SourceManager::global().load(path)); }
Problem read_problem_file(const std::string& path, const Domain& domain) {
  return read_problem(SourceManager::global().load(path), domain);
}

}  // namespace sc::parsers::hddl
