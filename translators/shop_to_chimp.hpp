#pragma once
// SHOP2 -> CHIMP translation of the fragment both formalisms share: STRIPS-like operators
// (conjunctions of atoms as preconditions, atom add and delete lists) and methods whose
// branches are conjunctions of atoms with ordered / unordered task lists. What CHIMP cannot
// express is reported, never silently changed:
//  - Lisp evaluation (eval, call, assign), or, not, forall, axioms in preconditions: dropped
//    with a warning (the CHIMP domain is then more permissive than the SHOP domain);
//  - if-then-else branches become alternative methods (SHOP tries branch n+1 only when
//    branch n's precondition fails; CHIMP chooses freely): a warning per method with several
//    guarded branches;
//  - a deleted atom that is not a precondition becomes one (CHIMP closes only preconditions).
// Ordered task lists become Ordering (planning order) plus Before (execution order)
// constraints between consecutive subtasks. Constants in atoms become variables restricted
// with Values, as CHIMP domains write them. A resource map (the post-pass's, see
// plan/resource_map.hpp) adds capacity-1 Resources, ResourceUsages and Duration bounds.
#include <string>
#include <vector>

#include "plan/resource_map.hpp"
#include "shop/model/domain.hpp"

namespace sc::translators {

struct ChimpTranslation {
  std::string domain_text;   // a .ddl file
  std::string problem_text;  // a .pdl file
  std::vector<std::string> warnings;
};

struct TranslationOptions {
  const plan::ResourceMap* resources = nullptr;  // optional
  int64_t milliseconds_per_duration_unit = 1000;  // map durations are in seconds
};

// Throws sc::Error (with the location of the offending form) for SHOP forms that are not
// well-formed; everything well-formed but untranslatable is a warning.
ChimpTranslation translate_shop_to_chimp(const shop::Domain& domain, const shop::Problem& problem,
                                         const TranslationOptions& options = {});

}  // namespace sc::translators
