#pragma once
// PDDL :action operators (SHOP3 domains with :action, and HDDL domains) read as SHOP2
// operators with delete and add lists, so that the translation (and its domain analysis,
// which must see every effect to tell fluents from static facts) treats both alike.
#include "shop/model/domain.hpp"

namespace sc::translators {

// The domain with every PDDL action's effect split as the SHOP engine splits it
// (shop/model/pddl_effect.hpp), and quantified parts nested inside others merged into one
// (forall (vars...) (bounds... conditions...) atoms): the translator reads only forall
// effects whose items are atoms. Everything else is unchanged.
shop::Domain with_pddl_actions_as_operators(const shop::Domain& domain);

}  // namespace sc::translators
