#include "translators/pddl_actions.hpp"

#include "shop/model/pddl_effect.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {
namespace {

using lisp::Value;

bool is_forall(Value item) { return head_is(item, "FORALL") && lisp::length(item) == 4; }

// The goals of a SHOP condition as a list: a list of goals, (and g...), or one goal.
void append_goals(Value condition, std::vector<Value>& goals) {
  if (condition.is_nil()) return;
  if (condition.is_cons() && lisp::car(condition).is_cons()) {
    for (Value g = condition; g.is_cons(); g = lisp::cdr(g)) goals.push_back(lisp::car(g));
  } else if (head_is(condition, "AND")) {
    for (Value g = lisp::cdr(condition); g.is_cons(); g = lisp::cdr(g)) append_goals(lisp::car(g), goals);
  } else {
    goals.push_back(condition);
  }
}

// `item` under the quantifiers (vars, goals) of the parts around it, as flat parts.
void flatten(Value item, const std::vector<Value>& vars, const std::vector<Value>& goals, std::vector<Value>& out) {
  if (!is_forall(item)) {
    out.push_back(item);
    return;
  }
  std::vector<Value> inner_vars = vars, inner_goals = goals;
  for (Value v = lisp::car(lisp::cdr(item)); v.is_cons(); v = lisp::cdr(v)) inner_vars.push_back(lisp::car(v));
  append_goals(lisp::car(lisp::cdr(lisp::cdr(item))), inner_goals);
  std::vector<Value> atoms, nested;
  for (Value x = lisp::car(lisp::cdr(lisp::cdr(lisp::cdr(item)))); x.is_cons(); x = lisp::cdr(x))
    (is_forall(lisp::car(x)) ? nested : atoms).push_back(lisp::car(x));
  if (!atoms.empty()) {
    if (inner_vars.empty() && inner_goals.empty()) {
      out.insert(out.end(), atoms.begin(), atoms.end());
    } else {
      out.push_back(lisp::list({lisp::sym("FORALL"), lisp::list_from(inner_vars), lisp::list_from(inner_goals),
                                lisp::list_from(atoms)}));
    }
  }
  for (Value n : nested) flatten(n, inner_vars, inner_goals, out);
}

Value flat_list(const std::vector<Value>& items) {
  std::vector<Value> out;
  for (Value item : items) flatten(item, {}, {}, out);
  return lisp::list_from(out);
}

}  // namespace

shop::Domain with_pddl_actions_as_operators(const shop::Domain& domain) {
  shop::Domain out = domain;
  for (shop::Operator& op : out.operators) {
    if (!op.pddl_action) continue;
    shop::SplitEffect split = shop::split_pddl_effect(op.effect);
    op.delete_list = flat_list(split.deletes);
    op.add_list = flat_list(split.adds);
    op.effect = lisp::NIL;
    op.pddl_action = false;
  }
  return out;
}

}  // namespace sc::translators
