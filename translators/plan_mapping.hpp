#pragma once
// CHIMP plans of a translation, read back as plans of the SHOP2 domain: helper operators
// (names starting with "!!", the method negation checks) are removed, with their
// precedences bridged, and operators whose CHIMP head was extended by the translation
// (variables its exclusions compare) keep only the SHOP2 operator's arguments.
#include "plan/plan.hpp"
#include "shop/model/domain.hpp"

namespace sc::translators {

plan::Plan to_shop_plan(const plan::Plan& chimp_plan, const shop::Domain& domain);

}  // namespace sc::translators
