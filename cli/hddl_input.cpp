#include "cli/hddl_input.hpp"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

#include "cli/commands.hpp"
#include "lisp/printer.hpp"
#include "parsers/hddl/reader.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/json_writer.hpp"
#include "plan/linearize.hpp"
#include "plan/plan_file.hpp"
#include "shop/engine/planner.hpp"
#include "shop/hddl/plan_vocabulary.hpp"
#include "shop/hddl/state_key.hpp"
#include "support/ascii.hpp"
#include "support/diagnostic.hpp"
#include "translators/plan_mapping.hpp"

namespace sc::cli {
namespace {

// Offset of the first datum: after white space, ';' comments and #| |# comments.
size_t first_datum(const std::string& text) {
  size_t i = 0;
  for (;;) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r' || text[i] == '\f')) ++i;
    if (i < text.size() && text[i] == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (text.compare(i, 2, "#|") == 0) {
      const size_t end = text.find("|#", i + 2);
      if (end == std::string::npos) return text.size();
      i = end + 2;
    } else {
      return i;
    }
  }
}

lisp::Value symbol_of(const std::string& name) { return lisp::sym(ascii_upper(name)); }

// CPU seconds of the process so far (all threads): the --stats CPU time is a difference of
// two readings, which the load of a shared machine does not inflate as it does wall time.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

std::optional<HddlFiles> hddl_files(const std::vector<std::string>& files) {
  auto& sm = SourceManager::global();
  HddlFiles out;
  size_t shop = 0;
  std::string first_shop;
  for (const auto& f : files) {
    const uint32_t id = sm.load(f);
    const std::string& text = sm.file(id).text;
    switch (parsers::hddl::sniff(text)) {
      case parsers::hddl::FileKind::Domain:
        if (!out.domain.empty()) throw Error(fmt::format("{}: expected one HDDL domain file but {} is one too", f, out.domain));
        out.domain = f;
        out.domain_id = id;
        break;
      case parsers::hddl::FileKind::Problem:
        if (!out.problem.empty()) throw Error(fmt::format("{}: expected one HDDL problem file but {} is one too", f, out.problem));
        out.problem = f;
        out.problem_id = id;
        break;
      case parsers::hddl::FileKind::NotHddl: {
        const size_t at = first_datum(text);
        if (at < text.size() && text[at] != '(' && text[at] != '#')
          throw Error(fmt::format("neither SHOP Lisp nor HDDL: expected '(' starting a SHOP form such as (defdomain ...) or an "
                                  "HDDL (define (domain ...)) but found '{}'",
                                  text[at]),
                      sm.locate(id, at));
        if (shop++ == 0) first_shop = f;
        break;
      }
    }
  }
  if (out.domain.empty() && out.problem.empty()) return std::nullopt;
  if (shop > 0) throw Error(fmt::format("{}: a SHOP Lisp file among HDDL files: expected an HDDL domain and an HDDL problem only", first_shop));
  if (out.domain.empty()) throw Error(fmt::format("{}: an HDDL problem without its domain: expected the HDDL domain file too", out.problem));
  if (out.problem.empty()) throw Error(fmt::format("{}: an HDDL domain without a problem: expected an HDDL problem file too", out.domain));
  return out;
}

std::unique_ptr<HddlSession> load_hddl(const HddlFiles& files, const shop::hddl::CompileOptions& options) {
  auto s = std::make_unique<HddlSession>();
  auto& sm = SourceManager::global();
  s->domain = parsers::hddl::read_domain(files.domain_id != 0 ? files.domain_id : sm.load(files.domain));
  s->problem = parsers::hddl::read_problem(files.problem_id != 0 ? files.problem_id : sm.load(files.problem), s->domain);
  s->model = shop::hddl::compile(s->domain, s->problem, options);
  return s;
}

int plan_hddl(const HddlFiles& files, const HddlPlanOptions& o) {
  const auto start = std::chrono::steady_clock::now();  // --stats: the whole in-process time
  const double cpu_start = process_cpu_seconds();
  shop::hddl::CompileOptions compile;
  compile.pull_up = o.pull_up;
  compile.cycle_avoidance = o.cycle_avoidance;
  compile.literal_order = o.literal_order;
  compile.lazy_binding = o.lazy_binding;
  compile.deferred_binding = o.deferred_binding;
  compile.failure_memo = o.failure_memo;
  compile.settled_goals = o.settled_goals;
  auto s = load_hddl(files, compile);
  shop::PlanOptions options;
  options.limits = o.limits;
  options.record_tree = o.format == "json" || o.format == "ipc";
  const std::string name = s->problem.name.text;
  shop::PlanResult result;
  {
    auto evaluator = shop::hddl::make_evaluator(s->interpreter);
    shop::Planner planner(s->model.domain, *evaluator);
    try {
      result = planner.plan(s->model.problem, options);
    } catch (const LimitReached& e) {
      fmt::print(stderr, "problem {}: search stopped: {}\n", name, e.what());
      return kLimitReached;
    }
  }  // The search's arrays (network, trails, steps) go before the plan is converted: on a
     // deep plan (Towers pfile_18, 262 143 actions) they are as large as the plan itself.
  const size_t plans = result.plans.size();
  std::string out;
  if (result.plans.empty()) {
    out = o.format == "json" ? "null\n" : fmt::format("; problem {}: no plan\n", name);
  } else {
    plan::Plan p = shop::hddl::hddl_plan(result.plans[0], s->model);
    result.plans.clear();  // the engine's plan and tree (its arena of conses) are converted
    if (o.format == "ipc") {
      out = plan::ipc_plan(p);
    } else if (o.format == "json") {
      out = plan::plan_json(p);
    } else {
      out = fmt::format("; problem {}\n; plan: length {}\n", name, p.actions.size());
      for (const auto& a : p.actions) {
        out += "(" + a.name;
        for (const auto& arg : a.args) out += " " + arg;
        out += ")\n";
      }
    }
  }
  fmt::print("{}", out);
  // The process ends after this command: the session (the HDDL syntax, the compiled domain,
  // the interpreter) is left to the end of the process instead of being freed node by node.
  // A second call in one process frees the first one's.
  static HddlSession* kept_until_exit = nullptr;
  delete kept_until_exit;
  kept_until_exit = s.release();
  // Stats go to stderr where stdout is a plan for other programs (json, ipc).
  if (o.stats)
    fmt::print(o.format == "text" ? stdout : stderr, "; stats {}: plans {}, expansions {}, inferences {}, {:.6f} s, {:.6f} s cpu, {:.6f} s read+compile+search\n",
               name, plans, result.stats.expansions, result.stats.inferences, result.stats.seconds,
               process_cpu_seconds() - cpu_start, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return plans == 0 ? kNoPlan : kPlanFound;
}

int validate_hddl(const HddlFiles& files, const std::string& plan_file, bool steps_only, const SearchLimits& limits) {
  auto s = load_hddl(files);
  plan::Plan p = plan::load_plan_file(plan_file);
  // A CHIMP plan of the translated problem (shopchimp translate): its helper steps out, each
  // action with the SHOP operator's arguments; the goal check (!!%GOAL, internal as every
  // `!!` step) is the verifier's own.
  if (p.planner == "chimp") p = translators::to_shop_plan(p, s->model.domain);
  // A partially ordered plan (CHIMP's) is checked in the dispatcher's earliest-start order,
  // as validate does for SHOP files; for one without times or precedences that is as listed.
  std::vector<lisp::Value> actions;
  for (int i : plan::earliest_start_order(p)) {
    const plan::Action& a = p.actions[static_cast<size_t>(i)];
    if (a.name.starts_with("!!")) continue;
    std::string name = a.name;
    while (!name.empty() && name[0] == '!') name.erase(0, 1);
    std::vector<lisp::Value> items{symbol_of("!" + name)};
    for (const auto& arg : a.args) items.push_back(symbol_of(arg));
    actions.push_back(lisp::list_from(items));
  }
  auto evaluator = shop::hddl::make_evaluator(s->interpreter);
  shop::Planner planner(s->model.domain, *evaluator);
  if (steps_only) {
    // The goal is the precondition of the compiled goal operator: replay it as a last step.
    std::vector<lisp::Value> with_goal = actions;
    with_goal.push_back(lisp::list({lisp::Value::symbol(s->model.goal_action)}));
    const shop::ReplayResult r = planner.replay(s->model.problem, with_goal, limits);
    if (r.ok) {
      fmt::print("valid: {} steps replay and reach the goal\n", actions.size());
      return kPlanFound;
    }
    if (r.failed_step == actions.size()) fmt::print("invalid: the steps replay but the goal does not hold after them\n");
    else fmt::print("invalid: step {} ({}): {}\n", r.failed_step + 1, shop::hddl::spelled(lisp::car(actions[r.failed_step]), s->model), r.reason);
    return kNoPlan;
  }
  const shop::VerifyResult r = planner.verify(s->model.problem, actions, limits, false);
  if (r.ok) {
    fmt::print("valid: a decomposition of the initial task network, {} steps, goal reached\n", actions.size());
    return kPlanFound;
  }
  fmt::print("invalid: no decomposition of the initial task network yields this plan (the deepest search path reproduced the first {} of its {} steps)\n",
             r.matched, actions.size());
  for (const auto& reason : r.reasons) fmt::print("  {}\n", reason);
  return kNoPlan;
}

}  // namespace sc::cli
