#pragma once
// CHIMP plans of a translation, read back as plans of the SHOP2 domain: the helper
// operators that check a method's negations (!!NOT1, !!NOT2, ...) or take a new object
// are removed, with their precedences bridged, and operators whose CHIMP head was
// extended by the translation (variables its exclusions compare) keep only the SHOP2
// operator's arguments. New objects keep the pool's names; validate matches them to the
// names SHOP2 makes (docs/validate.md).
#include <string_view>

#include "plan/plan.hpp"
#include "shop/model/domain.hpp"

namespace sc::translators {

// Name prefix of the negation-check helpers, followed by a number.
inline constexpr std::string_view kCheckPrefix = "!!NOT";
// Name prefix of the helper tasks that check one disjunction of a negation per candidate
// (compound: their methods are the ways the negation holds), followed by a number.
inline constexpr std::string_view kEveryPrefix = "!!EVERY";
// The helper that takes a new object from the pool for a fresh name, and its fluent.
inline constexpr std::string_view kNewObjectHelper = "!!NEW_OBJECT";
inline constexpr std::string_view kUnusedObjectFluent = "UNUSED_OBJECT";
// Name prefix of the exclusion resources by which negations are checked (followed by a
// number): they exist only in the translation, so a mapped plan's actions do not name them.
inline constexpr std::string_view kExclusionResourcePrefix = "not";
// Operators the translation adds (negation checks, new objects): no SHOP2 step.
[[nodiscard]] bool is_translation_helper(std::string_view action_name);
[[nodiscard]] bool is_translation_resource(std::string_view resource_name);

plan::Plan to_shop_plan(const plan::Plan& chimp_plan, const shop::Domain& domain);

}  // namespace sc::translators
