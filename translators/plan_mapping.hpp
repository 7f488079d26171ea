#pragma once
// CHIMP plans of a translation, read back as plans of the SHOP2 domain: the helper
// operators that check a method's negations (!!NOT1, !!NOT2, ...) are removed, with their
// precedences bridged, and operators whose CHIMP head was extended by the translation
// (variables its exclusions compare) keep only the SHOP2 operator's arguments.
#include <string_view>

#include "plan/plan.hpp"
#include "shop/model/domain.hpp"

namespace sc::translators {

// Name prefix of the negation-check helpers, followed by a number.
inline constexpr std::string_view kCheckPrefix = "!!NOT";
[[nodiscard]] bool is_check_helper(std::string_view action_name);

plan::Plan to_shop_plan(const plan::Plan& chimp_plan, const shop::Domain& domain);

}  // namespace sc::translators
