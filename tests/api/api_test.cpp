// The library API (include/shopchimp) through its shared library: the restaurant problems
// give their expected plans (domains/shop2/restaurant/expected), bad input and limits end
// in exceptions with their file:line:col, warnings reach the caller instead of stderr, the
// translation planned by CHIMP validates, plans survive JSON.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "shopchimp/shopchimp.hpp"

namespace {

const std::string kRestaurant = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant/";

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

shopchimp::ShopSession restaurant(const std::vector<std::string>& files) {
  shopchimp::ShopSession session;
  for (const auto& f : files) session.load_file(kRestaurant + f);
  return session;
}

TEST(ApiShop, PlansTheExpectedFirstPlanAgainAndAgain) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  EXPECT_EQ(session.problems(), std::vector<std::string>{"SERVE-COFFEE-1"});
  const std::string expected = read(kRestaurant + "expected/serve-coffee-1.plan");
  for (int i = 0; i < 3; ++i) {
    const shopchimp::ShopPlans result = session.plan();
    ASSERT_EQ(result.plans.size(), 1u);
    EXPECT_EQ(shopchimp::plan_to_text(result.plans[0]), expected);
    EXPECT_EQ(result.plans[0].problem, "SERVE-COFFEE-1");
    EXPECT_FALSE(result.plans[0].tree.empty());
    EXPECT_GT(result.expansions, 0u);
  }
}

TEST(ApiShop, ProblemsAfterWorldFileByName) {
  auto session = restaurant({"restaurant.lisp", "world.lisp", "serve-coffee-held-blocked.lisp", "move-object-1.lisp"});
  EXPECT_EQ(session.problems().size(), 2u);
  EXPECT_THROW(session.plan(), shopchimp::Error);  // two problems: which one?
  for (const std::string name : {"serve-coffee-held-blocked", "move-object-1"}) {
    const auto result = session.plan(name);
    ASSERT_EQ(result.plans.size(), 1u) << name;
    EXPECT_EQ(shopchimp::plan_to_text(result.plans[0]), read(kRestaurant + "expected/" + name + ".plan")) << name;
  }
}

TEST(ApiShop, MalformedInputIsAnErrorAtItsPlace) {
  shopchimp::ShopSession session;
  try {
    session.load_text("broken.lisp", "(defdomain d\n  ((:operator (!a) () () ()))\n  (oops");
    FAIL() << "no error";
  } catch (const shopchimp::Error& e) {
    EXPECT_EQ(e.diagnostic().file, "broken.lisp");
    EXPECT_EQ(e.diagnostic().line, 3u);
    EXPECT_GT(e.diagnostic().column, 0u);
    EXPECT_EQ(e.diagnostic().severity, shopchimp::Severity::Error);
    EXPECT_EQ(std::string(e.what()), e.diagnostic().str());
    EXPECT_EQ(std::string(e.what()).rfind("broken.lisp:3:", 0), 0u) << e.what();
  }
}

TEST(ApiShop, UnknownProblemNamesTheDefinedOnes) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  try {
    session.plan("no-such-problem");
    FAIL() << "no error";
  } catch (const shopchimp::Error& e) {
    EXPECT_NE(std::string(e.what()).find("SERVE-COFFEE-1"), std::string::npos) << e.what();
  }
}

TEST(ApiShop, NodeLimitStopsTheSearch) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  shopchimp::ShopOptions options;
  options.limits.nodes = 3;
  EXPECT_THROW(session.plan("", options), shopchimp::LimitReached);
  EXPECT_EQ(session.plan().plans.size(), 1u);  // the session is still usable
}

TEST(ApiShop, LoadingRunsUnderTheLimits) {
  shopchimp::ShopSession session;
  shopchimp::Limits limits;
  limits.time_seconds = 0.2;
  EXPECT_THROW(session.load_text("loop.lisp", "(loop)", limits), shopchimp::LimitReached);
}

TEST(ApiShop, CheckWarningsGoToTheCallerOnce) {
  shopchimp::ShopSession session;
  session.load_text("d.lisp",
                    "(defdomain d ((:operator (!a) () () ())\n"
                    " (:method (m) () ((!a) (undefined-task)))))\n"
                    "(defproblem p d () ((!a)))\n");
  testing::internal::CaptureStderr();
  EXPECT_EQ(session.plan("p").plans.size(), 1u);
  EXPECT_EQ(session.plan("p").plans.size(), 1u);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_EQ(session.warnings().size(), 1u);
  const shopchimp::Diagnostic& w = session.warnings()[0];
  EXPECT_EQ(w.severity, shopchimp::Severity::Warning);
  EXPECT_EQ(w.file, "d.lisp");
  EXPECT_EQ(w.line, 2u);
  EXPECT_NE(w.message.find("UNDEFINED-TASK"), std::string::npos) << w.message;
}

TEST(ApiShop, ValidatesTheExpectedPlanAndRejectsAShortenedOne) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  shopchimp::Plan plan = shopchimp::read_plan_file(kRestaurant + "expected/serve-coffee-1.plan");
  shopchimp::Validation ok = session.validate("", plan);
  EXPECT_TRUE(ok.valid);
  ASSERT_EQ(ok.checked.size(), 1u);
  EXPECT_NE(ok.checked[0].summary.find("18 steps"), std::string::npos) << ok.checked[0].summary;
  plan.actions.pop_back();
  shopchimp::Validation bad = session.validate("", plan);
  EXPECT_FALSE(bad.valid);
  EXPECT_NE(bad.checked[0].summary.find("of its 17 steps"), std::string::npos) << bad.checked[0].summary;
  ASSERT_FALSE(bad.checked[0].details.empty());
  EXPECT_NE(bad.checked[0].details[0].find("(!POINT_HEAD SITTINGAREAWESTTABLE2) has no step left"), std::string::npos)
      << bad.checked[0].details[0];
}

