#include "shop/model/pddl_effect.hpp"

#include "lisp/list_access.hpp"

namespace sc::shop {
namespace {

using lisp::Value;

void split(Value e, SplitEffect& out) {
  if (!e.is_cons()) {
    if (!e.is_nil()) out.adds.push_back(e);  // not an atom: whoever compiles it reports the error
    return;
  }
  Value head = lisp::car(e);
  if (lisp::is_symbol_named(head, "AND")) {
    for (Value cell = lisp::cdr(e); cell.is_cons(); cell = lisp::cdr(cell)) split(lisp::car(cell), out);
  } else if (lisp::is_symbol_named(head, "NOT")) {
    out.deletes.push_back(lisp::nth_or_nil(e, 1));
  } else if ((lisp::is_symbol_named(head, "FORALL") && lisp::length(e) == 4) || (lisp::is_symbol_named(head, "WHEN") && lisp::length(e) == 3)) {
    const bool forall = lisp::is_symbol_named(head, "FORALL");
    Value vars = forall ? lisp::nth_or_nil(e, 1) : lisp::NIL;
    Value bounds = lisp::nth_or_nil(e, forall ? 2 : 1);
    SplitEffect inner;
    split(lisp::nth_or_nil(e, forall ? 3 : 2), inner);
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
