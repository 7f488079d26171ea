#include "translators/condition_compiler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <utility>

#include "lisp/printer.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

std::string var_name(Value v) { return term_text(v); }

std::vector<Value> args_of(Value atom) { return lisp::to_vector(lisp::cdr(atom)); }

// (member '?x '(a b c)) as variable and constants.
bool read_member(Value expr, Value& var, std::set<std::string>& set) {
  if (!head_is(expr, "MEMBER") || lisp::length(expr) != 3) return false;
  auto unquote = [](Value v) { return head_is(v, "QUOTE") ? lisp::car(lisp::cdr(v)) : v; };
  var = unquote(lisp::car(lisp::cdr(expr)));
  Value list = unquote(lisp::car(lisp::cdr(lisp::cdr(expr))));
  if (!list.is_cons() && !list.is_nil()) return false;
  for (Value x : ListRange(list)) {
    if (x.is_cons() || is_variable(x)) return false;
    set.insert(term_text(x));
  }
  return true;
}

std::set<std::string> arg_variables(const std::vector<Arg>& args) {
  std::set<std::string> out;
  for (const Arg& a : args)
    if (a.variable) out.insert(a.text);
  return out;
}

}  // namespace

std::vector<Clause> conjoin(const std::vector<Clause>& a, const std::vector<Clause>& b) {
  std::vector<Clause> out;
  for (const Clause& x : a)
    for (const Clause& y : b) {
      if (out.size() >= kMaxAlternatives) return out;
      Clause c = x;
      c.merge(y);
      out.push_back(std::move(c));
    }
  return out;
}

std::string ConditionCompiler::fresh(const std::string& stem) { return fmt::format("?{}_{}", stem, ++fresh_counter_); }

Arg ConditionCompiler::arg(Value term, const Binding& binding) const {
  if (!is_variable(term)) return {false, term_text(term)};
  return resolve(var_name(term), binding);
}

Arg ConditionCompiler::resolve(std::string name, const Binding& binding) {
  for (int guard = 0; guard < 64; ++guard) {
    auto it = binding.find(name);
    if (it == binding.end()) return {true, name};
    if (!it->second.variable) return it->second;
    if (it->second.text == name) return {true, name};
    name = it->second.text;
  }
  return {true, name};
}

// ---------------------------------------------------------------- flatten

namespace {

template <class T>
std::vector<std::vector<T>> product(const std::vector<std::vector<T>>& a, const std::vector<std::vector<T>>& b) {
  std::vector<std::vector<T>> out;
  for (const auto& x : a)
    for (const auto& y : b) {
      if (out.size() >= kMaxAlternatives) return out;
      std::vector<T> c = x;
      c.insert(c.end(), y.begin(), y.end());
      out.push_back(std::move(c));
    }
  return out;
}

}  // namespace

std::vector<ConditionCompiler::Conj> ConditionCompiler::flatten(Value goal, SourceLoc loc) {
  std::vector<Conj> out{Conj{}};
  if (goal.is_nil()) return out;
  if (!goal.is_cons()) {
    report_.dropped(Construct::LispCall, loc, fmt::format("condition {} is not a goal", lisp::print(goal)));
    return out;
  }
  auto all_of = [&](Value goals) {
    std::vector<Conj> acc{Conj{}};
    ListRange range(goals);
    for (auto it = range.begin(); it != range.end(); ++it) {
      SourceLoc l = lisp::loc_of(it.cell());
      acc = product(acc, flatten(*it, l.known() ? l : loc));
    }
    return acc;
  };
  Value head = lisp::car(goal);
  if (head.is_cons()) return all_of(goal);
  std::string name = head_name(goal);
  Value rest = lisp::cdr(goal);
  if (name == "AND") return all_of(rest);
  if (name == "EXISTS" && (lisp::length(rest) == 2 || lisp::length(rest) == 3)) {
    // (exists (vars) body), or SHOP's (exists (vars) bounds body): the variables are the
    // quantifier's own, so they are renamed apart from the clause's.
    std::map<std::string, Value> names;
    for (Value v : ListRange(lisp::car(rest)))
      if (is_variable(v)) names[lisp::symbol_name(v)] = lisp::sym(fresh("EX" + lisp::symbol_name(v).substr(1)));
    Value body = lisp::length(rest) == 2 ? lisp::car(lisp::cdr(rest))
                                         : lisp::list({lisp::sym("AND"), lisp::car(lisp::cdr(rest)), lisp::car(lisp::cdr(lisp::cdr(rest)))});
    return flatten(rename_variables(body, names), loc);
  }
  if (name == ":FIRST") return flatten_first(rest, loc);
  if (name == ":SORT-BY") {  // (:sort-by key [pred] goals): the order of bindings only
    Value r = lisp::cdr(rest);
    if (lisp::length(r) == 2) r = lisp::cdr(r);
    return flatten(lisp::car(r), loc);
  }
  if (name == "OR") {
    std::vector<Conj> alts;
    for (Value g : ListRange(rest)) {
      auto sub = flatten(g, loc);
      alts.insert(alts.end(), sub.begin(), sub.end());
    }
    report_.exact(Construct::Disjunction, loc);
    return alts;
  }
  if (name == "NOT") {
    Value inner = lisp::length(rest) == 1 ? lisp::car(rest) : rest;
    return {Conj{Literal{Literal::Kind::Not, inner, lisp::NIL, {}, loc}}};
  }
  if (name == "IMPLY" && lisp::length(rest) == 2) {  // (or (not a) b)
    auto neg = Conj{Literal{Literal::Kind::Not, lisp::car(rest), lisp::NIL, {}, loc}};
    std::vector<Conj> alts{neg};
    auto b = flatten(lisp::car(lisp::cdr(rest)), loc);
    alts.insert(alts.end(), b.begin(), b.end());
    return alts;
  }
  if (name == "FORALL" && lisp::length(rest) == 3) {  // (not (cond (not test)))
    Value cond = lisp::car(lisp::cdr(rest));
    Value test = lisp::car(lisp::cdr(lisp::cdr(rest)));
    Value inner = lisp::list({lisp::sym("AND"), cond, lisp::list({lisp::sym("NOT"), test})});
    report_.exact(Construct::Forall, loc);
    return {Conj{Literal{Literal::Kind::Not, inner, lisp::NIL, {}, loc}}};
  }
  if (name == "EVAL" || name == "CALL") {
    Value var;
    std::set<std::string> set;
    if (name == "EVAL" && read_member(lisp::car(rest), var, set) && is_variable(var)) {
      report_.exact(Construct::LispCall, loc);
      return {Conj{Literal{Literal::Kind::Member, var, lisp::NIL, set, loc}}};
    }
    Literal test{Literal::Kind::Test, goal, lisp::NIL, {}, loc};
    if (keep_tests_ && tests_ != nullptr && LispTests::is_pure(goal)) return {Conj{test}};
    drop_test(test, false);
    return out;
  }
  if (name == "ASSIGN" || name == "ASSIGN*") {
    Value var = lisp::car(rest);
    Value expr = lisp::car(lisp::cdr(rest));
    if (analysis_.name_variables(goal).count(is_variable(var) ? lisp::symbol_name(var) : "")) return out;
    Value constant = head_is(expr, "QUOTE") ? lisp::car(lisp::cdr(expr)) : expr;
    if (is_variable(var) && !constant.is_cons() && !is_variable(constant)) {
      report_.exact(Construct::LispCall, loc);
      return {Conj{Literal{Literal::Kind::Equal, var, constant, {}, loc}}};
    }
    report_.dropped(Construct::LispCall, loc,
                    fmt::format("{} is not translated (CHIMP cannot run Lisp): {} is left free", lisp::print(goal),
                                lisp::print(var)));
    return out;
  }
  // (enforce goal format args...): SHOP signals an error where the goal fails, so wherever a
  // plan goes on the goal holds: the goal alone is exact for the plans there are.
  if (name == "ENFORCE" && rest.is_cons()) return flatten(lisp::car(rest), loc);
  static const std::set<std::string> kUnsupported = {"SETOF", "BAGOF"};
  if (kUnsupported.count(name)) {
    report_.dropped(Construct::LispCall, loc,
                    fmt::format("{} is not translated: the CHIMP domain is more permissive", lisp::print(goal)));
    return out;
  }
  if (analysis_.is_counter(predicate_text(goal))) return out;
  if (!analysis_.axioms_named(name).empty()) return flatten_axiom(goal, loc);
  return {Conj{Literal{Literal::Kind::Atom, goal, lisp::NIL, {}, loc}}};
}

