#include "tests/translators/translation_harness.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include "api/plan_actions.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "plan/linearize.hpp"
#include "shop/engine/planner.hpp"
#include "support/diagnostic.hpp"
#include "support/limits.hpp"
#include "translators/plan_mapping.hpp"

namespace sc::testing {

namespace {

void translate_loaded(Translated& out, const std::string& problem, const translators::TranslationOptions& options) {
  for (const shop::Problem& p : out.loader.problems())
    if (problem.empty() || lisp::symbol_name(lisp::Value::symbol(p.name)) == problem) {
      out.problem = &p;
      break;
    }
  if (out.problem == nullptr) throw Error("no such problem " + problem);
  out.result = translators::translate_shop_to_chimp(out.domain(), *out.problem, options);
}

}  // namespace

void translate_files(Translated& out, const std::vector<std::string>& files, const std::string& problem,
                     const translators::TranslationOptions& options) {
  for (const auto& f : files) out.loader.load_file(f);
  translate_loaded(out, problem, options);
}

void translate_text(Translated& out, const std::string& name, const std::string& text, const std::string& problem,
                    const translators::TranslationOptions& options) {
  out.loader.load_text(name + ".lisp", text);
  translate_loaded(out, problem, options);
}

std::optional<plan::Plan> chimp_plan(const Translated& t, double time_limit_seconds, bool with_precedences) {
  static int serial = 0;
  ++serial;
  chimp::Domain domain =
      chimp::load_domain_source(SourceManager::global().add(fmt::format("t{}.ddl", serial), t.result.domain_text));
  chimp::Problem problem = chimp::load_problem_source(
      SourceManager::global().add(fmt::format("t{}.pdl", serial), t.result.problem_text), domain);
  chimp::search::PlannerOptions options;
  options.limits.time_seconds = time_limit_seconds;
  chimp::search::Planner planner(domain, problem, options);
  if (!planner.plan()) return std::nullopt;
  return translators::to_shop_plan(chimp::search::export_plan(planner, with_precedences), t.domain());
}

std::string shop_replay(const Translated& t, const plan::Plan& plan) {
  // Read back as the verifier reads a plan file: numbers are numbers, not names.
  const std::vector<lisp::Value> actions = api::lisp_actions(plan, "the CHIMP plan");
  lisp::Interpreter interpreter;
  shop::Planner planner(t.domain(), interpreter);
  auto replay = planner.replay(*t.problem, actions);
  return replay.ok ? "" : fmt::format("step {}: {}", replay.failed_step, replay.reason);
}

std::string shop_decomposition(const Translated& t, const plan::Plan& plan) {
  const std::vector<lisp::Value> actions = api::lisp_actions(plan, "the CHIMP plan");
  lisp::Interpreter interpreter;
  shop::Planner planner(t.domain(), interpreter);
  const shop::NamedSymbols named = shop::named_symbols(t.domain(), *t.problem);
  auto r = planner.verify(*t.problem, actions, {}, true, &named);
  if (r.ok) return "";
  std::string why = fmt::format("no decomposition: {} of {} steps matched", r.matched, actions.size());
  for (const std::string& reason : r.reasons) why += "; " + reason;
  return why;
}

std::string shop_replay_orders(const Translated& t, const plan::Plan& plan, size_t orders, uint64_t seed) {
  std::vector<std::vector<int>> all{plan::earliest_start_order(plan)};
  for (auto& o : plan::random_linearisations(plan, orders, seed)) all.push_back(std::move(o));
  for (const auto& order : all) {
    plan::Plan linear = plan;
    linear.actions.clear();
    for (int i : order) linear.actions.push_back(plan.actions[static_cast<size_t>(i)]);
    std::string why = shop_replay(t, linear);
    if (!why.empty()) {
      std::string names;
      for (const auto& a : linear.actions) names += " (" + a.name + (a.args.empty() ? "" : " ") + fmt::format("{}", fmt::join(a.args, " ")) + ")";
      return why + " in the order" + names;
    }
  }
  return "";
}

std::optional<size_t> shop_plan_length(const Translated& t) {
  lisp::Interpreter interpreter;
  shop::Planner planner(t.domain(), interpreter);
  shop::PlanOptions options;
  auto result = planner.plan(*t.problem, options);
  if (result.plans.empty()) return std::nullopt;
  return result.plans[0].steps.size();
}

std::optional<std::vector<std::string>> shop_first_plan(const Translated& t) {
  lisp::Interpreter interpreter;
  shop::Planner planner(t.domain(), interpreter);
  auto result = planner.plan(*t.problem, shop::PlanOptions{});
  if (result.plans.empty()) return std::nullopt;
  std::vector<std::string> steps;
  for (const auto& step : result.plans[0].steps) steps.push_back(lisp::print(step.action));
  return steps;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::string tidy_problem(size_t objects, const std::string& record_prefix) {
  std::string state = "(CNT 0) (area_of table ta1) (area_of table ta2) (area_of counter ca)";
  for (size_t i = 1; i <= objects; ++i)
    state += fmt::format(" (Instance At {0}{1}) (HasObject {0}{1} o{1}) (HasArea {0}{1} ta{2})", record_prefix, i,
                         1 + i % 2);
  return fmt::format("(defproblem p tidy ({}) ((clear table counter)))", state);
}

std::vector<std::string> steps_of(const plan::Plan& plan) {
  std::vector<std::string> steps;
  for (const auto& a : plan.actions) {
    std::string step = "(" + a.name;
    for (const std::string& x : a.args) step += " " + x;
    steps.push_back(step + ")");
  }
  return steps;
}

void expect_shop2s_first_plan(const Translated& t) {
  auto shop = shop_first_plan(t);
  auto chimp = chimp_plan(t);
  ASSERT_TRUE(shop.has_value());
  ASSERT_TRUE(chimp.has_value()) << t.result.domain_text;
  EXPECT_EQ(steps_of(*chimp), *shop) << t.result.domain_text;
  EXPECT_EQ(shop_decomposition(t, *chimp), "");
}

}  // namespace sc::testing
