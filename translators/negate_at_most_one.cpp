// not (X(x) and X(y) and x != y), where the two halves are the same condition up to the
// names of their unbound variables: "at most one x has X(x)" (SHOP2 domains write it as the
// negation of a "two different objects" branch, e.g. clear two objects, else clear one).
//
// "No x has X(x)" compiles to exclusions of one fluent pattern (one per solution of the
// static facts). The same exclusions in one group that tolerates one matching fluent say
// "at most one": ChimpWriter gives the group one resource, each matching fluent uses one
// unit of it, the check uses all but one. That counts fluents, not values of x: exact when
// the fluent is a state variable keyed at x (one fluent per x at a time), otherwise
// stricter in states where one x has several such fluents, which is reported.
#include <fmt/format.h>

#include <functional>

#include "translators/condition_compiler.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

// The unbound variables of a literal's terms, resolved.
template <typename ArgOf>
std::set<std::string> unbound_in(Value form, const std::set<std::string>& bound, const ArgOf& arg_of) {
  std::vector<std::string> vars;
  collect_variables(form, vars);
  std::set<std::string> out;
  for (const std::string& v : vars) {
    Arg t = arg_of(lisp::sym(v));
    if (t.variable && !bound.count(t.text)) out.insert(t.text);
  }
  return out;
}

}  // namespace

std::optional<std::vector<Clause>> ConditionCompiler::negate_at_most_one(const Conj& conj, SourceLoc loc,
                                                                       const std::set<std::string>& bound,
                                                                       const Binding& binding, const Clause& context) {
  auto arg_of = [&](Value term) { return arg(term, binding); };
  auto is_free = [&](const Arg& a) { return a.variable && !bound.count(a.text); };
  // The one nested negation must be (not (same x y)) over two unbound variables; the rest atoms.
  const Literal* distinct = nullptr;
  Conj atoms;
  for (const Literal& l : conj) {
    if (l.kind == Literal::Kind::Not && distinct == nullptr) distinct = &l;
    else if (l.kind == Literal::Kind::Atom) atoms.push_back(l);
    else return std::nullopt;
  }
  if (distinct == nullptr) return std::nullopt;
  // An equality axiom such as (:- (same ?x ?x) ()) over two terms.
  Value eq = distinct->form;
  if (!eq.is_cons() || lisp::length(eq) != 3 || analysis_.axiom_role(predicate_text(eq)) != AxiomRole::Equality)
    return std::nullopt;
  const Arg x = arg_of(lisp::car(lisp::cdr(eq))), y = arg_of(lisp::car(lisp::cdr(lisp::cdr(eq))));
  if (!is_free(x) || !is_free(y) || x == y) return std::nullopt;

  // The atoms linked to x and those linked to y, through unbound variables: two halves.
  std::vector<std::set<std::string>> vars;
  for (const Literal& l : atoms) vars.push_back(unbound_in(l.form, bound, arg_of));
  auto half = [&](const std::string& seed) {
    std::set<std::string> reach{seed};
    std::vector<bool> in(atoms.size(), false);
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t i = 0; i < atoms.size(); ++i) {
        if (in[i] || std::none_of(vars[i].begin(), vars[i].end(), [&](const auto& v) { return reach.count(v); }))
          continue;
        in[i] = grew = true;
        reach.insert(vars[i].begin(), vars[i].end());
      }
    }
    return in;
  };
  const std::vector<bool> in_x = half(x.text), in_y = half(y.text);
  Conj xs, ys;
  for (size_t i = 0; i < atoms.size(); ++i) {
    if (in_x[i] == in_y[i]) return std::nullopt;  // shared by both halves, or in neither
    (in_x[i] ? xs : ys).push_back(atoms[i]);
  }
  // Alike up to renaming: unbound variables numbered by first use, x and y the same number.
  auto shape = [&](const Conj& part, const std::string& distinguished) {
    std::map<std::string, size_t> number;
    std::string out;
    for (const Literal& l : part) {
      out += predicate_text(l.form) + "(";
      for (Value t : ListRange(lisp::cdr(l.form))) {
        Arg a = arg_of(t);
        if (!is_free(a)) {
          out += (a.variable ? "=" : "") + a.text + " ";
          continue;
        }
        auto [it, added] = number.try_emplace(a.text, number.size());
        out += fmt::format("${} ", it->second);
      }
      out += ")";
    }
    auto d = number.find(distinguished);
    return fmt::format("{}#{}", out, d == number.end() ? 0 : d->second);
  };
  if (xs.empty() || shape(xs, x.text) != shape(ys, y.text)) return std::nullopt;

  // "No x has X(x)" must be one clause of exclusions of fluents with x free at one position
  // and no bound variable (their filters are then constants, shared by one resource).
  // Ways out without exclusions (tests, such as "?t has no placing area") stay as they are.
  const size_t findings = report_.mark();
  auto give_up = [&] {
    report_.rollback(findings);  // what negating xs reported belongs to the abandoned attempt
    return std::nullopt;
  };
  std::vector<Clause> none = negate_rest(xs, loc, bound, binding, context);
  Clause* counted = nullptr;
  for (Clause& c : none) {
    if (c.exclusions.empty()) continue;
    if (counted != nullptr || !c.pre.empty() || !c.values.empty() || !c.not_values.empty() || !c.different.empty() ||
        !c.checks.empty())
      return give_up();
    counted = &c;
  }
  if (counted == nullptr) return give_up();
  bool keyed = true;
  std::string why;  // why the first fluent that is counted is no state variable keyed at x
  std::map<std::map<std::string, std::string>, size_t> group_of;  // by `when`: one group each
  for (Exclusion& e : counted->exclusions) {
    size_t at = 0;
    for (size_t i = 0; i < e.pattern.args.size(); ++i) {
      const Arg& a = e.pattern.args[i];
      if (a.variable && !e.free.count(a.text)) return give_up();
      if (a == x) at = i + 1;
    }
    if (at == 0 || e.group != 0) return give_up();
    auto [it, added] = group_of.try_emplace(e.when, exclusion_groups_ + 1);
    if (added) ++exclusion_groups_;
    e.group = it->second;
    e.tolerated = 1;
    std::optional<size_t> kind;
    for (size_t k = 0; k < analysis_.kinds().size(); ++k)
      if (analysis_.kinds()[k].name == e.pattern.predicate) kind = k;
    if (kind && analysis_.state_variable(*kind, at) != nullptr) continue;
    if (keyed) why = kind ? analysis_.why_no_state_variable(*kind, at) : e.pattern.predicate + " is no record kind";
    keyed = false;
  }
  // Counting fluents is stricter than SHOP's; a negation per candidate (rule 4) is exact
  // where the variables have few candidates, and is taken when it is exact.
  if (keyed) return none;
  const size_t before = report_.mark();
  auto per_candidate = negate_per_candidate(conj, loc, bound, binding, context);
  if (per_candidate && report_.exact_since(before)) {
    report_.erase(findings, before);  // what the counting attempt reported is abandoned
    return per_candidate;
  }
  report_.rollback(before);
  report_.approximated(Construct::Negation, loc,
                       fmt::format("'at most one {} with ...' counts fluents, not values of {}: stricter than "
                                   "SHOP's where one value holds several such fluents at once ({}; {})",
                                   x.text, x.text, why,
                                   per_candidate ? "the negation per candidate is not exact either"
                                                 : "no negation per candidate applies"));
  return none;
}

}  // namespace sc::translators
