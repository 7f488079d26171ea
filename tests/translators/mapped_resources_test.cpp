// A CHIMP plan of a translation, mapped back to SHOP2, names the execution model's resources
// and not the exclusion resources the translation checks negations with: the comparison draws
// an action's resources as Gantt lanes, and those must be the lanes of the SHOP pipelines.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "plan/execution_model.hpp"
#include "tests/translators/translation_harness.hpp"
#include "translators/plan_mapping.hpp"

namespace {

TEST(MappedResources, OnlyNumberedExclusionNamesAreTranslationResources) {
  using sc::translators::is_translation_resource;
  EXPECT_TRUE(is_translation_resource("not1"));
  EXPECT_TRUE(is_translation_resource("not427"));
  EXPECT_FALSE(is_translation_resource("not"));
  EXPECT_FALSE(is_translation_resource("notes"));
  EXPECT_FALSE(is_translation_resource("not1a"));
  EXPECT_FALSE(is_translation_resource("base"));
}

TEST(MappedResources, TheRestaurantsTranslatedPlanKeepsTheModelsLanesOnly) {
  const std::string dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant/";
  const sc::plan::ExecutionModel model = sc::plan::ExecutionModel::load(dir + "restaurant.model");
  sc::translators::TranslationOptions options;
  options.model = &model;
  sc::testing::Translated t;
  sc::testing::translate_files(t, {dir + "restaurant.lisp", dir + "world.lisp", dir + "serve-coffee-1.lisp"}, "", options);
  // The translation does check negations by exclusion resources (else this test shows nothing).
  ASSERT_NE(t.result.domain_text.find("(Resource not1 "), std::string::npos);
  auto plan = sc::testing::chimp_plan(t, 20);
  ASSERT_TRUE(plan.has_value());
  size_t on_base = 0;
  for (const auto& a : plan->actions) {
    for (const std::string& r : a.resources) EXPECT_FALSE(sc::translators::is_translation_resource(r)) << a.name << " " << r;
    on_base += static_cast<size_t>(std::count(a.resources.begin(), a.resources.end(), "base"));
  }
  EXPECT_GT(on_base, 0U) << "the model's base resource is lost too";
}

}  // namespace
