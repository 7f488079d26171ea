#include "cli/compare_pipelines.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <numeric>

#include "chimp/check/plan_check.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "cli/shop_output.hpp"
#include "cli/shop_session.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "plan/postpass.hpp"
#include "plan/schedule.hpp"
#include "support/diagnostic.hpp"
#include "translators/plan_mapping.hpp"
#include "translators/shop_to_chimp.hpp"

namespace sc::cli {

TimingModel TimingModel::load(const std::string& path) {
  TimingModel model;
  model.path = path;
  model.map = plan::ResourceMap::load(path);
  return model;
}

namespace {

using evaluation::Outcome;
using evaluation::PipelineResult;
using evaluation::Validity;
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Runs `body`, turning what stops a planner into the result's outcome.
template <typename Body>
void guarded(PipelineResult& result, Body&& body) {
  try {
    body();
  } catch (const LimitReached& e) {
    result.outcome = Outcome::Limit;
    result.detail = e.what();
  } catch (const std::bad_alloc&) {
    result.outcome = Outcome::Limit;
    result.detail = "out of memory";
  } catch (const Error& e) {
    result.outcome = Outcome::Error;
    result.detail = e.render();
  }
  if (result.outcome != Outcome::Plan) result.plan.reset();
}

PipelineResult unavailable(const std::string& name, const std::string& why) {
  PipelineResult r;
  r.pipeline = name;
  r.outcome = Outcome::Unavailable;
  r.detail = why;
  return r;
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

// Action indices in earliest-start order (ties: plan order): the order a post-passed or
// CHIMP plan is executed in when every action starts as early as it can.
std::vector<size_t> earliest_start_order(const plan::Plan& plan) {
  std::vector<size_t> order(plan.actions.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return plan.actions[a].time->earliest_start < plan.actions[b].time->earliest_start;
  });
  return order;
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
      plan::Plan p = to_plan_model(result_.plans.front(), name());
      const TimingModel& model = *settings_.model;
      for (auto& a : p.actions) a.resources = model.map.resources_of(a);
      plan::schedule_serially(p, [&](const plan::Action& a) { return model.map.duration_of(a); });
      p.time_unit = model.unit;
      plan::scale_times(p, model.ms_per_unit, "ms");
      r.plan = std::move(p);
      r.outcome = Outcome::Plan;
      judge(r, steps(), "SHOP2's plan");
    });
    shop_ms_ = r.planning_ms;
    serial_ = r.plan;
    return r;
  }

  // The serial plan after the resource-only post-pass.
  PipelineResult resource_postpass() {
    PipelineResult r;
    r.pipeline = "shop+postpass";
    if (!serial_) return no_shop_plan(r);
    guarded(r, [&] {
      auto start = Clock::now();
      plan::Plan input = *serial_;
      input.actions.clear();
      for (const auto& a : serial_->actions) {
        plan::Action bare = a;
        bare.time.reset();
        input.actions.push_back(std::move(bare));
      }
      input.precedences.clear();
      plan::PostpassResult pass = plan::parallelize(input, settings_.model->map);
      r.planning_ms = shop_ms_ + ms_since(start);
      pass.plan.time_unit = settings_.model->unit;
      plan::scale_times(pass.plan, settings_.model->ms_per_unit, "ms");
      r.plan = std::move(pass.plan);
      r.outcome = Outcome::Plan;
      std::vector<lisp::Value> order;
      for (size_t i : earliest_start_order(*r.plan)) order.push_back(steps()[i]);
      judge(r, order, "its earliest-start order");
    });
    return r;
  }

  // Replays actions given as printed plan actions (CHIMP's) in SHOP2.
  void judge_printed(PipelineResult& r, const plan::Plan& plan, const std::string& what) {
    std::string text;
    for (size_t i : earliest_start_order(plan)) {
      const plan::Action& a = plan.actions[i];
      text += "(" + a.name;
      for (const auto& arg : a.args) text += " " + arg;
      text += ")\n";
    }
    std::vector<lisp::Value> actions;
    for (const auto& form : parsers::read_lisp_string("<" + r.pipeline + " plan>", text)) actions.push_back(form.value);
    judge(r, actions, what);
  }

 private:
  [[nodiscard]] std::vector<lisp::Value> steps() const {
    std::vector<lisp::Value> out;
    for (const auto& s : result_.plans.front().steps) out.push_back(s.action);
    return out;
  }

  PipelineResult& no_shop_plan(PipelineResult& r) const {
    r.outcome = Outcome::NoPlan;
    r.detail = "no SHOP2 plan to post-pass";
    return r;
  }

  // valid = the actions replay in SHOP2 from the initial state.
  void judge(PipelineResult& r, const std::vector<lisp::Value>& actions, const std::string& what) {
    shop::ReplayResult replay = planner_->replay(*problem_, actions, settings_.limits);
    if (replay.ok) {
      if (r.valid != Validity::No) r.valid = Validity::Yes;
      r.detail = what + " replays in SHOP2";
      return;
    }
    r.valid = Validity::No;
    r.detail = fmt::format("{} fails SHOP2 replay at step {} {}: {}", what, replay.failed_step + 1,
                           replay.failed_step < actions.size() ? lisp::print(actions[replay.failed_step]) : "?",
                           replay.reason);
  }

  const PipelineSettings& settings_;
  ShopSession session_;
  const shop::Problem* problem_ = nullptr;
  const shop::Domain* domain_ = nullptr;
  std::unique_ptr<shop::Planner> planner_;
  shop::PlanResult result_;
  double shop_ms_ = 0;
  std::optional<plan::Plan> serial_;
};

// CHIMP on a loaded domain and problem; valid = chimp/check passes.
void chimp_plan(PipelineResult& r, const chimp::Domain& domain, const chimp::Problem& problem,
                const SearchLimits& limits, Clock::time_point start) {
  chimp::search::PlannerOptions options;
  options.limits = limits;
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
    out.pipelines.push_back(unavailable("shop+causal", "the causal post-pass (parallelize --causal) is not built yet"));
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
      options.resources = &settings_.model->map;
      options.milliseconds_per_duration_unit = settings_.model->ms_per_unit;
      translators::ChimpTranslation t = translators::translate_shop_to_chimp(shop.domain(), shop.problem(), options);
      auto& sources = SourceManager::global();
      chimp::Domain domain = chimp::load_domain_source(sources.add("<translated " + shop.name() + ".ddl>", t.domain_text));
      chimp::Problem problem =
          chimp::load_problem_source(sources.add("<translated " + shop.name() + ".pdl>", t.problem_text), domain);
      chimp_plan(r, domain, problem, settings_.limits, start);
      if (r.plan) {
        *r.plan = translators::to_shop_plan(*r.plan, shop.domain());  // helper steps out, SHOP2 arguments
        std::string check = r.detail;
        shop.judge_printed(r, *r.plan, "its earliest-start order (steps only, decomposition not verified)");
        r.detail = check + "; " + r.detail;
      }
      if (!t.warnings.empty())
        r.detail += fmt::format("; translation: {} warnings (see `translate`)", t.warnings.size());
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
      chimp_plan(r, domain, problem, settings_.limits, start);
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
