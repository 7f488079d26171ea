#pragma once
// Bookkeeping predicates of a SHOP domain: state atoms whose only role is to number fresh
// names, such as the RACE step counter (CNT i) (thesis 3.4.3). Every operator reads, deletes
// and re-adds them, so a causal analysis that counted them would order every step after the
// one before. The rule (docs/postpass.md) for a predicate P:
//   - some operator deletes and adds a P atom;
//   - every operator that mentions P reads exactly one P atom, with variables only, at the
//     top level of its precondition, deletes exactly that atom and adds exactly one P atom,
//     and mentions P nowhere else;
//   - the variables of those P atoms are not in the operator's head and occur elsewhere only
//     inside assign forms and calls of axioms (which make the names), never in a state
//     atom, eval or call;
//   - no axiom mentions P.
// Methods may read P: they choose the plan, the replay does not run them. Likewise only the
// operators a plan uses count when `used` is given (the legacy RACE domain's
// !create_lifted_mug deletes (CNT ?cnt) and adds (CNTN ?cntn), a slip that matters only to
// plans that contain it).
#include <set>
#include <string>

#include "shop/model/domain.hpp"

namespace sc::shop {

// Names as printed (upper-case). `used`: the operator names of the plan as printed, compared
// case-insensitively; empty = every operator of the domain.
std::set<std::string> bookkeeping_predicates(const Domain& domain, const std::set<std::string>& used = {});

}  // namespace sc::shop