TEST(ApiShop, ValidatesAnIpcPlanFile) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  const shopchimp::Plan plan = session.plan().plans.at(0);
  const std::string path = testing::TempDir() + "api_test_serve_coffee.ipc";
  shopchimp::write_text_file(path, shopchimp::plan_to_ipc(plan));
  const shopchimp::Validation v = session.validate_file("", path);
  EXPECT_TRUE(v.valid) << (v.checked.empty() ? "" : v.checked[0].summary);
  // The IPC format leaves out the '!': read as a SHOP plan object, its steps name no operator.
  EXPECT_FALSE(session.validate("", shopchimp::read_plan_file(path)).valid);
}

TEST(ApiPostpass, CausalOrderReplaysInEveryLinearisation) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  const auto model = shopchimp::ExecutionModel::load_file(kRestaurant + "restaurant.model");
  const shopchimp::Plan serial = session.plan().plans.at(0);
  const shopchimp::Postpass resources = shopchimp::parallelize(serial, model);
  const shopchimp::Postpass causal = session.parallelize_causal("", serial, model);
  EXPECT_EQ(resources.serial_makespan, causal.serial_makespan);
  EXPECT_LT(resources.makespan, resources.serial_makespan);  // two arms, base and torso
  // The causal one keeps more edges (on this problem every step depends on the one before).
  EXPECT_LE(resources.makespan, causal.makespan);
  EXPECT_LE(causal.makespan, causal.serial_makespan);
  shopchimp::ValidateOptions options;
  options.steps_only = true;
  options.orders = 50;
  EXPECT_TRUE(session.validate("", causal.plan, options).valid);
}

TEST(ApiChimp, TranslatedRestaurantProblemPlansAndValidates) {
  auto session = restaurant({"restaurant.lisp", "world.lisp", "serve-coffee-held-blocked.lisp"});
  const shopchimp::Translation t = session.translate("");
  EXPECT_FALSE(t.domain_text.empty());
  for (const auto& w : t.warnings) EXPECT_EQ(w.severity, shopchimp::Severity::Warning);
  const auto domain = shopchimp::ChimpDomain::parse("held-blocked.ddl", t.domain_text);
  const auto problem = shopchimp::ChimpProblem::parse("held-blocked.pdl", t.problem_text, domain);
  const shopchimp::ChimpResult result = shopchimp::plan_chimp(problem, {}, {}, true);
  ASSERT_TRUE(result.found);
  EXPECT_TRUE(result.check_problems.empty());
  EXPECT_EQ(result.plan.time_unit, "ms");
  shopchimp::ValidateOptions options;
  options.orders = 20;
  const shopchimp::Validation v = session.validate("", result.plan, options);
  EXPECT_TRUE(v.valid) << (v.checked.empty() ? "" : v.checked[0].summary);
}

TEST(ApiChimp, ReaderErrorsAndWarningsCarryTheirPlace) {
  try {
    (void)shopchimp::ChimpDomain::parse("bad.ddl", "(HybridHTNDomain d)\n(Operator");
    FAIL() << "no error";
  } catch (const shopchimp::Error& e) {
    EXPECT_EQ(e.diagnostic().file, "bad.ddl");
    EXPECT_EQ(e.diagnostic().line, 2u);
  }
  testing::internal::CaptureStderr();
  const auto domain = shopchimp::ChimpDomain::parse("nameless.ddl", "(MaxArgs 1)\n");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(domain.warnings().empty());
  EXPECT_EQ(domain.warnings()[0].file, "nameless.ddl");
}

TEST(ApiPlans, JsonRoundTripKeepsActionsAndCosts) {
  auto session = restaurant({"restaurant.lisp", "serve-coffee-1.lisp"});
  const shopchimp::Plan plan = session.plan().plans.at(0);
  const shopchimp::Plan back = shopchimp::read_plan_text("plan.json", shopchimp::plan_to_json(plan));
  EXPECT_EQ(shopchimp::plan_to_text(back), shopchimp::plan_to_text(plan));
  EXPECT_EQ(back.total_cost, plan.total_cost);
  EXPECT_EQ(back.actions.at(0).cost, "1.0");
  EXPECT_NE(shopchimp::plan_to_ipc(plan).find("==>"), std::string::npos);
  EXPECT_THROW(shopchimp::read_plan_text("bad.json", "{\"format\": 3"), shopchimp::Error);
}

}  // namespace

TEST(ApiChimp, TranslationRunsUnderTheLimits) {
  auto session = restaurant({"restaurant.lisp", "world.lisp", "serve-coffee-milk-sugar.lisp"});
  shopchimp::TranslateOptions options;
  options.limits.time_seconds = 1e-9;  // the first poll is already late
  EXPECT_THROW(session.translate("", options), shopchimp::LimitReached);
  EXPECT_FALSE(session.translate("").domain_text.empty());  // the session is still usable
}
