// The library API's CHIMP calls: loading a domain and a problem, planning, the check.
#include "api/boundary.hpp"
#include "api/chimp_settings.hpp"
#include "chimp/check/plan_check.hpp"
#include "chimp/model/load.hpp"
#include "chimp/search/plan_export.hpp"
#include "chimp/search/planner.hpp"
#include "shopchimp/shopchimp.hpp"

struct shopchimp::ChimpDomain::Impl {
  sc::chimp::Domain domain;
  std::vector<Diagnostic> warnings;
};

struct shopchimp::ChimpProblem::Impl {
  std::shared_ptr<const ChimpDomain::Impl> domain;  // the problem points into it
  sc::chimp::Problem problem;
  std::string name;  // what the plans name as their problem
  std::vector<Diagnostic> warnings;
};

namespace shopchimp {

using sc::api::at_boundary;

namespace {

// Reads a file (or registered text) with the readers' warnings collected, not printed.
template <typename Load>
auto collecting(std::vector<Diagnostic>& warnings, Load&& load) {
  const sc::WarningCollector collected;
  auto loaded = at_boundary(load);
  sc::api::append_warnings(collected, warnings);
  return loaded;
}

ChimpDomain::Impl domain_from(uint32_t file) {
  ChimpDomain::Impl impl;
  impl.domain = collecting(impl.warnings, [&] { return sc::chimp::load_domain_source(file); });
  return impl;
}

ChimpProblem::Impl problem_from(uint32_t file, const ChimpDomain& domain) {
  ChimpProblem::Impl impl{domain.impl(), {}, sc::SourceManager::global().file(file).path, {}};
  impl.problem = collecting(impl.warnings, [&] { return sc::chimp::load_problem_source(file, impl.domain->domain); });
  return impl;
}

uint32_t read_source(const std::string& path) {
  return at_boundary([&] { return sc::SourceManager::global().load(path); });
}

uint32_t add_source(const std::string& name, const std::string& text) {
  return sc::SourceManager::global().add(name, text);
}

}  // namespace

ChimpDomain::ChimpDomain(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

ChimpDomain ChimpDomain::load_file(const std::string& path) {
  return ChimpDomain(std::make_shared<const Impl>(domain_from(read_source(path))));
}

ChimpDomain ChimpDomain::parse(const std::string& name, const std::string& text) {
  return ChimpDomain(std::make_shared<const Impl>(domain_from(add_source(name, text))));
}

const std::vector<Diagnostic>& ChimpDomain::warnings() const { return impl_->warnings; }

ChimpProblem::ChimpProblem(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

ChimpProblem ChimpProblem::load_file(const std::string& path, const ChimpDomain& domain) {
  return ChimpProblem(std::make_shared<const Impl>(problem_from(read_source(path), domain)));
}

ChimpProblem ChimpProblem::parse(const std::string& name, const std::string& text, const ChimpDomain& domain) {
  return ChimpProblem(std::make_shared<const Impl>(problem_from(add_source(name, text), domain)));
}

const std::vector<Diagnostic>& ChimpProblem::warnings() const { return impl_->warnings; }

ChimpResult plan_chimp(const ChimpProblem& problem, const ChimpOptions& options, const Limits& limits, bool check) {
  return at_boundary([&] {
    const ChimpProblem::Impl& p = problem.impl();
    sc::chimp::search::PlannerOptions engine = sc::api::planner_options(options);
    engine.limits = limits;
    sc::chimp::search::Planner planner(p.domain->domain, p.problem, std::move(engine));
    ChimpResult out;
    out.found = planner.plan();
    out.seconds = planner.last_plan_seconds();
    if (!out.found) return out;
    out.plan = sc::chimp::search::export_plan(planner, true);
    out.plan.problem = p.name;
    out.plan.time_unit = "ms";
    if (check) out.check_problems = sc::chimp::check::check_plan(planner).problems;
    return out;
  });
}

}  // namespace shopchimp
