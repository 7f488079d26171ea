#include "cli/compare_pipelines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "api/plan_validation.hpp"
#include "chimp/check/plan_check.hpp"
#include "chimp/model/build_domain.hpp"
#include "chimp/model/build_problem.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "cli/shop_output.hpp"
#include "cli/shop_session.hpp"
#include "lisp/printer.hpp"
#include "parsers/chimp/chimp_syntax.hpp"
#include "plan/partial_order.hpp"
#include "plan/postpass.hpp"
#include "plan/schedule.hpp"
#include "shop/causal/order_check.hpp"
#include "shop/causal/plan_replayer.hpp"
#include "support/diagnostic.hpp"
#include "translators/plan_mapping.hpp"
#include "translators/shop_to_chimp.hpp"

namespace sc::cli {

TimingModel TimingModel::load(const std::string& path) {
  TimingModel timing{path, plan::ExecutionModel::load(path)};
  if (timing.ms_per_unit() <= 0)
    throw Error(fmt::format("{}: compare puts every makespan in ms: give the model's unit with its ms, e.g. `unit s 1000`",
                            path));
  return timing;
}

namespace {

using evaluation::Outcome;
using evaluation::PipelineResult;
using evaluation::Validity;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Runs `body`, turning what stops a planner into the result's outcome. A pipeline stopped
// by a limit or an error is charged the time it actually ran (plus `earlier_ms`, the SHOP2
// planning a post-pass builds on), not 0.
template <typename Body>
void guarded(PipelineResult& result, Body&& body, double earlier_ms = 0) {
  auto start = Clock::now();
  auto stopped = [&](Outcome outcome, std::string why) {
    result.outcome = outcome;
    result.detail = std::move(why);
    result.planning_ms = earlier_ms + ms_since(start);
  };
  try {
    body();
  } catch (const LimitReached& e) {
    stopped(Outcome::Limit, e.what());
  } catch (const std::bad_alloc&) {
    stopped(Outcome::Limit, "out of memory");
  } catch (const Error& e) {
    stopped(Outcome::Error, e.render());
  }
  if (result.outcome != Outcome::Plan) {
    // A limit may stop a pipeline after its plan was checked (e.g. in the decomposition
    // check of the translated plan): without a plan there is nothing valid.
    result.plan.reset();
    result.valid = Validity::Unchecked;
    result.linearisations.reset();
  }
}

// The replay checks of a partial order (post-passed or CHIMP's): the count of failing
// linearisations for its column, the rest as the result's detail.
void record_check(PipelineResult& r, const shop::OrderCheck& check) {
  r.linearisations = evaluation::LinearisationCount{check.failing, check.samples};
}

std::string describe(const shop::OrderCheck& check) {
  std::string out = check.earliest_start_replays
                        ? "its earliest-start order replays in SHOP2"
                        : "its earliest-start order fails SHOP2 replay: " + check.earliest_start_failure;
  out += fmt::format("; {} of {} random linearisations fail replay", check.failing, check.samples);
  if (check.failing > 0) out += " (e.g. " + check.example_failure + ")";
  return out;
}

// Top-level tasks, looking into (:ordered ...) / (:unordered ...) groups.
size_t task_count(lisp::Value tasks) {
  size_t n = 0;
  for (lisp::Value item : lisp::ListRange(tasks)) {
    if (!item.is_cons()) continue;
    lisp::Value head = lisp::car(item);
    bool group = head.is_symbol() && !head.is_nil() && lisp::symbol_name(head).starts_with(":");
    n += group ? task_count(lisp::cdr(item)) : 1;
  }
  return n;
}

// One problem's SHOP2 side: the session, SHOP2's plan (planned once for the three SHOP
// pipelines) and replay in SHOP2.
class ShopProblem {
 public:
  ShopProblem(const evaluation::ProblemEntry& entry, const PipelineSettings& settings) : settings_(settings) {
    session_.load(entry.files);
    auto problems = session_.select(entry.name);
    problem_ = problems.front();
    domain_ = &session_.domain_for(*problem_, "");
    planner_ = std::make_unique<shop::Planner>(*domain_, session_.interpreter);
  }

