#include "shop/causal/bookkeeping.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include "support/ascii.hpp"

namespace sc::shop {

namespace {

using lisp::ListRange;

bool is_variable(Value v) { return v.is_symbol() && !v.is_nil() && lisp::symbol_info(v).variable; }

bool is_call_of(Value form, SymbolId p) { return form.is_cons() && lisp::car(form).is_symbol() && lisp::car(form).as_symbol() == p; }

// How many (P ...) lists occur anywhere in a form.
size_t mentions(Value form, SymbolId p) {
  if (!form.is_cons()) return 0;
  size_t n = is_call_of(form, p) ? 1 : 0;
  for (Value v = form; v.is_cons(); v = lisp::cdr(v)) n += mentions(lisp::car(v), p);
  return n;
}

// The top-level items of a precondition (a goal list or (and ...)), delete or add list.
std::vector<Value> top_level(Value form) {
  if (!form.is_cons()) return {};
  if (lisp::car(form).is_symbol()) {
    if (lisp::symbol_name(lisp::car(form)) == "AND") return lisp::to_vector(lisp::cdr(form));
    return {form};
  }
  return lisp::to_vector(form);
}

// Top-level P atoms of a form, or nullopt when P occurs below the top level too.
std::optional<std::vector<Value>> top_atoms(Value form, SymbolId p) {
  std::vector<Value> atoms;
  for (Value item : top_level(form))
    if (is_call_of(item, p)) atoms.push_back(item);
  if (mentions(form, p) != atoms.size()) return std::nullopt;
  return atoms;
}

void variables_of(Value form, std::set<SymbolId>& out) {
  if (is_variable(form)) out.insert(form.as_symbol());
  for (Value v = form; v.is_cons(); v = lisp::cdr(v)) variables_of(lisp::car(v), out);
}

// Does one of `vars` occur in `form` outside P atoms, assign forms and axiom calls?
bool leaks(Value form, SymbolId p, const std::set<SymbolId>& vars, const std::set<SymbolId>& axioms) {
  if (is_variable(form)) return vars.count(form.as_symbol()) != 0;
  if (!form.is_cons()) return false;
  Value head = lisp::car(form);
  if (head.is_symbol() && !head.is_nil()) {
    SymbolId s = head.as_symbol();
    if (s == p || axioms.count(s) != 0 || lisp::symbol_name(head) == "ASSIGN") return false;
  }
  for (Value v = form; v.is_cons(); v = lisp::cdr(v))
    if (leaks(lisp::car(v), p, vars, axioms)) return true;
  return false;
}

bool is_bookkeeping(const Domain& domain, const std::vector<const Operator*>& operators, SymbolId p,
                    const std::set<SymbolId>& axioms) {
  for (const auto& axiom : domain.axioms)
    for (const auto& branch : axiom.branches)
      if (mentions(branch.precondition, p) != 0) return false;
  for (const Operator* o : operators) {
    const Operator& op = *o;
    if (mentions(op.precondition, p) + mentions(op.delete_list, p) + mentions(op.add_list, p) + mentions(op.effect, p) == 0)
      continue;
    if (op.pddl_action) return false;
    auto reads = top_atoms(op.precondition, p);
    auto dels = top_atoms(op.delete_list, p);
    auto adds = top_atoms(op.add_list, p);
    if (!reads || !dels || !adds || reads->size() != 1 || dels->size() != 1 || adds->size() != 1) return false;
    if (!lisp::equal(reads->front(), dels->front())) return false;
    for (Value arg : ListRange(lisp::cdr(reads->front())))
      if (!is_variable(arg)) return false;
    std::set<SymbolId> vars, head;
    variables_of(reads->front(), vars);
    variables_of(adds->front(), vars);
    variables_of(op.head, head);
    if (std::any_of(vars.begin(), vars.end(), [&](SymbolId v) { return head.count(v) != 0; })) return false;
    if (leaks(op.precondition, p, vars, axioms) || leaks(op.delete_list, p, vars, axioms) ||
        leaks(op.add_list, p, vars, axioms))
      return false;
  }
  return true;
}

}  // namespace

std::set<std::string> bookkeeping_predicates(const Domain& domain, const std::set<std::string>& used) {
  std::set<SymbolId> axioms;
  for (const auto& axiom : domain.axioms) axioms.insert(axiom.name());
  std::set<std::string> used_names;
  for (const auto& name : used) used_names.insert(ascii_upper(name));
  std::vector<const Operator*> operators;
  for (const auto& op : domain.operators)
    if (used_names.empty() || used_names.count(ascii_upper(lisp::SymbolTable::global().name(op.name()))) != 0)
      operators.push_back(&op);
  std::set<SymbolId> candidates;
  for (const Operator* o : operators) {
    const Operator& op = *o;
    std::set<SymbolId> deleted;
    for (Value item : top_level(op.delete_list))
      if (item.is_cons() && lisp::car(item).is_symbol()) deleted.insert(lisp::car(item).as_symbol());
    for (Value item : top_level(op.add_list))
      if (item.is_cons() && lisp::car(item).is_symbol() && deleted.count(lisp::car(item).as_symbol()) != 0)
        candidates.insert(lisp::car(item).as_symbol());
  }
  std::set<std::string> out;
  for (SymbolId p : candidates)
    if (is_bookkeeping(domain, operators, p, axioms)) out.insert(lisp::SymbolTable::global().name(p));
  return out;
}

}  // namespace sc::shop
