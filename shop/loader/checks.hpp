#pragma once
// Static checks of a domain and a problem before planning, so that mistakes SHOP3 would only
// report deep inside a search (or not at all) are reported with file:line:col up front:
// a task that no method or operator defines, a task whose number of arguments matches no
// method or operator of that name, a variable in an operator's add or delete list that
// neither the head, the precondition nor an enclosing forall binds.
#include "shop/model/domain.hpp"

namespace sc::shop {

// Throws sc::Error at the first problem found; task problems inside method bodies are
// printed as warnings (SHOP3 only fails when such a task is expanded).
void check_domain(const Domain& domain);
void check_problem(const Domain& domain, const Problem& problem);

}  // namespace sc::shop