  [[nodiscard]] size_t size() const { return problem_->state.size() + task_count(problem_->tasks); }
  [[nodiscard]] const shop::Problem& problem() const { return *problem_; }
  [[nodiscard]] const shop::Domain& domain() const { return *domain_; }
  [[nodiscard]] std::string name() const { return lisp::SymbolTable::global().name(problem_->name); }
  [[nodiscard]] std::string domain_name() const { return lisp::SymbolTable::global().name(domain_->name); }

  // SHOP2's first plan scheduled serially under the model, in ms.
  PipelineResult serial() {
    PipelineResult r;
    r.pipeline = "shop";
    guarded(r, [&] {
      shop::PlanOptions options;
      options.record_tree = true;
      options.limits = settings_.limits;
      auto start = Clock::now();
      result_ = planner_->plan(*problem_, options);
      r.planning_ms = ms_since(start);
      if (result_.plans.empty()) {
        r.outcome = Outcome::NoPlan;
        r.detail = "SHOP2 finds no plan";
        return;
      }
      bare_ = to_plan_model(result_.plans.front(), name());
      plan::Plan p = *bare_;
      plan::schedule_serially(p, settings_.model->model);
      replayer_ = std::make_unique<shop::PlanReplayer>(*domain_, *problem_, session_.interpreter, p, settings_.limits);
      std::vector<int> order(p.actions.size());
      std::iota(order.begin(), order.end(), 0);
      std::string why;
      bool replays = replayer_->replays(order, &why);
      r.valid = replays ? Validity::Yes : Validity::No;
      r.detail = replays ? "SHOP2's plan replays in SHOP2" : "SHOP2's plan fails replay: " + why;
      r.plan = in_ms(std::move(p));
      r.outcome = Outcome::Plan;
    });
    shop_ms_ = r.planning_ms;
    if (!r.plan) bare_.reset();
    return r;
  }

  // The serial plan after the resource-only post-pass (the thesis's).
  PipelineResult resource_postpass() {
    return postpass("shop+postpass", [&] { return plan::parallelize(*bare_, settings_.model->model); });
  }

  // The serial plan after the causally safe post-pass.
  PipelineResult causal_postpass() {
    return postpass("shop+causal", [&] {
      return shop::causal_postpass(*replayer_, *domain_, *bare_, settings_.model->model).result;
    });
  }

  // Replays a plan of another planner (CHIMP's, its actions as SHOP2 ground operators) in
  // SHOP2: its earliest-start order and random linearisations of its precedences.
  // The strict translation's promise (docs/translation.md, "Order"): the plan is a
  // decomposition of the problem's tasks, in its earliest-start order and in the sampled
  // linearisations of its precedences.
  [[nodiscard]] shopchimp::Validation decomposition_check(const plan::Plan& plan) {
    shopchimp::ValidateOptions options;
    options.orders = kLinearisationSamples;
    options.seed = kLinearisationSeed;
    options.limits = settings_.limits;
    options.tree_hint = settings_.tree_hint;
    return api::validate_plan(*domain_, *problem_, session_.interpreter, plan, plan::PlanFormat::Json, "the CHIMP plan",
                              options);
  }

  [[nodiscard]] shop::OrderCheck replay_check(const plan::Plan& plan) {
    shop::PlanReplayer replayer(*domain_, *problem_, session_.interpreter, plan, settings_.limits);
    return shop::check_order(replayer, plan, kLinearisationSamples, kLinearisationSeed);
  }

 private:
  plan::Plan in_ms(plan::Plan p) const {
    plan::scale_times(p, settings_.model->ms_per_unit(), "ms");
    return p;
  }

