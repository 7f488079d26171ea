// (:first goals...) in a SHOP2 precondition: SHOP takes only the first solution in its
// search order. CHIMP has no search order over bindings, so where the choice that matters
// comes from static facts it is spelled out: one alternative per static solution, in SHOP's
// order, each requiring that the solutions before it fail the remaining tests (like the
// branches of an if-then-else).
//
// SHOP's order over facts that never change (docs/shop3-semantics.md §4.2): an
// atom solved directly under :first meets the facts last-listed first; an atom inside an
// axiom that :first calls is solved with all its answers, which come in listed order.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <functional>
#include <utility>

#include "lisp/printer.hpp"

#include "translators/condition_compiler.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

std::vector<ConditionCompiler::Conj> ConditionCompiler::flatten_first(Value goals, SourceLoc loc) {
  const bool keep_tests = std::exchange(keep_tests_, false);  // first_binding reads atoms, not tests
  std::vector<Conj> alts = flatten(goals, loc);
  keep_tests_ = keep_tests;
  auto approximate = [&](const std::string& why) {
    report_.approximated(Construct::LispCall, loc,
                         fmt::format(":first keeps only SHOP's first binding; CHIMP may choose any ({})", why));
    return alts;
  };
  if (first_bound_ == nullptr) return approximate("not a precondition of its own");
  if (alts.size() != 1) return approximate("its goals have several alternatives");
  const Conj& conj = alts[0];
  const std::set<std::string>& bound = *first_bound_;

  // Variables that axiom heads unify are one variable: the end of its binding chain.
  Binding unified;
  for (const Literal& l : conj)
    if (l.kind == Literal::Kind::Equal && is_variable(l.form) && is_variable(l.other)) {
      Arg a = arg(l.form, unified), b = arg(l.other, unified);
      if (a.text != b.text) unified[a.text] = b;
    }
  auto root = [&](const std::string& v) { return resolve(v, unified).text; };
  auto free_roots = [&](Value form) {
    std::vector<std::string> names;
    collect_variables(form, names);
    std::set<std::string> out;
    for (const std::string& n : names) {
      std::string v = term_text(lisp::sym(n));
      if (!bound.count(v)) out.insert(root(v));
    }
    return out;
  };
  std::set<std::string> bound_roots;
  for (const std::string& v : bound) bound_roots.insert(root(v));
  for (const Literal& l : conj)  // a variable unified with a constant or a bound one is no choice
    if (l.kind == Literal::Kind::Equal && (!is_variable(l.other) || bound_roots.count(root(term_text(l.other)))))
      bound_roots.insert(root(term_text(l.form)));

  // The generator: the first static fact with a free variable (a plain initial fact, not a
  // record), which no earlier literal may mention: earlier fluents would choose first.
  size_t gen = conj.size();
  std::string choice;
  std::set<std::string> seen;
  for (size_t i = 0; i < conj.size() && gen == conj.size(); ++i) {
    const Literal& l = conj[i];
    if (l.kind == Literal::Kind::Equal) continue;
    std::set<std::string> vars = free_roots(l.form);
    for (auto it = vars.begin(); it != vars.end();) it = bound_roots.count(*it) ? vars.erase(it) : std::next(it);
    bool is_static = l.kind == Literal::Kind::Atom && !analysis_.may_change(l.form) &&
                     !analysis_.facts_matching(l.form).empty();
    if (is_static && vars.size() == 1 && !seen.count(*vars.begin())) {
      gen = i;
      choice = *vars.begin();
    }
    if (l.kind != Literal::Kind::Not) seen.insert(vars.begin(), vars.end());
  }
  if (gen == conj.size()) {  // nothing to choose
    report_.exact(Construct::LispCall, loc);
    return alts;
  }
  // Tests: the other literals about the chosen variable. Independent literals may bind
  // other variables; which of their solutions SHOP meets first is up to its state.
  std::vector<const Literal*> tests;
  std::set<std::string> independent_vars;
  for (size_t i = 0; i < conj.size(); ++i) {
    const Literal& l = conj[i];
    if (i == gen || l.kind == Literal::Kind::Equal) continue;
    std::set<std::string> vars = free_roots(l.form);
    if (!vars.count(choice)) {
      if (l.kind != Literal::Kind::Not)
        for (const std::string& v : vars)
          if (!bound_roots.count(v)) independent_vars.insert(v);
      continue;
    }
    if (l.kind != Literal::Kind::Atom && l.kind != Literal::Kind::Not) return approximate("a Lisp test of the choice");
    tests.push_back(&l);
  }

  std::vector<std::string> values;
  size_t position = 0;
  for (Value x : ListRange(lisp::cdr(conj[gen].form))) {
    if (is_variable(x) && root(term_text(x)) == choice) break;
    ++position;
  }
  for (const GroundAtom* g : analysis_.facts_matching(conj[gen].form))
    if (std::find(values.begin(), values.end(), g->args[position]) == values.end()) values.push_back(g->args[position]);
  if (!conj[gen].in_axiom) std::reverse(values.begin(), values.end());
  if (values.size() > kMaxAlternatives) return approximate("too many static solutions");

  // "The tests fail for `value`": their free variables other than the choice are their own.
  std::vector<std::string> gen_names;
  collect_variables(conj[gen].form, gen_names);
  Value choice_symbol = lisp::NIL;
  for (const std::string& n : gen_names)
    if (root(term_text(lisp::sym(n))) == choice) choice_symbol = lisp::sym(n);
  auto tests_fail = [&](const std::string& value) {
    std::vector<Value> failing{lisp::sym("AND")};
    std::map<std::string, Value> names;
    for (const Literal* t : tests) {
      std::vector<std::string> vars;
      collect_variables(t->form, vars);
      for (const std::string& n : vars) {
        std::string v = term_text(lisp::sym(n));
        if (names.count(n) || bound.count(v)) continue;
        if (root(v) == choice) names[n] = lisp::sym(value);
        else if (!independent_vars.count(root(v))) names[n] = lisp::sym(fresh("FIRST"));
      }
      Value form = rename_variables(t->form, names);
      failing.push_back(t->kind == Literal::Kind::Not ? lisp::list({lisp::sym("NOT"), form}) : form);
    }
    return Literal{Literal::Kind::Not, lisp::list_from(failing), lisp::NIL, {}, loc};
  };
  std::vector<Conj> out;
  for (size_t k = 0; k < values.size() && (k == 0 || !tests.empty()); ++k) {
    Conj c = conj;
    c.push_back(Literal{Literal::Kind::Equal, choice_symbol, lisp::sym(values[k]), {}, loc});
    for (size_t j = 0; j < k; ++j) c.push_back(tests_fail(values[j]));
    out.push_back(std::move(c));
  }
  // An independent variable is no choice when nothing reads its binding: every solution
  // gives the same plan, SHOP's first among them. It matters when a test of the choice reads
  // it (the first choice may depend on it), or the rest of the precondition or the schema
  // (its task list, its effects) does.
  std::set<std::string> elsewhere = outside_variables_.value_or(std::set<std::string>{});
  bool found = false;
  std::function<void(Value)> outside = [&](Value form) {
    if (!form.is_cons()) {
      if (is_variable(form)) elsewhere.insert(term_text(form));
      return;
    }
    if (lisp::cdr(form) == goals) {
      found = true;
      return;
    }
    outside(lisp::car(form));
    outside(lisp::cdr(form));
  };
  outside(first_condition_);
  std::vector<std::string> matter;
  for (const std::string& v : independent_vars) {
    bool read = !found || !outside_variables_ || std::any_of(tests.begin(), tests.end(), [&](const Literal* t) {
      return free_roots(t->form).count(v) != 0;
    });
    for (const Literal& l : conj) {
      std::vector<std::string> names;
      collect_variables(l.form, names);
      collect_variables(l.other, names);
      for (const std::string& n : names) {
        std::string w = term_text(lisp::sym(n));
        read |= root(w) == v && elsewhere.count(w) != 0;
      }
    }
    if (read) matter.push_back(v);
  }
  if (matter.empty()) {
    report_.exact(Construct::LispCall, loc);
  } else {
    report_.approximated(Construct::LispCall, loc,
                         fmt::format(":first: the choice of {} follows SHOP's order; {} may bind otherwise in CHIMP, "
                                     "and {} (exact when it has one solution)",
                                     choice, fmt::join(matter, ", "),
                                     found && outside_variables_
                                         ? "a test of the choice, the rest of the precondition or the schema reads them"
                                         : "where they are read is not followed here (an axiom's or a forall's :first)"));
  }
  return out;
}

}  // namespace sc::translators
