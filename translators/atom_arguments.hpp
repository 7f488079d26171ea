#pragma once
// Operators that tasks call with an atom as an argument, logistic's
// `(:task !add-protection (truck-at ?truck ?loc-to))`. CHIMP arguments are constants, so each
// such call calls a specialisation of the operator for the atom's predicate instead: its head
// takes the atom's arguments in the parameter's place, `(!ADD-PROTECTION__TRUCK-AT ?G-1 ?G-2)`,
// and its body says `(truck-at ?G-1 ?G-2)` wherever the operator said `?g`, so the translation
// sees an ordinary operator (a protection of a known predicate, atoms it adds or deletes).
// Plans map back: a step of the specialisation is the operator's step with the atom rebuilt,
// `(!ADD-PROTECTION (TRUCK-AT TRUCK1 LOC2))`, as SHOP2 writes it (docs/translation.md,
// "Atoms as arguments").
#include <optional>
#include <string>
#include <vector>

#include "shop/model/domain.hpp"

namespace sc::translators {

// One specialisation of an operator to atom arguments.
struct AtomArgumentOperator {
  std::string name;           // the specialisation's name (CHIMP spelling)
  std::string operator_name;  // the operator's (CHIMP spelling)
  // Per parameter of the operator: the predicate (CHIMP spelling) and arity of the atom it
  // takes, or nullopt for an argument passed as it is.
  std::vector<std::optional<std::pair<std::string, size_t>>> parameters;
  [[nodiscard]] size_t arity() const;  // of the specialisation
};

struct AtomArgumentDomain {
  shop::Domain domain;  // specialisations added (after the operators), the calls rewritten
  std::vector<AtomArgumentOperator> specialised;
  // Operators with atom parameters left out: no task (of the domain or `problem`) calls
  // them other than with atom patterns; true when specialisations stand for them (else
  // no task calls them at all).
  std::vector<std::pair<std::string, bool>> left_out;
};

// The domain with every call of an operator whose argument is an atom pattern `(p t...)`
// (p a symbol, each t a variable or a constant) rewritten to call the specialisation for
// those predicates. A parameter the operator's head does not name by a variable is not
// specialised. `problem` (may be null) is only read to tell whether a generic operator is
// still called.
AtomArgumentDomain with_atom_arguments_spread(const shop::Domain& domain, const shop::Problem* problem);

// The SHOP2 step of a specialisation's step (arguments beyond its arity already cut):
// the operator's name with the atoms rebuilt, e.g. "(TRUCK-AT TRUCK1 LOC2)".
std::pair<std::string, std::vector<std::string>> shop_step(const AtomArgumentOperator& op,
                                                           const std::vector<std::string>& args);

}  // namespace sc::translators
