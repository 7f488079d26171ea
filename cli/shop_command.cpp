// shopchimp shop FILE... [--problem NAME] [--domain NAME] [--which MODE] [--optimize-cost]
//                [--time-limit S] [--node-limit N] [--memory-limit MB] [--tree]
//                [--format text|lisp|json|ipc] [--stats]
// Loads the files in order as Lisp's `load` would and plans the named problem, or every
// problem defined, with SHOP3's semantics. Exit: 0 plan found, 1 no plan, 2 bad input,
// 3 a limit stopped the search.
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/hddl_input.hpp"
#include "cli/shop_output.hpp"
#include "api/shop_session.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/json_writer.hpp"
#include "support/diagnostic.hpp"

namespace sc::cli {
namespace {

struct ShopOptions {
  std::vector<std::string> files;
  std::string problem;
  std::string domain;
  std::string which = "first";
  bool optimize_cost = false;
  SearchLimits limits;
  bool tree = false;
  std::string format = "text";
  bool stats = false;
  bool no_pull_up = false;
  bool no_cycle_avoidance = false;
  bool no_literal_order = false;
  bool no_lazy_binding = false;
  bool no_deferred_binding = false;
  bool no_failure_memo = false;
  bool no_settled_goals = false;
};

std::string render(const ShopOptions& o, const std::string& name, const shop::PlanResult& result) {
  if (o.format == "lisp") return lisp_plans(result);
  if (o.format == "text") return text_plans(name, result, o.tree);
  std::string out;
  for (const auto& found : result.plans) {
    out += plan::ipc_plan(to_plan_model(found, name));
    if (!out.empty() && out.back() != '\n') out += '\n';
  }
  if (result.plans.empty()) out += fmt::format("; problem {}: no plan\n", name);
  return out;
}

// --format json prints one JSON document: the plan object (or null) when one problem is
// planned for one plan, else an array of every plan found (each names its problem).
class JsonPlans {
 public:
  JsonPlans(shop::PlanOptions::Which which, size_t problems)
      : single_(problems == 1 && (which == shop::PlanOptions::Which::First || which == shop::PlanOptions::Which::Shallowest ||
                                  which == shop::PlanOptions::Which::IdFirst)) {}
  void add(const std::string& name, const shop::PlanResult& result) {
    for (const auto& found : result.plans) {
      std::string doc = plan::plan_json(to_plan_model(found, name));
      while (!doc.empty() && doc.back() == '\n') doc.pop_back();
      docs_.push_back(std::move(doc));
    }
  }
  [[nodiscard]] std::string document() const {
    if (single_) return (docs_.empty() ? std::string("null") : docs_[0]) + "\n";
    std::string out = "[";
    for (size_t i = 0; i < docs_.size(); ++i) out += (i > 0 ? ",\n" : "\n") + docs_[i];
    return out + "\n]\n";
  }