  // A post-pass of SHOP2's plan: valid when its earliest-start order replays and, for the
  // causal one (whose promise this is), every sampled linearisation replays too.
  template <typename Pass>
  PipelineResult postpass(const std::string& name, Pass&& pass) {
    PipelineResult r;
    r.pipeline = name;
    if (!bare_ || !replayer_) return no_shop_plan(r);
    guarded(
        r,
        [&] {
          auto start = Clock::now();
          plan::PostpassResult result = pass();
          r.planning_ms = shop_ms_ + ms_since(start);
          shop::OrderCheck check = shop::check_order(*replayer_, result.plan, kLinearisationSamples, kLinearisationSeed);
          bool all = check.failing == 0;
          r.valid = check.earliest_start_replays && (all || name != "shop+causal") ? Validity::Yes : Validity::No;
          r.detail = describe(check);
          record_check(r, check);
          r.plan = in_ms(std::move(result.plan));
          r.outcome = Outcome::Plan;
        },
        shop_ms_);
    return r;
  }

  PipelineResult& no_shop_plan(PipelineResult& r) const {
    r.outcome = Outcome::NoPlan;
    r.detail = "no SHOP2 plan to post-pass";
    return r;
  }

  const PipelineSettings& settings_;
  ShopSession session_;
  const shop::Problem* problem_ = nullptr;
  const shop::Domain* domain_ = nullptr;
  std::unique_ptr<shop::Planner> planner_;
  shop::PlanResult result_;
  double shop_ms_ = 0;
  std::optional<plan::Plan> bare_;  // SHOP2's plan without times: what the post-passes start from
  std::unique_ptr<shop::PlanReplayer> replayer_;
};

// CHIMP on a loaded domain and problem; valid = chimp/check passes.
void chimp_plan(PipelineResult& r, const chimp::Domain& domain, const chimp::Problem& problem,
                const PipelineSettings& settings, Clock::time_point start) {
  chimp::search::PlannerOptions options = settings.chimp;
  options.limits = settings.limits;
  chimp::search::Planner planner(domain, problem, options);
  bool found = planner.plan();
  r.planning_ms = ms_since(start);
  if (!found) {
    r.outcome = Outcome::NoPlan;
    r.detail = "CHIMP finds no plan";
    return;
  }
  plan::Plan p = chimp::search::export_plan(planner, true);
  if (p.time_unit.empty()) p.time_unit = "ms";
  r.plan = std::move(p);
  r.outcome = Outcome::Plan;
  chimp::check::CheckReport check = chimp::check::check_plan(planner);
  r.valid = check.ok() ? Validity::Yes : Validity::No;
  r.detail = check.ok() ? "chimp --check passes" : "chimp --check: " + check.problems.front();
}

class ComparePipelines : public evaluation::Pipelines {
 public:
  explicit ComparePipelines(const PipelineSettings& settings) : settings_(settings) {}

  [[nodiscard]] std::vector<std::string> names() const override {
    std::vector<std::string> out = {"shop", "shop+postpass", "shop+causal", "chimp-translated", "chimp-parallel"};
    if (settings_.hand_written_chimp) out.emplace_back("chimp");
    return out;
  }

  evaluation::ProblemResult run(const evaluation::ProblemEntry& entry,
                                const std::function<void(const std::string&)>& starting) override {
    ShopProblem shop(entry, settings_);
    evaluation::ProblemResult out;
    out.problem = entry.name;
    out.size = shop.size();
    starting("shop");
    out.pipelines.push_back(shop.serial());
    starting("shop+postpass");
    out.pipelines.push_back(shop.resource_postpass());
    starting("shop+causal");
    out.pipelines.push_back(shop.causal_postpass());
    starting("chimp-translated");
    out.pipelines.push_back(translated(shop, false));
    starting("chimp-parallel");
    out.pipelines.push_back(translated(shop, true));
    if (settings_.hand_written_chimp) {
      starting("chimp");
      out.pipelines.push_back(hand_written(entry));
    }
    return out;
  }