std::vector<ConditionCompiler::Conj> ConditionCompiler::flatten_axiom(Value call, SourceLoc loc) {
  std::string name = head_name(call);
  AxiomRole role = analysis_.axiom_role(name);
  if (role == AxiomRole::FreshName || role == AxiomRole::Counter) return {Conj{}};
  const auto& defs = analysis_.axioms_named(name);
  if (std::find(axiom_stack_.begin(), axiom_stack_.end(), name) != axiom_stack_.end()) {
    report_.dropped(Construct::Axiom, loc,
                    fmt::format("recursive axiom {} is not unfolded: the CHIMP domain is more permissive", name));
    return {Conj{}};
  }
  std::vector<Value> call_args = args_of(call);
  std::vector<Conj> alts;
  axiom_stack_.push_back(name);
  for (const shop::Axiom* ax : defs) {
    std::vector<Value> head_args = args_of(ax->head);
    if (head_args.size() != call_args.size()) continue;
    // Rename the axiom's variables apart; head variables become the call's terms.
    std::vector<std::string> vars;
    collect_variables(ax->head, vars);
    for (const shop::Branch& b : ax->branches) collect_variables(b.precondition, vars);
    std::map<std::string, Value> names;
    for (const std::string& v : vars) names[v] = lisp::sym(fresh("AX" + v.substr(1)));
    Conj unify;
    for (size_t i = 0; i < head_args.size(); ++i)
      unify.push_back(Literal{Literal::Kind::Equal, rename_variables(head_args[i], names), call_args[i], {}, loc});
    std::vector<Value> earlier;  // SHOP's cut: branch k only when branches < k fail
    for (const shop::Branch& b : ax->branches) {
      Conj prefix = unify;
      for (Value e : earlier) prefix.push_back(Literal{Literal::Kind::Not, e, lisp::NIL, {}, loc, true});
      for (Conj& c : flatten(rename_variables(b.precondition, names), b.loc.known() ? b.loc : loc)) {
        for (Literal& l : c) l.in_axiom = true;
        Conj full = prefix;
        full.insert(full.end(), c.begin(), c.end());
        alts.push_back(std::move(full));
      }
      earlier.push_back(rename_variables(b.precondition, names));
    }
  }
  axiom_stack_.pop_back();
  report_.exact(Construct::Axiom, loc);
  return alts;
}

// ---------------------------------------------------------------- resolve

bool ConditionCompiler::class_of_other_kind(size_t kind, const Slot& slot, const std::string& constant) const {
  for (size_t k = 0; k < analysis_.kinds().size(); ++k) {
    if (k == kind) continue;
    const RecordKind& other = analysis_.kinds()[k];
    auto s = other.slot_index(slot);
    if (!s) continue;
    auto cc = other.class_constant.find(*s);
    if (cc != other.class_constant.end() && cc->second == constant) return true;
  }
  return false;
}

bool ConditionCompiler::holds_constants(size_t kind, size_t slot, const std::vector<Value>& atom_args,
                                        const Binding& binding) const {
  if (values_ == nullptr) return true;
  const RecordKind& k = analysis_.kinds()[kind];
  for (size_t j = 0; j < k.args.size(); ++j) {
    if (k.args[j].first != slot) continue;
    Arg a = arg(atom_args[k.args[j].second - 1], binding);
    if (a.variable) continue;
    auto held = values_->record_values(kind, j + 1);
    if (held && !held->count(a.text)) return false;
  }
  return true;
}

bool ConditionCompiler::class_values_known(size_t kind, size_t slot) const {
  if (values_ == nullptr) return false;
  const RecordKind& k = analysis_.kinds()[kind];
  for (size_t j = 0; j < k.args.size(); ++j)
    if (k.args[j] == std::make_pair(slot, size_t{1})) return values_->record_values(kind, j + 1).has_value();
  return false;
}

namespace {

// Unifies two terms in `binding`; false when two different constants meet.
bool unify(std::map<std::string, Arg>& binding, const Arg& a, const Arg& b) {
  if (a == b) return true;
  if (!a.variable && !b.variable) return false;
  if (a.variable) binding[a.text] = b;
  else binding[b.text] = a;
  return true;
}

}  // namespace