 private:
  bool single_;
  std::vector<std::string> docs_;
};

int run(const ShopOptions& o) {
  // HDDL input (an HDDL domain and problem) goes through the HDDL front end (docs/hddl.md).
  if (auto hddl = hddl_files(o.files)) {
    if (o.format == "lisp" || o.tree || o.optimize_cost || o.which != "first" || !o.problem.empty() || !o.domain.empty())
      throw Error("HDDL input plans the first plan only: --format text|json|ipc, --stats and the limits apply; "
                  "--tree, --which, --optimize-cost, --problem and --domain do not");
    HddlPlanOptions h;
    h.format = o.format;
    h.limits = o.limits;
    h.stats = o.stats;
    h.pull_up = !o.no_pull_up;
    h.cycle_avoidance = !o.no_cycle_avoidance;
    h.literal_order = !o.no_literal_order;
    h.lazy_binding = !o.no_lazy_binding;
    h.deferred_binding = !o.no_deferred_binding;
    h.failure_memo = !o.no_failure_memo;
    h.settled_goals = !o.no_settled_goals;
    return plan_hddl(*hddl, h);
  }
  auto which = shop::PlanOptions::parse_which(o.which);
  if (!which) throw Error(fmt::format("--which: expected first, all, shallowest, all-shallowest, id-first or id-all but found '{}'", o.which));
  shop::PlanOptions options;
  options.which = *which;
  options.optimize_cost = o.optimize_cost;
  options.limits = o.limits;
  options.record_tree = o.tree || o.format == "json" || o.format == "ipc";

  auto session = std::make_unique<api::ShopSession>();
  session->load(o.files, options.limits);
  int code = kPlanFound;
  const auto problems = session->select(o.problem);
  JsonPlans json(options.which, problems.size());
  for (const shop::Problem* problem : problems) {
    const std::string name = lisp::SymbolTable::global().name(problem->name);
    const shop::Domain& domain = session->domain_for(*problem, o.domain);
    shop::Planner planner(domain, session->interpreter);
    shop::PlanResult result;
    try {
      result = planner.plan(*problem, options);
    } catch (const LimitReached& e) {
      fmt::print(stderr, "problem {}: search stopped: {}\n", name, e.what());
      code = std::max(code, static_cast<int>(kLimitReached));
      continue;
    }
    if (o.format == "json") json.add(name, result);
    else fmt::print("{}", render(o, name, result));
    if (o.stats)
      fmt::print(o.format == "json" ? stderr : stdout, "; stats {}: plans {}, expansions {}, inferences {}, {:.6f} s\n", name, result.plans.size(),
                 result.stats.expansions, result.stats.inferences, result.stats.seconds);
    if (result.plans.empty() && code == kPlanFound) code = kNoPlan;
  }
  if (o.format == "json") fmt::print("{}", json.document());
  return code;
}

}  // namespace

void add_shop_command(CLI::App& app) {
  auto opts = std::make_shared<ShopOptions>();
  auto* cmd = app.add_subcommand("shop", "Plan SHOP2/SHOP3 problems (files loaded in order: domain, helpers, problems), or an HDDL domain and problem");
  cmd->add_option("files", opts->files, "Lisp files defining the domain, helper functions and problems; or an HDDL domain and problem file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--problem", opts->problem, "problem to plan, read like a Lisp symbol (default: every problem in order)");
  cmd->add_option("--domain", opts->domain, "domain to use (as find-plans :domain; default: the problem's, else the last defined)");
  cmd->add_option("--which", opts->which, "first | all | shallowest | all-shallowest | id-first | id-all")->capture_default_str();
  cmd->add_flag("--optimize-cost", opts->optimize_cost, "branch and bound on plan cost");
  add_limit_options(*cmd, opts->limits, "per problem");
  cmd->add_flag("--tree", opts->tree, "print the decomposition tree");
  add_format_option(*cmd, opts->format, {"text", "lisp", "json", "ipc"},
                    "json: one document: a plan, null, or an array of plans");
  cmd->add_flag("--stats", opts->stats, "print search statistics");
  cmd->add_flag("--no-pull-up", opts->no_pull_up, "HDDL input: do not pull action preconditions up into their methods");
  cmd->add_flag("--no-cycle-avoidance", opts->no_cycle_avoidance, "HDDL input: let recursive task instances recur under the same state (plain SHOP search)");
  cmd->add_flag("--no-literal-order", opts->no_literal_order, "HDDL input: keep method precondition atoms in the written order");
  cmd->add_flag("--no-lazy-binding", opts->no_lazy_binding, "HDDL input: solve a method's whole precondition at once (plain SHOP)");
  cmd->add_flag("--no-failure-memo", opts->no_failure_memo,
                "HDDL input: retry a left- or middle-recursive instance that failed under the same state at the same point");
  cmd->add_flag("--no-settled-goals", opts->no_settled_goals,
                "HDDL input: check the goal only at the end, not the literals no later initial task can change");
  cmd->add_flag("--no-deferred-binding", opts->no_deferred_binding, "HDDL input: bind a variable only passed to subtasks in its own method");
  cmd->callback([opts] { exit_code = run(*opts); });
}

}  // namespace sc::cli
