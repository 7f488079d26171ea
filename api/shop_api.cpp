// The library API's SHOP session: loading, planning, translating, the causal post-pass and
// validation, each a thin call into the engines through api/shop_session.hpp.
#include <fmt/format.h>

#include <map>
#include <utility>

#include "api/boundary.hpp"
#include "api/execution_model_impl.hpp"
#include "api/plan_validation.hpp"
#include "api/shop_plan_model.hpp"
#include "api/shop_session.hpp"
#include "lisp/context.hpp"
#include "plan/plan_file.hpp"
#include "shop/causal/order_check.hpp"
#include "shop/causal/plan_replayer.hpp"
#include "shop/engine/planner.hpp"
#include "translators/shop_to_chimp.hpp"

namespace shopchimp {

using sc::api::at_boundary;

namespace {
// The engine session, made in `context` (the interpreter interns its builtins and conses its
// constants when it is made).
std::unique_ptr<sc::api::ShopSession> session_in(sc::lisp::Context& context) {
  const sc::lisp::ContextScope scope(context);
  return std::make_unique<sc::api::ShopSession>();
}
}  // namespace

struct ShopSession::Impl {
  // The session's symbols, source texts and Lisp heap: everything its files, helpers and
  // searches intern, register or cons is freed with the session. Each call makes it the
  // calling thread's context, so two sessions can be used on two threads at once (each by one
  // thread at a time), and names of one session are not in another's table. Declared first:
  // destroyed last.
  sc::lisp::Context context;
  std::unique_ptr<sc::api::ShopSession> owned_session = session_in(context);
  sc::api::ShopSession& session = *owned_session;
  std::vector<Diagnostic> warnings;
  // Resolved once per problem and domain name (so that a problem's check warnings are
  // reported once however often it is planned), and one compiled planner per domain.
  std::map<std::pair<const sc::shop::Problem*, std::string>, const sc::shop::Domain*> domains;
  std::map<const sc::shop::Domain*, std::unique_ptr<sc::shop::Planner>> planners;
  // Problems by the name the caller gave: reading a name registers its text as a source, so
  // reading it again at every plan grew the source manager by a text per plan.
  std::map<std::string, const sc::shop::Problem*> problems;

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  // The engines' objects go inside the context, in case a destructor reads a name.
  ~Impl() {
    const sc::lisp::ContextScope scope(context);
    planners.clear();
    owned_session.reset();
  }

  // Runs `body` in this session's context, with the engines' exceptions turned into the
  // API's (whose locations are read from the context's sources).
  template <typename Body>
  auto call(Body&& body) -> decltype(body()) {
    const sc::lisp::ContextScope scope(context);
    return at_boundary(body);
  }

  template <typename Load>
  void load(Load&& load) {
    const sc::lisp::ContextScope scope(context);
    // A file loaded later may redefine a domain or problem.
    domains.clear();
    planners.clear();
    problems.clear();
    const sc::WarningCollector collected;
    call(load);
    sc::api::append_warnings(collected, warnings);
  }

  const sc::shop::Problem& problem(const std::string& name) {
    if (auto known = problems.find(name); known != problems.end()) return *known->second;
    const auto selected = session.select(name);
    if (selected.size() != 1)
      throw sc::Error(fmt::format("the files define {} problems: name the one to use", selected.size()));
    problems.emplace(name, selected.front());
    return *selected.front();
  }

  const sc::shop::Domain& domain(const sc::shop::Problem& problem, const std::string& name) {
    auto [it, added] = domains.try_emplace({&problem, name}, nullptr);
    if (added) {
      const sc::WarningCollector collected;
      try {
        it->second = &session.domain_for(problem, name);
      } catch (...) {
        domains.erase(it);
        throw;
      }
      sc::api::append_warnings(collected, warnings);
    }
    return *it->second;
  }

  sc::shop::Planner& planner(const sc::shop::Domain& domain) {
    auto& p = planners[&domain];
    if (!p) p = std::make_unique<sc::shop::Planner>(domain, session.interpreter);
    return *p;
  }

