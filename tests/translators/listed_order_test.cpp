// The order in which CHIMP lists a plan's actions is one the plan allows: no action is
// listed before one that must end before it starts. CHIMP lists by earliest start, which
// could break this where actions of no duration share their earliest start; on the
// translated restaurant problems, in both orders of the translation, it holds.
#include <gtest/gtest.h>

#include <string>

#include "tests/translators/translation_harness.hpp"

namespace {

class ListedOrder : public testing::TestWithParam<const char*> {};

TEST_P(ListedOrder, EveryPrecedenceGoesForward) {
  const std::string dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant/";
  for (bool parallel : {false, true}) {
    SCOPED_TRACE(parallel ? "--parallel" : "default order");
    sc::translators::TranslationOptions options;
    options.parallel = parallel;
    sc::testing::Translated t;
    sc::testing::translate_files(t, {dir + "restaurant.lisp", dir + "world.lisp", dir + GetParam() + ".lisp"}, "",
                                 options);
    auto plan = sc::testing::chimp_plan(t, 20, /*with_precedences=*/true);
    ASSERT_TRUE(plan.has_value());
    ASSERT_FALSE(plan->actions.empty());
    for (const auto& [from, to] : plan->precedences)
      EXPECT_LT(from, to) << plan->actions[static_cast<size_t>(from)].name << " must end before "
                          << plan->actions[static_cast<size_t>(to)].name << " starts";
  }
}

INSTANTIATE_TEST_SUITE_P(Restaurant, ListedOrder,
                         testing::Values("serve-coffee-unknown", "serve-coffee-held-blocked", "move-object-1",
                                         "serve-coffee-1", "clear-table-1"),
                         [](const auto& param_info) {
                           std::string name = param_info.param;
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

}  // namespace
