#pragma once
// A PDDL :effect read as SHOP add and delete lists (SHOP3's extract-adds-and-deletes). The
// SHOP engine applies PDDL actions through it, and the translator reads their effects the
// same way, so both give an action the same meaning.
#include <vector>

#include "lisp/value.hpp"

namespace sc::shop {

struct SplitEffect {
  // Atoms, (:protection a) items and quantified parts (forall vars bounds (items...)), in
  // written order. `and` concatenates, (not a) deletes a, (forall vars bounds e) and
  // (when c e) put e's adds and deletes under the same bounds (a `when` as a forall over no
  // variables with the condition as its bounds); a quantified part inside another stays
  // nested, as SHOP3 leaves it.
  std::vector<lisp::Value> adds, deletes;
};

SplitEffect split_pddl_effect(lisp::Value effect);

}  // namespace sc::shop