  [[nodiscard]] std::string name(const sc::shop::Problem& problem) {
    return context.symbols().name(problem.name);
  }
};

ShopSession::ShopSession() : impl_(std::make_unique<Impl>()) {}
ShopSession::~ShopSession() = default;
ShopSession::ShopSession(ShopSession&&) noexcept = default;
ShopSession& ShopSession::operator=(ShopSession&&) noexcept = default;

void ShopSession::load_file(const std::string& path, const Limits& limits) {
  impl_->load([&] { impl_->session.load({path}, limits); });
}

void ShopSession::load_text(const std::string& name, const std::string& text, const Limits& limits) {
  impl_->load([&] { impl_->session.load_text(name, text, limits); });
}

std::vector<std::string> ShopSession::problems() const {
  std::vector<std::string> out;
  for (const auto& p : impl_->session.loader.problems()) out.push_back(impl_->name(p));
  return out;
}

const std::vector<Diagnostic>& ShopSession::warnings() const { return impl_->warnings; }

namespace {

sc::shop::PlanOptions::Which engine_which(Which which) {
  using W = sc::shop::PlanOptions::Which;
  switch (which) {
    case Which::First: return W::First;
    case Which::All: return W::All;
    case Which::Shallowest: return W::Shallowest;
    case Which::AllShallowest: return W::AllShallowest;
    case Which::IdFirst: return W::IdFirst;
    case Which::IdAll: return W::IdAll;
  }
  return W::First;
}

}  // namespace

ShopPlans ShopSession::plan(const std::string& problem, const ShopOptions& options) {
  return impl_->call([&] {
    const sc::shop::Problem& p = impl_->problem(problem);
    sc::shop::PlanOptions engine;
    engine.which = engine_which(options.which);
    engine.optimize_cost = options.optimize_cost;
    engine.limits = options.limits;
    engine.record_tree = options.record_tree;
    const sc::shop::PlanResult result = impl_->planner(impl_->domain(p, options.domain)).plan(p, engine);
    ShopPlans out;
    const std::string name = impl_->name(p);
    for (const auto& found : result.plans) out.plans.push_back(sc::api::to_plan_model(found, name));
    out.expansions = result.stats.expansions;
    out.inferences = result.stats.inferences;
    out.seconds = result.stats.seconds;
    return out;
  });
}

Translation ShopSession::translate(const std::string& problem, const TranslateOptions& options) {
  return impl_->call([&] {
    const sc::shop::Problem& p = impl_->problem(problem);
    sc::translators::TranslationOptions engine;
    engine.parallel = options.parallel;
    engine.limits = options.limits;
    if (options.model != nullptr) engine.model = &options.model->impl().model;
    sc::translators::ChimpTranslation t = sc::translators::translate_shop_to_chimp(impl_->domain(p, ""), p, engine);
    Translation out{std::move(t.domain_text), std::move(t.problem_text), t.report.exact(), {}, std::move(t.summary)};
    for (const auto& f : t.report.findings()) {
      if (f.outcome == sc::translators::Outcome::Exact) continue;
      const char* what = f.outcome == sc::translators::Outcome::Dropped ? "dropped" : "approximated";
      out.warnings.push_back(sc::api::to_diagnostic(f.loc, fmt::format("{}: {}", what, f.message), Severity::Warning));
    }
    return out;
  });
}

Postpass ShopSession::parallelize_causal(const std::string& problem, const Plan& serial, const ExecutionModel& model) {
  return impl_->call([&] {
    const sc::shop::Problem& p = impl_->problem(problem);
    const sc::shop::Domain& d = impl_->domain(p, "");
    sc::shop::PlanReplayer replayer(d, p, impl_->session.interpreter, serial);
    sc::shop::CausalPostpass causal = sc::shop::causal_postpass(replayer, d, serial, model.impl().model);
    return Postpass{std::move(causal.result.plan), causal.result.serial_makespan, causal.result.makespan};
  });
}

namespace {

template <typename ReadPlan>
Validation validate_with(ShopSession::Impl& impl, const std::string& problem, const ValidateOptions& options,
                         const std::string& plan_name, ReadPlan&& read) {
  return impl.call([&] {
    const sc::shop::Problem& p = impl.problem(problem);
    const sc::shop::Domain& d = impl.domain(p, "");
    sc::plan::PlanFormat format = sc::plan::PlanFormat::Shop;
    sc::plan::Plan plan = read(format);
    return sc::api::validate_plan(d, p, impl.session.interpreter, std::move(plan), format, plan_name, options);
  });
}

}  // namespace

Validation ShopSession::validate(const std::string& problem, const Plan& plan, const ValidateOptions& options) {
  return validate_with(*impl_, problem, options, "<plan>", [&](sc::plan::PlanFormat&) { return plan; });
}

Validation ShopSession::validate_file(const std::string& problem, const std::string& plan_path,
                                      const ValidateOptions& options, size_t which) {
  return validate_with(*impl_, problem, options, plan_path,
                       [&](sc::plan::PlanFormat& format) { return sc::plan::load_plan_file(plan_path, which, &format); });
}

}  // namespace shopchimp
