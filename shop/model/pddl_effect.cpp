#include "shop/model/pddl_effect.hpp"

namespace sc::shop {
namespace {

using lisp::Value;

bool named(Value v, const char* name) { return v.is_symbol() && lisp::symbol_name(v) == name; }

Value nth(Value list, size_t n) {
  for (size_t i = 0; i < n && list.is_cons(); ++i) list = lisp::cdr(list);
  return list.is_cons() ? lisp::car(list) : lisp::NIL;
}

void split(Value e, SplitEffect& out) {
  if (!e.is_cons()) {
    if (!e.is_nil()) out.adds.push_back(e);  // not an atom: whoever compiles it reports the error
    return;
  }
  Value head = lisp::car(e);
  if (named(head, "AND")) {
    for (Value cell = lisp::cdr(e); cell.is_cons(); cell = lisp::cdr(cell)) split(lisp::car(cell), out);
  } else if (named(head, "NOT")) {
    out.deletes.push_back(nth(e, 1));
  } else if ((named(head, "FORALL") && lisp::length(e) == 4) || (named(head, "WHEN") && lisp::length(e) == 3)) {
    const bool forall = named(head, "FORALL");
    Value vars = forall ? nth(e, 1) : lisp::NIL;
    Value bounds = nth(e, forall ? 2 : 1);
    SplitEffect inner;
    split(nth(e, forall ? 3 : 2), inner);
    auto quantified = [&](const std::vector<Value>& items) {
      return lisp::list({lisp::sym("FORALL"), vars, bounds, lisp::list_from(items)});
    };
    if (!inner.adds.empty()) out.adds.push_back(quantified(inner.adds));
    if (!inner.deletes.empty()) out.deletes.push_back(quantified(inner.deletes));
  } else {
    out.adds.push_back(e);  // an atom or (:protection a)
  }
}

}  // namespace

SplitEffect split_pddl_effect(Value effect) {
  SplitEffect out;
  split(effect, out);
  return out;
}

}  // namespace sc::shop