std::vector<Clause> ConditionCompiler::compile(Value condition, SourceLoc loc, const std::set<std::string>& bound) {
  std::vector<Clause> out;
  first_bound_ = &bound;
  first_condition_ = condition;
  std::vector<Conj> conjs = flatten_settled(condition, loc, bound, {}, false);
  first_bound_ = nullptr;
  first_condition_ = lisp::NIL;
  outside_variables_.reset();
  for (const Conj& conj : conjs) {
    auto clauses = resolve(conj, bound, {}, nullptr);
    for (Clause& c : clauses) {
      if (out.size() >= kMaxAlternatives) {
        report_.approximated(Construct::Disjunction, loc,
                             fmt::format("more than {} alternatives: the rest are left out", kMaxAlternatives));
        return out;
      }
      out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<ConditionCompiler::Conj> ConditionCompiler::flatten_settled(Value form, SourceLoc loc,
                                                                        const std::set<std::string>& bound,
                                                                        const Binding& binding, bool negated) {
  const bool keep_tests = std::exchange(keep_tests_, true);
  std::vector<Conj> conjs = flatten(form, loc);
  keep_tests_ = keep_tests;
  std::vector<Conj> out;
  for (Conj& flat : conjs)  // a conjunction with a false test never holds: left out
    if (auto conj = settle_tests(std::move(flat), bound, binding, negated)) out.push_back(std::move(*conj));
  return out;
}

void ConditionCompiler::drop_test(const Literal& test, bool negated) {
  report_.dropped(Construct::LispCall, test.loc,
                  fmt::format("{} is not translated (CHIMP cannot run Lisp): the CHIMP domain is more {}",
                              lisp::print(test.form), negated ? "restrictive" : "permissive"));
}

std::optional<ConditionCompiler::Conj> ConditionCompiler::settle_tests(Conj conj, const std::set<std::string>& bound,
                                                                       const Binding& outer, bool negated) {
  // More candidates than this and the restriction would only be long, never wrong; the cap
  // bounds the evaluations (one per candidate).
  constexpr size_t kMaxTestCandidates = 1024;
  Binding binding = outer;
  for (const Literal& l : conj)
    if (l.kind == Literal::Kind::Equal) unify(binding, arg(l.form, binding), arg(l.other, binding));
  std::vector<Value> head_args = head_.is_cons() ? lisp::to_vector(lisp::cdr(head_)) : std::vector<Value>{};
  Conj out;
  std::set<std::string> seen;  // variables SHOP has bound before the literal (their roots)
  for (const std::string& v : bound) seen.insert(resolve(v, binding).text);
  for (const Literal& l : conj) {
    if (l.kind != Literal::Kind::Test) {
      out.push_back(l);
      if (l.kind == Literal::Kind::Not) continue;  // binds nothing
      std::vector<std::string> vars;
      collect_variables(l.form, vars);
      collect_variables(l.other, vars);
      for (const std::string& v : vars) seen.insert(arg(lisp::sym(v), binding).text);
      continue;
    }
    // The test's variables: each a constant by now, or one unknown root.
    std::map<std::string, std::string> values;  // the form's variable -> constant
    std::map<std::string, std::vector<std::string>> unknown;  // root -> the form's variables
    std::vector<std::string> vars;
    collect_variables(l.form, vars);
    bool computable = true;
    for (const std::string& v : vars) {
      Arg a = arg(lisp::sym(v), binding);
      std::string key = term_text(lisp::sym(v));
      if (!a.variable) values[key] = a.text;
      else if (seen.count(a.text)) unknown[a.text].push_back(key);
      else computable = false;  // unbound when SHOP evaluates it: SHOP's error or symbol
    }
    // Under a negation a restriction is only understood alone (negate_rest: NotValues of a
    // known variable); next to the negation's own atoms the test stays untranslated.
    // A comparison of two known terms is the translation's own (in)equality.
    if (computable && !unknown.empty()) {
      if (auto eq = LispTests::equality(l.form)) {
        if (eq->differ)
          out.push_back(Literal{Literal::Kind::Not, lisp::list({lisp::sym("EVAL"), lisp::list({lisp::sym("EQ"),
                                  lisp::list({lisp::sym("QUOTE"), eq->left}), lisp::list({lisp::sym("QUOTE"), eq->right})})}),
                                lisp::NIL, {}, l.loc});
        else
          out.push_back(Literal{Literal::Kind::Equal, eq->left, eq->right, {}, l.loc});
        report_.exact(Construct::LispCall, l.loc);
        continue;
      }
    }
    if (negated && !unknown.empty() && conj.size() > 1) computable = false;
    if (!computable || unknown.size() > 1) {
      drop_test(l, negated);
      continue;
    }
    if (unknown.empty()) {
      std::optional<bool> value = tests_->holds(l.form, values);
      if (!value) {
        drop_test(l, negated);
        continue;
      }
      report_.exact(Construct::LispCall, l.loc);
      if (!*value) return std::nullopt;
      continue;
    }
    // The one unknown variable's candidates: what the facts before the test allow there,
    // and what the schema's task receives when it is a parameter.
    const auto& [root, keys] = *unknown.begin();
    std::map<std::string, std::set<std::string>> candidates;
    for (const Literal& a : out) {
      if (a.kind != Literal::Kind::Atom) continue;
      std::vector<Arg> args;
      for (Value x : ListRange(lisp::cdr(a.form))) args.push_back(arg(x, binding));
      values_->narrow(candidates, predicate_text(a.form), args, [&](const std::string& v) { return v == root; });
    }
    for (size_t p = 0; p < head_args.size(); ++p) {
      if (!is_variable(head_args[p]) || arg(head_args[p], binding).text != root) continue;
      auto received = values_->task_argument_values(head_, p);
      if (!received) continue;
      auto [it, added] = candidates.try_emplace(root, *received);
      if (!added) {
        std::set<std::string> both;
        std::set_intersection(it->second.begin(), it->second.end(), received->begin(), received->end(),
                              std::inserter(both, both.begin()));
        it->second = std::move(both);
      }
    }
    auto found = candidates.find(root);
    if (found == candidates.end()) {
      drop_test(l, negated);
      continue;
    }
    std::set<std::string> pool = std::move(found->second);
    if (pool.erase(std::string(kNewObject)) != 0 && new_objects_)
      for (const std::string& c : new_objects_()) pool.insert(c);
    if (pool.size() > kMaxTestCandidates) {
      drop_test(l, negated);
      continue;
    }
    std::set<std::string> passing;
    for (const std::string& c : pool) {
      if (ticker_ != nullptr) ticker_->poll();
      for (const std::string& k : keys) values[k] = c;
      std::optional<bool> value = tests_->holds(l.form, values);
      if (!value) {
        computable = false;
        break;
      }
      if (*value) passing.insert(c);
    }
    if (!computable) {
      drop_test(l, negated);
      continue;
    }
    report_.exact(Construct::LispCall, l.loc);
    out.push_back(Literal{Literal::Kind::Member, lisp::sym(root), lisp::NIL, std::move(passing), l.loc});
  }
  return out;
}

bool ConditionCompiler::may_change(Value atom, const Binding& binding) const {
  std::vector<std::optional<std::string>> fixed;
  for (Value x : ListRange(lisp::cdr(atom))) {
    Arg a = arg(x, binding);
    fixed.push_back(a.variable ? std::nullopt : std::optional<std::string>(a.text));
  }
  return analysis_.may_change(atom, fixed);
}

bool ConditionCompiler::names_record(Value atom, const Conj& conj, const Binding& binding) const {
  auto in_record_slot = [&](Value form, size_t p, size_t arity) {
    return analysis_.is_record_slot({predicate_text(form), p + 1, arity});
  };
  auto mentions = [&](Value form, const Arg& v) {
    std::vector<std::string> vars;
    collect_variables(form, vars);
    return std::any_of(vars.begin(), vars.end(), [&](const std::string& w) { return arg(lisp::sym(w), binding) == v; });
  };
  // False when `form` reads v other than as the individual of a record atom. A nested
  // negation of record atoms, (not (Instance Carry ?p)), tests the record's attributes.
  std::function<bool(Value, const Arg&)> record_use_only = [&](Value form, const Arg& v) {
    if (!mentions(form, v)) return true;
    if (!form.is_cons()) return false;
    if (lisp::car(form).is_cons() || head_is(form, "AND")) {
      for (Value g : ListRange(head_is(form, "AND") ? lisp::cdr(form) : form))
        if (!record_use_only(g, v)) return false;
      return true;
    }
    if (head_is(form, "NOT") && lisp::length(form) == 2) return record_use_only(lisp::car(lisp::cdr(form)), v);
    static const std::set<std::string> kNotAtoms = {"OR",   "IMPLY",  "FORALL",  "EXISTS", "EVAL",  "CALL",    "ASSIGN",
                                                    "ASSIGN*", "ENFORCE", "SETOF", "BAGOF", ":FIRST", ":SORT-BY"};
    std::string name = head_name(form);
    if (name.empty() || kNotAtoms.count(name) || !analysis_.axioms_named(name).empty()) return false;
    const std::vector<Value> b = args_of(form);
    for (size_t q = 0; q < b.size(); ++q)
      if (arg(b[q], binding) == v && !in_record_slot(form, q, b.size())) return false;
    return true;
  };
  auto only_in_record_slots = [&](const Arg& v) {
    for (const Literal& l : conj) {
      if (l.kind == Literal::Kind::Not) {
        if (!record_use_only(l.form, v)) return false;
        continue;
      }
      if (l.kind != Literal::Kind::Atom) {  // a test reads it as an object
        if (mentions(l.form, v) || mentions(l.other, v)) return false;
        continue;
      }
      if (!record_use_only(l.form, v)) return false;
    }
    return true;
  };
  const std::vector<Value> a = args_of(atom);
  for (size_t p = 0; p < a.size(); ++p) {
    Arg t = arg(a[p], binding);
    if (t.variable && in_record_slot(atom, p, a.size()) && only_in_record_slots(t)) return true;
  }
  return false;
}

std::optional<std::vector<std::map<std::string, std::string>>> ConditionCompiler::static_solutions(
    Value condition, const std::set<std::string>& bound) {
  auto conjs = flatten(condition, {});
  if (conjs.size() != 1) return std::nullopt;
  std::vector<Pattern> statics;
  for (const Literal& l : conjs[0]) {
    if (l.kind != Literal::Kind::Atom || analysis_.may_change(l.form)) return std::nullopt;
    Pattern p{predicate_text(l.form), {}, true, l.loc};
    for (Value x : ListRange(lisp::cdr(l.form))) {
      p.args.push_back(arg(x, {}));
      if (p.args.back().variable && bound.count(p.args.back().text)) return std::nullopt;
      Slot s{p.predicate, p.args.size(), lisp::length(l.form) - 1};
      if (analysis_.is_record_slot(s) && p.args.back().variable) return std::nullopt;
    }
    statics.push_back(std::move(p));
  }
  auto joined = solve_statics(statics, {});
  if (joined && joined->size() > kMaxAlternatives) return std::nullopt;
  return joined;
}

std::vector<Clause> ConditionCompiler::compile_negation(Value condition, SourceLoc loc,
                                                        const std::set<std::string>& bound, const Clause& context) {
  return negate(condition, loc, bound, {}, context);
}

std::vector<Clause> ConditionCompiler::resolve(const Conj& conj, const std::set<std::string>& bound0,
                                               const Binding& outer, const Clause* context) {
  Binding binding = outer;
  for (const Literal& l : conj)
    if (l.kind == Literal::Kind::Equal && !unify(binding, arg(l.form, binding), arg(l.other, binding))) return {};

  // Which variables name record individuals, and the atoms about each.
  std::set<std::string> not_individual = bound0;
  not_individual.insert(task_variables_.begin(), task_variables_.end());
  if (context != nullptr)
    for (const auto& [v, i] : context->individual_pre) not_individual.insert(v);
  for (const Literal& l : conj)
    if (l.kind == Literal::Kind::Member) not_individual.insert(arg(l.form, binding).text);
  std::vector<std::string> order;
  std::map<std::string, std::vector<size_t>> atoms_of;  // individual -> literal indices
  std::map<size_t, std::string> owner;                  // literal index -> individual
  std::map<std::string, std::set<Slot>> slots_of;
  for (size_t i = 0; i < conj.size(); ++i) {
    if (conj[i].kind != Literal::Kind::Atom) continue;
    std::vector<Value> a = args_of(conj[i].form);
    for (size_t p = 0; p < a.size(); ++p) {
      Arg t = arg(a[p], binding);
      if (!t.variable || not_individual.count(t.text)) continue;
      Slot s{predicate_text(conj[i].form), p + 1, a.size()};
      if (!analysis_.is_record_slot(s)) continue;
      if (!atoms_of.count(t.text)) order.push_back(t.text);
      atoms_of[t.text].push_back(i);
      slots_of[t.text].insert(s);
    }
  }
  // A variable is an individual only when all its atoms are record slots.
  for (size_t i = 0; i < conj.size(); ++i) {
    if (conj[i].kind != Literal::Kind::Atom) continue;
    std::vector<Value> a = args_of(conj[i].form);
    for (size_t p = 0; p < a.size(); ++p) {
      Arg t = arg(a[p], binding);
      if (!t.variable || !atoms_of.count(t.text)) continue;
      if (!analysis_.is_record_slot({predicate_text(conj[i].form), p + 1, a.size()})) atoms_of.erase(t.text);
    }
  }
  order.erase(std::remove_if(order.begin(), order.end(), [&](const std::string& v) { return !atoms_of.count(v); }),
              order.end());

  struct Option {
    std::optional<size_t> kind;  // nullopt: the atoms are plain atoms
    std::vector<std::pair<Arg, Arg>> equal;
  };
  std::vector<std::vector<Option>> options;
  for (const std::string& v : order) {
    std::vector<Option> opts;
    std::vector<size_t> lits;
    for (size_t i : atoms_of[v])
      if (!owner.count(i)) lits.push_back(i);
    atoms_of[v] = lits;
    for (size_t i : lits) owner[i] = v;
    for (size_t k : analysis_.kinds_with(slots_of[v])) {
      const RecordKind& kind = analysis_.kinds()[k];
      Option o{k, {}};
      bool ok = true;
      for (size_t i : lits) {
        std::vector<Value> a = args_of(conj[i].form);
        for (size_t p = 0; p < a.size(); ++p) {
          if (!(arg(a[p], binding) == Arg{true, v})) continue;
          auto s = kind.slot_index({predicate_text(conj[i].form), p + 1, a.size()});
          auto cc = s ? kind.class_constant.find(*s) : kind.class_constant.end();
          Arg cls = arg(a[0], binding);
          if (cc == kind.class_constant.end()) {
            // A constant the kind never holds there: no record of the kind is meant.
            if (s && !holds_constants(k, *s, a, binding)) ok = false;
            // Else a class constant that names another kind, (Instance Holding ?h), is that
            // kind's where the kind's class values are not known.
            else if (s && p == 1 && !cls.variable && !class_values_known(k, *s) &&
                     class_of_other_kind(k, kind.slots[*s], cls.text))
              ok = false;
            continue;
          }
          if (!cls.variable && cls.text != cc->second) ok = false;
          if (cls.variable) o.equal.emplace_back(cls, Arg{false, cc->second});
        }
      }
      if (ok) opts.push_back(std::move(o));
    }
    bool plain_possible = std::all_of(lits.begin(), lits.end(), [&](size_t i) {
      return analysis_.may_change(conj[i].form) || !analysis_.facts_matching(conj[i].form).empty();
    });
    if (plain_possible) opts.push_back(Option{});
    if (opts.empty()) return {};
    options.push_back(std::move(opts));
  }
  std::vector<std::vector<size_t>> choices{{}};
  for (const auto& opts : options) {
    std::vector<std::vector<size_t>> next;
    for (const auto& c : choices)
      for (size_t j = 0; j < opts.size() && next.size() < kMaxAlternatives; ++j) {
        auto d = c;
        d.push_back(j);
        next.push_back(std::move(d));
      }
    choices = std::move(next);
  }

  std::vector<Clause> out;
  for (const auto& choice : choices) {
    Binding b = binding;
    bool ok = true;
    std::map<std::string, size_t> kind_of;  // individual -> kind
    for (size_t j = 0; j < order.size() && ok; ++j) {
      const Option& o = options[j][choice[j]];
      for (const auto& [x, y] : o.equal) ok &= unify(b, arg(lisp::sym(x.text), b), y);
      if (o.kind) kind_of[order[j]] = *o.kind;
    }
    if (!ok) continue;
    Clause clause;
    std::set<std::string> bound = bound0;
    std::vector<std::pair<size_t, std::set<std::string>>> negations;  // literal, variables bound before it
    auto note_bound = [&](const Literal& l) {
      std::vector<std::string> vars;
      collect_variables(l.form, vars);
      collect_variables(l.other, vars);
      for (const std::string& v : vars) bound.insert(arg(lisp::sym(v), b).text);
    };
    // Records first (in order of first mention), then the other literals in order.
    std::set<std::string> emitted;
    for (size_t i = 0; i < conj.size() && ok; ++i) {
      const Literal& l = conj[i];
      switch (l.kind) {
        case Literal::Kind::Atom: {
          auto own = owner.find(i);
          if (own != owner.end() && kind_of.count(own->second)) {
            const std::string& v = own->second;
            if (emitted.insert(v).second) {
              const RecordKind& kind = analysis_.kinds()[kind_of[v]];
              Pattern p{kind.name, {}, false, l.loc};
              for (auto [s, pos] : kind.args) {
                std::optional<Arg> found;
                for (size_t li : atoms_of[v]) {
                  std::vector<Value> a = args_of(conj[li].form);
                  for (size_t q = 0; q < a.size(); ++q) {
                    if (!(arg(a[q], b) == Arg{true, v})) continue;
                    if (Slot{predicate_text(conj[li].form), q + 1, a.size()} != kind.slots[s]) continue;
                    Arg value = arg(a[pos - 1], b);
                    if (!found) found = value;
                    else ok &= unify(b, *found, value);
                  }
                }
                p.args.push_back(found ? arg(lisp::sym(found->text), b) : Arg{true, fresh("ANY")});
                if (found && !found->variable) p.args.back() = *found;
              }
              clause.individual_pre[v] = clause.pre.size();
              clause.pre.push_back(std::move(p));
              bound.insert(v);
            }
            note_bound(l);
            break;
          }
          Pattern p{predicate_text(l.form), {}, false, l.loc};
          for (Value x : ListRange(lisp::cdr(l.form))) p.args.push_back(arg(x, b));
          if (!may_change(l.form, b)) {
            report_.exact(Construct::StaticFact, l.loc);
            // Facts that match the constants; a variable repeated must repeat its value.
            std::vector<const GroundAtom*> facts;
            for (const GroundAtom& g : analysis_.plain_facts()) {
              if (g.predicate != p.predicate || g.args.size() != p.args.size()) continue;
              bool match = true;
              std::map<std::string, std::string> seen;
              for (size_t q = 0; q < p.args.size() && match; ++q) {
                if (!p.args[q].variable) match = p.args[q].text == g.args[q];
                else if (auto [it, added] = seen.emplace(p.args[q].text, g.args[q]); !added) match = it->second == g.args[q];
              }
              if (match) facts.push_back(&g);
            }
            std::set<std::string> vars = arg_variables(p.args);
            if (facts.empty()) ok = false;
            else if (vars.size() == 1) {
              size_t q = 0;
              while (!p.args[q].variable) ++q;
              std::set<std::string> allowed;
              for (const GroundAtom* g : facts) allowed.insert(g->args[q]);
              Clause r;
              r.values[p.args[q].text] = allowed;
              clause.merge(r);
            } else if (!vars.empty()) {
              // A static fluent; each variable is also restricted to its column of facts.
              Clause r;
              for (size_t q = 0; q < p.args.size(); ++q)
                if (p.args[q].variable)
                  for (const GroundAtom* g : facts) r.values[p.args[q].text].insert(g->args[q]);
              clause.merge(r);
              p.is_static = true;
              clause.pre.push_back(std::move(p));
            }
          } else {
            clause.pre.push_back(std::move(p));
          }
          note_bound(l);
          break;
        }
        case Literal::Kind::Member: {
          Arg x = arg(l.form, b);
          if (!x.variable) ok &= l.set.count(x.text) != 0;
          else {
            Clause r;
            r.values[x.text] = l.set;
            clause.merge(r);
          }
          note_bound(l);
          break;
        }
        case Literal::Kind::Equal: note_bound(l); break;
        case Literal::Kind::Not: negations.emplace_back(i, bound); break;
        case Literal::Kind::Test: break;  // settled before resolve() (settle_tests)
      }
    }
    if (!ok) continue;
    clause.binding = b;
    for (const auto& [v, set] : clause.values) ok &= !set.empty();
    if (!ok) continue;
    std::vector<Clause> alts{clause};
    for (const auto& [i, bound_then] : negations) {
      Clause ctx = clause;
      if (context != nullptr) ctx.merge(*context);  // context individuals are known too
      std::set<std::string> known = bound_then;
      if (context != nullptr)
        for (const auto& [v, k] : context->individual_pre) known.insert(v);
      auto deltas = negate(conj[i].form, conj[i].loc, known, b, ctx);
      alts = conjoin(alts, deltas);
      if (alts.empty()) break;
    }
    for (Clause& c : alts) out.push_back(std::move(c));
  }
  return out;
}

// ---------------------------------------------------------------- negation

std::vector<Clause> ConditionCompiler::negate(Value form, SourceLoc loc, const std::set<std::string>& bound,
                                              const Binding& binding, const Clause& context) {
  std::vector<Clause> result{Clause{}};
  for (const Conj& conj : flatten_settled(form, loc, bound, binding, true)) {
    result = conjoin(result, negate_conj(conj, loc, bound, binding, context));
    if (result.empty()) break;
  }
  return result;
}

std::optional<std::vector<std::pair<Arg, Arg>>> ConditionCompiler::record_attributes(Value atom,
                                                                                   const std::string& individual,
                                                                                   const Binding& binding,
                                                                                   const Clause& context) const {
  const Pattern& record = context.pre[context.individual_pre.at(individual)];
  const RecordKind* kind = nullptr;
  for (const RecordKind& k : analysis_.kinds())
    if (k.name == record.predicate) kind = &k;
  std::vector<Value> a = args_of(atom);
  size_t position = 0;
  for (size_t p = 0; p < a.size(); ++p)
    if (arg(a[p], binding) == Arg{true, individual}) position = p + 1;
  auto s = kind != nullptr ? kind->slot_index({predicate_text(atom), position, a.size()}) : std::nullopt;
  if (!s) return std::nullopt;
  std::vector<std::pair<Arg, Arg>> out;
  for (size_t p = 1; p <= a.size(); ++p) {
    if (p == position) continue;
    auto cc = kind->class_constant.find(*s);
    if (cc != kind->class_constant.end()) {
      out.emplace_back(arg(a[p - 1], binding), Arg{false, cc->second});
      continue;
    }
    size_t j = 0;
    while (j < kind->args.size() && kind->args[j] != std::make_pair(*s, p)) ++j;
    out.emplace_back(arg(a[p - 1], binding), record.args[j]);
  }
  return out;
}

std::vector<Clause> ConditionCompiler::attribute_differs(Value atom, const std::string& individual,
                                                         const Binding& binding, const std::set<std::string>& bound,
                                                         const Clause& context) {
  auto attributes = record_attributes(atom, individual, binding, context);
  if (!attributes) return {Clause{}};  // such an atom never describes this record: the negation holds
  std::vector<Clause> out;
  for (const auto& [u, t] : *attributes) {
    if (u.variable && !bound.count(u.text)) continue;  // existential: matches any value
    Clause c;
    if (!t.variable && !u.variable) {
      if (t.text != u.text) return {Clause{}};
      continue;
    }
    if (!t.variable) c.not_values[u.text].insert(t.text);
    else if (!u.variable) c.not_values[t.text].insert(u.text);
    else if (t.text == u.text) continue;
    else c.different.emplace_back(t, u);
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<std::vector<Clause>> ConditionCompiler::attribute_equals(Value atom, const std::string& individual,
                                                                       const Binding& binding,
                                                                       const std::set<std::string>& bound,
                                                                       const Clause& context) const {
  auto attributes = record_attributes(atom, individual, binding, context);
  if (!attributes) return std::vector<Clause>{};  // such an atom never describes this record
  Clause c;
  for (const auto& [u, t] : *attributes) {
    if (!u.variable && !t.variable) {
      if (u.text != t.text) return std::vector<Clause>{};
      continue;
    }
    if (u.variable && !bound.count(u.text)) return std::nullopt;  // it would bind u: not a test
    if (!u.variable) c.values[t.text].insert(u.text);
    else if (!t.variable) c.values[u.text].insert(t.text);
    else if (u.text != t.text) return std::nullopt;  // two variables: no equality test to state
  }
  return std::vector<Clause>{c};
}

std::vector<Clause> ConditionCompiler::negate_conj(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                                   const Binding& binding, const Clause& context) {
  report_.exact(Construct::Negation, loc);
  // Equalities between known terms are tests (not (a and b) = not a or not b); the others
  // bind the negation's own variables.
  auto is_bound = [&](const Arg& a) { return !a.variable || bound.count(a.text); };
  Binding local = binding;
  std::vector<Clause> out;
  Conj rest;
  for (const Literal& l : conj) {
    if (l.cut) continue;  // implied: negate() also negates the earlier branch's alternative
    if (l.kind != Literal::Kind::Equal) {
      rest.push_back(l);
      continue;
    }
    Arg x = arg(l.form, local), y = arg(l.other, local);
    if (!is_bound(x) || !is_bound(y)) {
      unify(local, x, y);
      continue;
    }
    if (x == y) continue;
    if (!x.variable && !y.variable) return {Clause{}};  // the conjunction is false
    Clause c;
    if (!x.variable) c.not_values[y.text].insert(x.text);
    else if (!y.variable) c.not_values[x.text].insert(y.text);
    else c.different.emplace_back(x, y);
    out.push_back(std::move(c));
  }
  if (rest.empty()) return out;  // only tests (none: the conjunction is true)
  auto r = negate_rest(rest, loc, bound, local, context);
  out.insert(out.end(), r.begin(), r.end());
  return out;
}

std::vector<Clause> ConditionCompiler::negate_rest(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                                   const Binding& binding, const Clause& context) {
  if (conj.size() == 1) {
    const Literal& l = conj[0];
    if (l.kind == Literal::Kind::Member) {
      Arg x = arg(l.form, binding);
      if (!x.variable) return l.set.count(x.text) ? std::vector<Clause>{} : std::vector<Clause>{Clause{}};
      if (!bound.count(x.text)) return {};
      Clause c;
      c.not_values[x.text] = l.set;
      return {c};
    }
    if (l.kind == Literal::Kind::Not) {  // not not G: G, with fresh existentials
      std::vector<Clause> out;
      for (const Conj& g : flatten_settled(l.form, l.loc, bound, binding, false)) {
        auto r = resolve(g, bound, binding, &context);
        out.insert(out.end(), r.begin(), r.end());
      }
      return out;
    }
  }
  if (std::any_of(conj.begin(), conj.end(), [](const Literal& l) { return l.kind == Literal::Kind::Not; })) {
    if (auto exact = negate_nested(conj, loc, bound, binding, context)) return *exact;
  }
  // Atoms about records the context has bound: "the record's attribute differs".
  auto individual_in = [&](const Literal& l) -> std::string {
    if (l.kind != Literal::Kind::Atom) return "";
    for (Value x : ListRange(lisp::cdr(l.form))) {
      Arg t = arg(x, binding);
      if (t.variable && bound.count(t.text) && context.individual_pre.count(t.text)) return t.text;
    }
    return "";
  };
  if (std::all_of(conj.begin(), conj.end(), [&](const Literal& l) { return !individual_in(l).empty(); })) {
    std::vector<Clause> out;
    for (const Literal& l : conj) {
      auto d = attribute_differs(l.form, individual_in(l), binding, bound, context);
      out.insert(out.end(), d.begin(), d.end());
    }
    return out;
  }
  if (std::any_of(conj.begin(), conj.end(), [&](const Literal& l) { return !individual_in(l).empty(); })) {
    report_.approximated(Construct::Negation, loc,
                         "negation mixes a bound record with other atoms: kept as an exclusion of the other atoms "
                         "only (stronger than SHOP's)");
  }
  Conj positive;
  for (const Literal& l : conj) {
    if (!individual_in(l).empty()) continue;
    if (l.kind == Literal::Kind::Not) {
      // A nested negation that always holds (say, of a static fact no fact matches) is
      // simply true; any other is left out, which only strengthens the exclusion.
      std::set<std::string> everything = bound;
      for (const Literal& other : conj) {
        std::vector<std::string> vars;
        if (other.kind != Literal::Kind::Not) collect_variables(other.form, vars);
        for (const auto& v : vars) everything.insert(arg(lisp::sym(v), binding).text);
      }
      auto inner = negate(l.form, l.loc, everything, binding, context);
      if (std::any_of(inner.begin(), inner.end(), [](const Clause& c) { return c.trivial(); })) continue;
      report_.approximated(Construct::Negation, loc,
                           fmt::format("nested negation {} inside a negation is left out (the translation is "
                                       "stricter than SHOP's)",
                                       lisp::print(l.form)));
      continue;
    }
    positive.push_back(l);
  }
  const std::vector<Clause> alternatives = resolve(positive, bound, binding, nullptr);
  auto exclude_all = [&](bool* exploded) {
    std::vector<Clause> result{Clause{}};
    for (const Clause& p : alternatives) {
      result = conjoin(result, exclude(p, loc, bound, exploded));
      if (result.empty() || (exploded != nullptr && *exploded)) break;
    }
    return result;
  };
  bool exploded = false;
  const bool plain = positive.size() == conj.size();  // no context record, no nested negation
  std::vector<Clause> result = exclude_all(plain ? &exploded : nullptr);
  if (!exploded) return result;
  // Parts that share no unbound variable are negated apart first (exact), so that the ways
  // below apply to the part that needs them: binding the guest's place does not help "no
  // mug on a counter", and the mug part alone is negated per mug.
  if (auto apart = negate_apart(conj, loc, bound, binding, context)) return *apart;
  // Too many static solutions to state one exclusion each, or fluents joined by a variable
  // ("one of them is absent" would be stricter): bind a state variable the join reads
  // first, which leaves fewer solutions to enumerate, or negate per candidate of the
  // variable; else exclude_part's stricter way out, which it reports.
  if (auto bound_first = negate_state_variables(conj, loc, bound, binding, context, true)) return *bound_first;
  // Per candidate only while its ways out stay few: the method's alternatives multiply by
  // them (RACE's generated tables gave more than kMaxAlternatives, which loses the rest).
  const size_t before = report_.mark();
  if (auto per_candidate = negate_per_candidate(conj, loc, bound, binding, context)) {
    if (per_candidate->size() <= kMaxPerCandidateWays) return *per_candidate;
    report_.rollback(before);  // what it reported belongs to the abandoned attempt
  }
  return exclude_all(nullptr);
}

namespace {

constexpr size_t kMaxStaticSolutions = 64;
// Products of per-candidate (or per-solution) disjunctions up to this size are multiplied
// out into the method's alternatives; larger ones are kept as checks.
constexpr size_t kMaxMultipliedOut = 8;
// Rows of a join of static facts before it is given up (a guard on time and memory).
constexpr size_t kMaxJoinRows = 65536;

}  // namespace

std::optional<std::vector<Clause>> ConditionCompiler::negate_apart(const Conj& conj, SourceLoc loc,
                                                                   const std::set<std::string>& bound,
                                                                   const Binding& binding, const Clause& context) {
  std::vector<Conj> parts = independent_parts(conj, bound, binding);
  if (parts.size() < 2) return std::nullopt;
  std::vector<Clause> out;
  for (const Conj& part : parts) {
    auto sub = negate_rest(part, loc, bound, binding, context);
    out.insert(out.end(), sub.begin(), sub.end());
  }
  return out;
}

std::set<std::string> ConditionCompiler::free_variables(const Literal& l, const std::set<std::string>& bound,
                                                       const Binding& binding) const {
  std::vector<std::string> vars;
  collect_variables(l.form, vars);
  collect_variables(l.other, vars);
  std::set<std::string> out;
  for (const std::string& v : vars) {
    Arg t = arg(lisp::sym(v), binding);
    if (t.variable && !bound.count(t.text)) out.insert(t.text);
  }
  return out;
}

std::vector<ConditionCompiler::Conj> ConditionCompiler::independent_parts(const Conj& conj,
                                                                          const std::set<std::string>& bound,
                                                                          const Binding& binding) const {
  // Components of literals linked by shared unbound variables.
  std::vector<size_t> component(conj.size());
  for (size_t i = 0; i < conj.size(); ++i) component[i] = i;
  std::function<size_t(size_t)> root = [&](size_t i) { return component[i] == i ? i : component[i] = root(component[i]); };
  std::map<std::string, size_t> first_use;
  for (size_t i = 0; i < conj.size(); ++i)
    for (const std::string& v : free_variables(conj[i], bound, binding)) {
      auto [it, added] = first_use.emplace(v, i);
      if (!added) component[root(i)] = root(it->second);
    }
  std::map<size_t, Conj> parts;
  for (size_t i = 0; i < conj.size(); ++i) parts[root(i)].push_back(conj[i]);
  std::vector<Conj> out;
  for (auto& [r, part] : parts) out.push_back(std::move(part));
  return out;
}

// A conjunction with nested negations, not (P and (not B)), rewritten exactly:
//  - parts that share no unbound variable are negated apart: not (A and B) = not A or not B;
//  - static facts over unbound variables are solved now: one conjunct per solution;
//  - a state-variable fluent whose key always holds one value is bound, the rest negated.
// nullopt when none applies (the caller keeps the stricter exclusion and reports it).
std::optional<std::vector<Clause>> ConditionCompiler::negate_nested(const Conj& conj, SourceLoc loc,
                                                                    const std::set<std::string>& bound,
                                                                    const Binding& binding, const Clause& context) {
  if (auto apart = negate_apart(conj, loc, bound, binding, context)) return apart;
  if (auto counted = negate_at_most_one(conj, loc, bound, binding, context)) return counted;
  // Static facts over unbound variables: for every solution, the rest is false.
  Conj rest;
  std::vector<Pattern> statics;
  for (const Literal& l : conj) {
    if (l.kind == Literal::Kind::Atom && !may_change(l.form, binding) && !free_variables(l, bound, binding).empty() &&
        !names_record(l.form, conj, binding)) {
      Pattern p{predicate_text(l.form), {}, true, l.loc};
      for (Value x : ListRange(lisp::cdr(l.form))) p.args.push_back(arg(x, binding));
      statics.push_back(std::move(p));
    } else {
      rest.push_back(l);
    }
  }
  if (!statics.empty()) {
    auto joined = solve_statics(statics, {});
    if (!joined || joined->size() > kMaxStaticSolutions) return std::nullopt;
    const Solutions& solutions = *joined;
    if (rest.empty()) return solutions.empty() ? std::vector<Clause>{Clause{}} : std::vector<Clause>{};
    // For every solution the rest is false. A solution with several ways out is one
    // disjunction; their product is multiplied out while small, else kept as checks (each
    // a helper task), which stays exact where multiplying out would reach the cap.
    Clause common;
    std::vector<std::vector<Clause>> disjunctions;
    size_t product = 1;
    for (const auto& solution : solutions) {
      if (ticker_ != nullptr) ticker_->poll();
      Binding b = binding;
      for (const auto& [v, value] : solution) b[v] = Arg{false, value};  // constants now, not bound variables
      std::vector<Clause> ways = negate_rest(rest, loc, bound, b, context);
      if (ways.empty()) return std::vector<Clause>{};  // the rest always holds here: so does the condition
      if (std::any_of(ways.begin(), ways.end(), [](const Clause& w) { return w.trivial(); })) continue;
      if (ways.size() == 1) {
        common.merge(ways.front());
        continue;
      }
      product = std::min(product * ways.size(), kMaxAlternatives + 1);
      disjunctions.push_back(std::move(ways));
    }
    if (product > kMaxMultipliedOut && checks_allowed_) {
      common.checks.insert(common.checks.end(), disjunctions.begin(), disjunctions.end());
      return std::vector<Clause>{std::move(common)};
    }
    std::vector<Clause> result{std::move(common)};
    for (const auto& ways : disjunctions) result = conjoin(result, ways);
    if (product > kMaxAlternatives)
      report_.approximated(Construct::Negation, loc,
                           fmt::format("a negation has more than {} ways to be false: the rest are left out (stricter "
                                       "than SHOP's)",
                                       kMaxAlternatives));
    return result;
  }
  if (auto keyed = negate_state_variables(conj, loc, bound, binding, context)) return keyed;
  return negate_per_candidate(conj, loc, bound, binding, context);
}

std::optional<std::pair<std::string, std::set<std::string>>> ConditionCompiler::fewest_candidates(
    const Conj& conj, const std::set<std::string>& bound, const Binding& binding) const {
  std::map<std::string, std::set<std::string>> candidates;
  for (const Literal& l : conj) {
    if (l.kind != Literal::Kind::Atom) continue;
    std::vector<Arg> args;
    for (Value x : ListRange(lisp::cdr(l.form))) args.push_back(arg(x, binding));
    // A record atom's individual names the record, not an object; its other arguments take
    // what facts of the slot predicate hold there ((hasPhysicalEntity ?on ?object)).
    std::set<std::string> individuals;
    if (names_record(l.form, conj, binding))
      for (size_t p = 0; p < args.size(); ++p)
        if (args[p].variable && analysis_.is_record_slot({predicate_text(l.form), p + 1, args.size()}))
          individuals.insert(args[p].text);
    values_->narrow(candidates, predicate_text(l.form), args,
                    [&](const std::string& v) { return bound.count(v) == 0 && individuals.count(v) == 0; });
  }
  std::optional<std::pair<std::string, std::set<std::string>>> best;
  for (auto& [v, set] : candidates)
    if (!best || set.size() < best->second.size()) best.emplace(v, std::move(set));
  return best;
}


// not (exists ?x. P(?x)), where ?x has finitely many candidates c (ArgumentValues): P(c) is
// false for each. Every candidate's ways out are one disjunction, with ?x now a constant,
// so a fluent that ?x keys becomes a state variable read with a known key.
std::optional<std::vector<Clause>> ConditionCompiler::negate_per_candidate(const Conj& conj, SourceLoc loc,
                                                                           const std::set<std::string>& bound,
                                                                           const Binding& binding,
                                                                           const Clause& context) {
  if (values_ == nullptr) return std::nullopt;
  auto best = fewest_candidates(conj, bound, binding);
  if (!best) return std::nullopt;
  auto& [variable, candidates] = *best;
  if (candidates.erase(std::string(kNewObject)) != 0) {
    if (!new_objects_) return std::nullopt;
    for (const std::string& c : new_objects_()) candidates.insert(c);
  }
  if (candidates.size() > kMaxStaticSolutions) return std::nullopt;
  std::vector<std::vector<Clause>> per_candidate;
  size_t product = 1;
  for (const std::string& c : candidates) {
    if (ticker_ != nullptr) ticker_->poll();
    Binding b = binding;
    b[variable] = Arg{false, c};
    std::vector<Clause> ways = negate_rest(conj, loc, bound, b, context);
    if (ways.empty()) return std::vector<Clause>{};  // P(c) always holds: so does the condition
    if (std::any_of(ways.begin(), ways.end(), [](const Clause& w) { return w.trivial(); })) continue;
    product = std::min(product * ways.size(), kMaxAlternatives + 1);
    per_candidate.push_back(std::move(ways));
  }
  if (product <= kMaxMultipliedOut) {
    std::vector<Clause> result{Clause{}};
    for (const auto& ways : per_candidate) result = conjoin(result, ways);
    return result;
  }
  if (!checks_allowed_) return std::nullopt;
  Clause all;
  all.checks = std::move(per_candidate);
  return std::vector<Clause>{std::move(all)};
}

namespace {

// Renames variables throughout a clause (its patterns, restrictions and exclusions).
void rename_variables(Clause& c, const std::map<std::string, Arg>& names) {
  if (names.empty()) return;
  auto arg_of = [&](const Arg& a) {
    auto it = a.variable ? names.find(a.text) : names.end();
    return it == names.end() ? a : it->second;
  };
  auto name_of = [&](const std::string& v) { return arg_of(Arg{true, v}).text; };
  for (Pattern& p : c.pre)
    for (Arg& a : p.args) a = arg_of(a);
  auto rekey = [&](std::map<std::string, std::set<std::string>>& m) {
    std::map<std::string, std::set<std::string>> out;
    for (auto& [v, set] : m) out[name_of(v)].insert(set.begin(), set.end());
    m = std::move(out);
  };
  rekey(c.values);
  rekey(c.not_values);
  for (auto& [x, y] : c.different) x = arg_of(x), y = arg_of(y);
  for (Exclusion& e : c.exclusions) {
    for (Arg& a : e.pattern.args) a = arg_of(a);
    std::set<std::string> free;
    for (const std::string& v : e.free) free.insert(name_of(v));
    e.free = std::move(free);
    std::map<std::string, std::string> when;
    for (const auto& [v, value] : e.when) when[name_of(v)] = value;
    e.when = std::move(when);
  }
  std::map<std::string, Arg> binding;
  for (const auto& [v, t] : c.binding) binding[name_of(v)] = arg_of(t);
  c.binding = std::move(binding);
  for (auto& check : c.checks)
    for (Clause& alternative : check) rename_variables(alternative, names);
}

}  // namespace

std::optional<std::vector<Clause>> ConditionCompiler::held_record_tests(const Conj& conj, const Binding& binding,
                                                                        const std::set<std::string>& bound,
                                                                        const Clause& held,
                                                                        const Clause& context) const {
  std::vector<Clause> result{Clause{}};
  for (const Literal& l : conj) {
    if (l.kind != Literal::Kind::Atom) return std::nullopt;
    std::string individual;
    for (Value x : ListRange(lisp::cdr(l.form))) {
      Arg t = arg(x, binding);
      if (t.variable && held.individual_pre.count(t.text)) individual = t.text;
    }
    if (individual.empty()) return std::nullopt;
    auto tests = attribute_equals(l.form, individual, binding, bound, context);
    if (!tests) return std::nullopt;
    result = conjoin(result, *tests);
  }
  return result;
}

// not (F(k, w) and R(w)) where at most one fluent F(k, .) holds at a time (a state
// variable keyed by k) is "no F(k, .) holds, or F(k, w) holds and R(w) is false"; when a
// fluent is always present for k, only the second. The fluent is bound, the rest of the
// condition negated with w known (its nested negations (not B) become B).
std::optional<std::vector<Clause>> ConditionCompiler::negate_state_variables(const Conj& conj, SourceLoc loc,
                                                                             const std::set<std::string>& bound,
                                                                             const Binding& binding,
                                                                             const Clause& context,
                                                                             bool joins_only) {
  Conj positive;
  std::vector<const Literal*> nested;
  for (const Literal& l : conj) {
    if (l.kind == Literal::Kind::Not) nested.push_back(&l);
    else positive.push_back(l);
  }
  if (positive.empty()) return std::nullopt;
  bool unknown_key = false;
  // The state variable a precondition pattern reads with a known key, or nullptr.
  auto keyed = [&](const Pattern& p) -> const DomainAnalysis::StateVariableKey* {
    if (p.is_static) return nullptr;
    for (size_t k = 0; k < analysis_.kinds().size(); ++k) {
      if (analysis_.kinds()[k].name != p.predicate) continue;
      for (const auto& sv : analysis_.state_variables()) {
        if (sv.kind != k) continue;
        const Arg& key = p.args[sv.position - 1];
        if (!key.variable || bound.count(key.text)) return &sv;
      }
    }
    return nullptr;
  };
  // True when a fluent of `sv` holds for the pattern's key at every moment.
  auto always_held = [&](const Pattern& p, const DomainAnalysis::StateVariableKey& sv) {
    if (sv.always_present.empty()) return false;
    const Arg& key = p.args[sv.position - 1];
    if (!key.variable) return sv.always_present.count(key.text) != 0;
    auto known = context.values.find(key.text);
    bool within = known != context.values.end() &&
                  std::includes(sv.always_present.begin(), sv.always_present.end(), known->second.begin(),
                                known->second.end());
    unknown_key |= !within;
    return true;
  };
  const auto clauses = resolve(positive, bound, binding, &context);
  // Only a join of several fluents gains from this; one fluent is excluded exactly.
  if (joins_only && std::none_of(clauses.begin(), clauses.end(), [](const Clause& c) {
        return std::count_if(c.pre.begin(), c.pre.end(), [](const Pattern& p) { return !p.is_static; }) > 1;
      }))
    return std::nullopt;
  bool any = false;
  for (const Clause& c : clauses)
    any |= std::any_of(c.pre.begin(), c.pre.end(), [&](const Pattern& p) { return keyed(p) != nullptr; });
  if (!any) return std::nullopt;
  std::vector<Clause> result{Clause{}};
  for (const Clause& c : clauses) {
    Clause held, rest = c;
    rest.pre.clear();
    rest.individual_pre.clear();
    std::vector<Clause> ways_out;  // any one makes the conjunction false
    std::map<size_t, std::pair<bool, size_t>> moved;  // c.pre index -> (held?, new index)
    std::map<std::string, Arg> renamed;  // the held fluents' free variables -> fresh ones
    std::vector<Clause> value_tests;
    for (size_t j = 0; j < c.pre.size(); ++j) {
      const Pattern& p = c.pre[j];
      const auto* sv = keyed(p);
      if (sv == nullptr) {
        moved[j] = {false, rest.pre.size()};
        rest.pre.push_back(p);
        continue;
      }
      moved[j] = {true, held.pre.size()};
      // The fluent is bound with fresh variables; what the pattern required of its values
      // (a constant, a known variable, a value shared with another argument) is a test whose
      // failure is one way out.
      Pattern read = p;
      for (size_t i = 0; i < read.args.size(); ++i) {
        if (i + 1 == sv->position) continue;
        Arg& a = read.args[i];
        Arg value{true, fresh("VALUE")};
        if (a.variable && !bound.count(a.text) && !renamed.count(a.text)) {
          // The negation's own variable: renamed apart, so that it cannot capture a
          // variable of the same name in the schema (SHOP branches reuse names).
          renamed[a.text] = value;
          a = value;
          continue;
        }
        Clause d;
        if (!a.variable) d.not_values[value.text].insert(a.text);
        else d.different.emplace_back(value, renamed.count(a.text) ? renamed.at(a.text) : a);
        value_tests.push_back(std::move(d));
        a = value;
      }
      held.pre.push_back(std::move(read));
      if (always_held(p, *sv)) continue;
      Exclusion absent{p, {}, {}, loc};  // no fluent of this key at all
      for (size_t i = 0; i < absent.pattern.args.size(); ++i)
        if (i + 1 != sv->position) {
          absent.pattern.args[i] = Arg{true, fresh("ANY")};
          absent.free.insert(absent.pattern.args[i].text);
        }
      Clause d;
      d.exclusions.push_back(std::move(absent));
      ways_out.push_back(std::move(d));
    }
    if (held.pre.empty()) {  // this alternative reads no state variable: exclude it as before
      result = conjoin(result, exclude(c, loc, bound));
      if (result.empty()) break;
      continue;
    }
    for (const auto& [v, i] : c.individual_pre) {
      auto [in_held, j] = moved.at(i);
      (in_held ? held : rest).individual_pre[v] = j;
    }
    // The negation's bindings stay inside it: they name its own variables, which the
    // schema may use for something else.
    Binding inside = c.binding;
    for (const auto& [from, to] : renamed) inside[from] = to;
    rename_variables(rest, renamed);
    std::set<std::string> known = bound;
    for (const Pattern& p : held.pre)
      for (const std::string& v : arg_variables(p.args)) known.insert(v);
    for (const auto& [v, i] : c.individual_pre) known.insert(v);
    std::vector<Clause> rest_false = value_tests;
    if (!rest.trivial()) {
      auto r = exclude(rest, loc, known);
      rest_false.insert(rest_false.end(), r.begin(), r.end());
    }
    Clause ctx = context;
    ctx.merge(held);
    for (const Literal* n : nested)
      for (const Conj& g : flatten_settled(n->form, n->loc, known, inside, false)) {
        // (not (Instance Carry ?p)) of a held record ?p: a test of the record's values.
        if (auto tests = held_record_tests(g, inside, known, held, ctx)) {
          rest_false.insert(rest_false.end(), tests->begin(), tests->end());
          continue;
        }
        for (Clause& r : resolve(g, known, inside, &ctx)) {
          r.binding.clear();
          rest_false.push_back(std::move(r));
        }
      }
    for (const Clause& d : rest_false) {
      Clause a = held;
      a.merge(d);
      ways_out.push_back(std::move(a));
    }
    result = conjoin(result, ways_out);
    if (result.empty()) break;
  }
  if (unknown_key)
    report_.approximated(Construct::Negation, loc,
                         "a negated state-variable fluent is read as bound to the value its key holds; a key "
                         "without a fluent makes the translation stricter than SHOP's");
  return result;
}

std::optional<ConditionCompiler::Solutions> ConditionCompiler::solve_statics(
    const std::vector<Pattern>& statics, const std::map<std::string, std::set<std::string>>& values) const {
  Solutions out{{}};
  for (const Pattern& s : statics) {
    Solutions next;
    for (const auto& sol : out)
      for (const GroundAtom& g : analysis_.plain_facts()) {
        if (ticker_ != nullptr) ticker_->tick();
        if (g.predicate != s.predicate || g.args.size() != s.args.size()) continue;
        auto ext = sol;
        bool ok = true;
        for (size_t q = 0; q < s.args.size() && ok; ++q) {
          if (!s.args[q].variable) ok = s.args[q].text == g.args[q];
          else if (auto [it, added] = ext.emplace(s.args[q].text, g.args[q]); !added) ok = it->second == g.args[q];
          auto vr = values.find(s.args[q].text);
          if (ok && s.args[q].variable && vr != values.end()) ok = vr->second.count(g.args[q]) != 0;
        }
        if (!ok) continue;
        // A partial join may be larger than the result; it is what costs time and memory.
        if (next.size() == kMaxJoinRows) return std::nullopt;
        next.push_back(std::move(ext));
      }
    out = std::move(next);
  }
  return out;
}

std::vector<Clause> ConditionCompiler::exclude(const Clause& positive, SourceLoc loc,
                                               const std::set<std::string>& bound, bool* exploded) {
  std::vector<Clause> out;  // a disjunction: any of these makes `positive` false
  // Bound variables the positive side equated with a constant (a class constant) make the
  // exclusions conditional; equated with each other, their difference is one way out.
  std::map<std::string, std::string> when;
  for (const auto& [var, term] : positive.binding) {
    if (!bound.count(var)) continue;
    Arg root = positive.resolve(var);
    if (!root.variable) when[var] = root.text;
    else if (root.text != var && bound.count(root.text)) {
      Clause c;
      c.different.emplace_back(Arg{true, var}, root);
      out.push_back(std::move(c));
    }
  }
  if (!positive.different.empty() || !positive.not_values.empty() || !positive.exclusions.empty())
    report_.approximated(Construct::Negation, loc,
                         "a negated condition's inequalities are left out (the translation is stricter than SHOP's)");
  std::map<std::string, std::set<std::string>> free_values;
  for (const auto& [v, set] : positive.values) {
    if (bound.count(v)) {
      Clause c;
      c.not_values[v] = set;
      out.push_back(std::move(c));
    } else {
      free_values[v] = set;
    }
  }
  if (std::any_of(free_values.begin(), free_values.end(), [](const auto& e) { return e.second.empty(); })) {
    out.push_back(Clause{});  // the positive side has no solution: its negation holds
    return out;
  }
  // Parts that share no unbound variable are negated apart, exactly: not (A and B) is
  // (not A) or (not B), so their ways out add up instead of multiplying.
  std::vector<size_t> part(positive.pre.size());
  for (size_t i = 0; i < part.size(); ++i) part[i] = i;
  std::function<size_t(size_t)> root = [&](size_t i) { return part[i] == i ? i : root(part[i]); };
  std::map<std::string, size_t> first_use;
  for (size_t i = 0; i < positive.pre.size(); ++i)
    for (const std::string& v : arg_variables(positive.pre[i].args)) {
      if (bound.count(v)) continue;
      auto [it, added] = first_use.emplace(v, i);
      if (!added) part[root(i)] = root(it->second);
    }
  std::map<size_t, std::vector<Pattern>> parts;
  for (size_t i = 0; i < positive.pre.size(); ++i) parts[root(i)].push_back(positive.pre[i]);
  if (parts.empty()) parts[0] = {};
  for (const auto& [r, patterns] : parts) {
    std::map<std::string, std::set<std::string>> values;
    for (const auto& [v, set] : free_values) {
      auto it = first_use.find(v);
      if (it != first_use.end() && root(it->second) == r) values[v] = set;
    }
    std::vector<Clause> ways = exclude_part(patterns, values, when, loc, bound, exploded);
    out.insert(out.end(), ways.begin(), ways.end());
    if (exploded != nullptr && *exploded) return {};
  }
  return out;
}

std::vector<Clause> ConditionCompiler::too_many_solutions(SourceLoc loc, bool* exploded) {
  if (exploded != nullptr) {
    *exploded = true;  // the caller tries another way
    return {};
  }
  // Leaving solutions out would let CHIMP take plans SHOP2 rejects.
  report_.approximated(Construct::Negation, loc,
                       fmt::format("a negated condition has more than {} static solutions: it is kept as false (the "
                                   "translation is stricter than SHOP's)",
                                   kMaxAlternatives));
  return {};
}

// The ways out of one connected part of a negated condition (see exclude).
std::vector<Clause> ConditionCompiler::exclude_part(const std::vector<Pattern>& patterns,
                                                    const std::map<std::string, std::set<std::string>>& free_values,
                                                    const std::map<std::string, std::string>& when, SourceLoc loc,
                                                    const std::set<std::string>& bound, bool* exploded) {
  std::vector<Clause> out;
  std::vector<Pattern> fluents, statics;
  for (const Pattern& p : patterns) (p.is_static ? statics : fluents).push_back(p);
  if (fluents.empty() && statics.empty()) return out;
  if (fluents.empty()) {
    auto joined = solve_statics(statics, free_values);
    if (!joined || joined->size() > kMaxAlternatives) return too_many_solutions(loc, exploded);
    const Solutions& solutions = *joined;
    std::set<std::string> bound_vars;
    for (const Pattern& s : statics)
      for (const std::string& v : arg_variables(s.args))
        if (bound.count(v)) bound_vars.insert(v);
    if (solutions.empty()) {
      out.push_back(Clause{});
    } else if (bound_vars.size() == 1) {
      Clause c;
      for (const auto& sol : solutions) c.not_values[*bound_vars.begin()].insert(sol.at(*bound_vars.begin()));
      out.push_back(std::move(c));
    } else if (!bound_vars.empty() && statics.size() == 1) {
      Clause c;
      Exclusion e{statics[0], {}, when, loc};
      for (const std::string& v : arg_variables(statics[0].args))
        if (!bound.count(v)) e.free.insert(v);
      c.exclusions.push_back(std::move(e));
      out.push_back(std::move(c));
    } else if (!bound_vars.empty()) {
      report_.approximated(Construct::Negation, loc,
                           "a negated join of static facts over several bound variables is left out (the "
                           "translation is more permissive)");
      out.push_back(Clause{});
    }
    return out;
  }
  // not (exists σ: S(σ) and F1(σ) and ... Fk(σ)) = for every solution σ of the static facts
  // S, one of the fluents Fi(σ) is absent. Exact when the fluents share no variable that
  // the static solutions leave free; otherwise "absent" is stronger than SHOP's meaning.
  std::set<std::string> fluent_vars;
  for (const Pattern& f : fluents)
    for (const std::string& v : arg_variables(f.args)) fluent_vars.insert(v);
  std::map<std::string, std::set<std::string>> enumerate;
  for (const auto& [v, set] : free_values)
    if (fluent_vars.count(v)) enumerate[v] = set;
  // Static facts linked to the fluents through unbound variables, transitively: a chain
  // (placing area -> manipulation area -> pre-manipulation area) ties a fluent's argument
  // to a bound variable at its far end, which makes the exclusion conditional on it.
  std::vector<Pattern> related;
  std::set<std::string> linked;
  for (const std::string& v : fluent_vars)
    if (!bound.count(v)) linked.insert(v);
  std::vector<bool> taken(statics.size(), false);
  for (bool grew = true; grew;) {
    grew = false;
    for (size_t i = 0; i < statics.size(); ++i) {
      if (taken[i]) continue;
      auto sv = arg_variables(statics[i].args);
      if (std::none_of(sv.begin(), sv.end(), [&](const std::string& v) { return linked.count(v) != 0; })) continue;
      taken[i] = grew = true;
      related.push_back(statics[i]);
      for (const std::string& v : sv)
        if (!bound.count(v)) linked.insert(v);
    }
  }
  // One fluent's exclusion under a solution of the static facts.
  auto excluded = [&](const Pattern& f, const std::map<std::string, std::string>& sol) {
    Exclusion e{f, {}, when, loc};
    for (Arg& a : e.pattern.args) {
      if (!a.variable) continue;
      auto it = sol.find(a.text);
      if (it != sol.end() && !bound.count(a.text)) a = Arg{false, it->second};
    }
    for (const auto& [v, value] : sol)
      if (bound.count(v)) e.when[v] = value;
    for (const Arg& a : e.pattern.args)
      if (a.variable && !bound.count(a.text)) e.free.insert(a.text);
    Clause c;
    c.exclusions.push_back(std::move(e));
    return c;
  };
  // Too many solutions to state one by one: any of the fluents absent for every argument is
  // a way out under every solution (stricter than SHOP's meaning, but never false).
  auto absent_everywhere = [&](const std::vector<Pattern>& ways_out, std::vector<Clause> ways) {
    if (exploded != nullptr) {
      *exploded = true;  // the caller tries another way
      return std::vector<Clause>{};
    }
    report_.approximated(Construct::Negation, loc,
                         fmt::format("a negated condition has more than {} static solutions: kept as 'one of its "
                                     "fluents is absent for any argument' (stricter than SHOP's)",
                                     kMaxAlternatives));
    for (const Pattern& f : ways_out) ways.push_back(excluded(f, {}));
    return ways;
  };
  auto joined = related.empty() ? std::optional<Solutions>{Solutions{{}}} : solve_statics(related, enumerate);
  if (!joined || joined->size() > kMaxAlternatives) return absent_everywhere(fluents, {});
  Solutions solutions = std::move(*joined);
  for (const auto& [v, set] : enumerate) {  // restricted variables the static facts leave open
    std::vector<std::map<std::string, std::string>> next;
    for (const auto& sol : solutions) {
      if (sol.count(v)) {
        next.push_back(sol);
        continue;
      }
      for (const std::string& value : set) {
        auto ext = sol;
        ext[v] = value;
        next.push_back(std::move(ext));
      }
    }
    solutions = std::move(next);
  }
  // A fluent that no solution changes is the same way out under every solution, and
  // "for every solution, X or Y(σ)" is "X, or Y(σ) for every solution": each such fluent
  // is one alternative of its own, and only the others multiply.
  std::set<std::string> solved;
  for (const auto& sol : solutions)
    for (const auto& [v, value] : sol) solved.insert(v);
  std::vector<Pattern> varying;
  for (const Pattern& f : fluents) {
    auto vars = arg_variables(f.args);
    bool common = !solutions.empty() && std::none_of(vars.begin(), vars.end(), [&](const std::string& v) {
      return solved.count(v) != 0;
    });
    if (!common) {
      varying.push_back(f);
      continue;
    }
    out.push_back(excluded(f, solutions.front()));
  }
  // A variable that several fluents share and no solution fixes: "one of them is absent"
  // is then stronger than SHOP's meaning. Every solution binds the same variables.
  std::map<std::string, size_t> uses;
  for (const Pattern& f : fluents) {
    std::set<std::string> open;
    for (const Arg& a : f.args)
      if (a.variable && !bound.count(a.text) && !solved.count(a.text)) open.insert(a.text);
    for (const std::string& v : open) ++uses[v];
  }
  bool shared = std::any_of(uses.begin(), uses.end(), [](const auto& u) {
    return u.second > 1 && u.first.rfind("?ANY_", 0) != 0;
  });
  std::vector<Clause> all{Clause{}};  // conjunction over the solutions, as alternatives
  if (varying.empty() && !solutions.empty()) all.clear();
  for (size_t k = 0; k < solutions.size() && !varying.empty(); ++k) {
    std::vector<Clause> one_absent;
    for (const Pattern& f : varying) one_absent.push_back(excluded(f, solutions[k]));
    all = conjoin(all, one_absent);
    // Leaving the other solutions out would let CHIMP take plans SHOP2 rejects.
    if (all.size() >= kMaxAlternatives) return absent_everywhere(varying, std::move(out));
  }
  if (shared && exploded != nullptr) {
    *exploded = true;  // the caller tries an exact way first (per candidate of the shared variable)
    return {};
  }
  if (shared)
    report_.approximated(Construct::Negation, loc,
                         "a negated join of several fluents is kept as 'one of them is absent' (stricter than SHOP's)");
  out.insert(out.end(), all.begin(), all.end());
  return out;
}

}  // namespace sc::translators
