#include "shop/engine/named_symbols.hpp"

#include <vector>

namespace sc::shop {
namespace {

// Every symbol inside `form`; iterative, since forms such as a long state list are deep
// along their cdr.
void collect(Value form, NamedSymbols& out) {
  std::vector<Value> todo{form};
  while (!todo.empty()) {
    Value v = todo.back();
    todo.pop_back();
    while (v.is_cons()) {
      todo.push_back(lisp::car(v));
      v = lisp::cdr(v);
    }
    if (v.is_symbol()) out.insert(v.as_symbol());
  }
}

void collect_branches(const std::vector<Branch>& branches, NamedSymbols& out) {
  for (const Branch& b : branches) {
    collect(b.precondition, out);
    collect(b.task_list, out);
  }
}

}  // namespace

NamedSymbols named_symbols(const Domain& domain, const Problem& problem) {
  NamedSymbols out;
  for (const Operator& op : domain.operators)
    for (Value f : {op.head, op.precondition, op.delete_list, op.add_list, op.cost, op.effect}) collect(f, out);
  for (const Method& m : domain.methods) {
    collect(m.head, out);
    collect_branches(m.branches, out);
  }
  for (const Axiom& a : domain.axioms) {
    collect(a.head, out);
    collect_branches(a.branches, out);
  }
  for (Value atom : problem.state) collect(atom, out);
  collect(problem.tasks, out);
  return out;
}

}  // namespace sc::shop