 private:
  // CHIMP on the translation: strict (ordered subtasks also ordered in time) or parallel
  // (only their planning order kept, `translate --parallel`).
  PipelineResult translated(ShopProblem& shop, bool parallel) {
    PipelineResult r;
    r.pipeline = parallel ? "chimp-parallel" : "chimp-translated";
    guarded(r, [&] {
      auto start = Clock::now();
      translators::TranslationOptions options;
      options.parallel = parallel;
      options.model = &settings_.model->model;
      options.limits = settings_.limits;
      translators::ChimpTranslation t = translators::translate_shop_to_chimp(shop.domain(), shop.problem(), options);
      if (settings_.translation_summary) settings_.translation_summary(shop.domain_name(), parallel, shop.name(), t.summary);
      // Built without printing the CHIMP loader's warnings: on a translated domain they repeat
      // for every problem what the translation summary says once; the detail counts them.
      auto& sources = SourceManager::global();
      chimp::Domain domain = chimp::build_domain(
          parsers::chimp::parse_domain(sources.add("<translated " + shop.name() + ".ddl>", t.domain_text)));
      chimp::Problem problem = chimp::build_problem(
          parsers::chimp::parse_problem(sources.add("<translated " + shop.name() + ".pdl>", t.problem_text)), domain);
      chimp_plan(r, domain, problem, settings_, start);
      if (r.plan) {
        *r.plan = translators::to_shop_plan(*r.plan, shop.domain());  // helper steps out, SHOP2 arguments
        shop::OrderCheck check = shop.replay_check(*r.plan);
        if (!check.earliest_start_replays) r.valid = Validity::No;
        r.detail += "; " + describe(check) + " (steps only)";
        record_check(r, check);
        if (!parallel) {
          shopchimp::Validation d = shop.decomposition_check(*r.plan);
          auto failed = std::find_if(d.checked.begin(), d.checked.end(), [](const auto& v) { return !v.valid; });
          if (failed != d.checked.end()) {
            r.valid = Validity::No;
            r.detail += "; not a decomposition of the problem's tasks: " + failed->summary;
          } else {
            r.detail += fmt::format("; a decomposition of the problem's tasks in all {} distinct orders checked",
                                    d.checked.size());
          }
        }
      }
      if (!t.warnings.empty())
        r.detail += fmt::format("; translation: {} warnings (see `translate`)", t.warnings.size());
      if (size_t n = domain.warnings.size() + problem.warnings.size(); n > 0)
        r.detail += fmt::format("; CHIMP's loader: {} warnings on the translated files", n);
      if (!t.timing_notes.empty())
        r.detail += fmt::format("; CHIMP timing approximates the model in {} place(s), e.g. {}", t.timing_notes.size(),
                                t.timing_notes.front());
    });
    return r;
  }

  PipelineResult hand_written(const evaluation::ProblemEntry& entry) {
    PipelineResult r;
    r.pipeline = "chimp";
    if (entry.chimp_domain.empty()) {
      r.outcome = Outcome::Unavailable;
      r.detail = "no hand-written CHIMP problem given for this problem";
      return r;
    }
    guarded(r, [&] {
      auto start = Clock::now();
      chimp::Domain domain = chimp::load_domain(entry.chimp_domain);
      chimp::Problem problem = chimp::load_problem(entry.chimp_problem, domain);
      chimp_plan(r, domain, problem, settings_, start);
      r.detail += "; durations from the hand-written domain, not the model";
    });
    return r;
  }

  const PipelineSettings& settings_;
};

}  // namespace

std::unique_ptr<evaluation::Pipelines> make_compare_pipelines(const PipelineSettings& settings) {
  return std::make_unique<ComparePipelines>(settings);
}

}  // namespace sc::cli
