// shopchimp translate FILE... [--problem NAME] [--model MODEL] [--parallel] [--fresh-objects N] [--strict]
//                   [--quiet] [--time-limit S] [--memory-limit MB] -o OUT
// Translates a SHOP2 domain and one of its problems into a CHIMP domain (OUT.ddl) and
// problem (OUT.pdl). Every approximation is reported on stderr as file:line:col of the SHOP
// form, then a one-screen summary says what was kept and whether the translation is exact.
// --strict turns any approximation into exit code 2; --quiet prints only the summary. A
// limit reached while loading or translating ends with exit code 3 and writes nothing.
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/hddl_input.hpp"
#include "api/shop_session.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"
#include "translators/shop_to_chimp.hpp"

namespace sc::cli {
namespace {

struct TranslateOptions {
  std::vector<std::string> files;
  std::string problem;
  std::string model;
  std::string output;
  bool parallel = false;
  size_t fresh_objects = translators::TranslationOptions{}.fresh_objects;
  bool strict = false;
  bool quiet = false;
  SearchLimits limits;
};

int run(const TranslateOptions& o) {
  std::unique_ptr<api::ShopSession> session;
  std::unique_ptr<HddlSession> hddl;
  const shop::Domain* domain = nullptr;
  const shop::Problem* chosen = nullptr;
  if (auto files = hddl_files(o.files)) {
    // The plain reading of HDDL in SHOP terms: the search techniques of shop/hddl add
    // bookkeeping tasks and predicates that mean nothing to CHIMP.
    shop::hddl::CompileOptions plain;
    plain.pull_up = plain.literal_order = plain.lazy_binding = plain.cycle_avoidance = plain.failure_memo = false;
    plain.deferred_binding = plain.settled_goals = false;
    hddl = load_hddl(*files, plain);
    domain = &hddl->model.domain;
    chosen = &hddl->model.problem;
  } else {
    session = std::make_unique<api::ShopSession>();
    session->load(o.files, o.limits);
    auto problems = session->select(o.problem);
    if (problems.empty()) throw Error("no problem is defined in the given files");
    if (problems.size() > 1 && o.problem.empty())
      throw Error(fmt::format("the files define {} problems: choose one with --problem", problems.size()));
    chosen = problems.front();
    domain = &session->domain_for(*chosen, "");
  }
  const shop::Problem& problem = *chosen;
  std::optional<plan::ExecutionModel> model;
  translators::TranslationOptions options;
  options.parallel = o.parallel;
  options.fresh_objects = o.fresh_objects;
  options.limits = o.limits;
  if (!o.model.empty()) {
    model = plan::ExecutionModel::load(o.model);
    options.model = &*model;
  }
  auto result = translators::translate_shop_to_chimp(*domain, problem, options);
  if (!o.quiet)
    for (const auto& w : result.warnings) fmt::print(stderr, "{}\n", w);
  fmt::print(stderr, "{}", result.summary);
  if (o.strict && !result.report.exact()) {
    fmt::print(stderr, "error: --strict: the translation is not exact; no files written\n");
    return kBadInput;
  }
  write_files({{o.output + ".ddl", result.domain_text}, {o.output + ".pdl", result.problem_text}});
  if (!o.quiet) fmt::print("wrote {0}.ddl and {0}.pdl\n", o.output);
  return kPlanFound;
}

}  // namespace

void add_translate_command(CLI::App& app) {
  auto options = std::make_shared<TranslateOptions>();
  CLI::App* cmd = app.add_subcommand("translate", "Translate a SHOP2 domain and problem into CHIMP .ddl/.pdl files");
  cmd->add_option("files", options->files, "SHOP files loaded in order: domain, helpers, problems")->required();
  cmd->add_option("--problem", options->problem, "problem to translate (read like a Lisp symbol)");
  cmd->add_option("--model", options->model,
                  "execution model (docs/execution-model.md): Duration in ms and ResourceUsage of every operator");
  cmd->add_flag("--parallel", options->parallel,
                "keep only the planning order of ordered subtasks (no Before): CHIMP may run them in parallel");
  cmd->add_option("--fresh-objects", options->fresh_objects,
                  "new constants for the fresh names methods pass to subtasks (each taken once in a plan)")
      ->check(CLI::Range(size_t{1}, size_t{1000}))
      ->capture_default_str();
  cmd->add_flag("--strict", options->strict, "exit with code 2 when the translation is not exact");
  cmd->add_flag("--quiet", options->quiet, "print only the summary");
  // As for a search, loading and translating each have the whole limit.
  add_limit_options(*cmd, options->limits, "for loading, and again for translating", /*with_nodes=*/false);
  cmd->add_option("-o,--output", options->output, "output path without extension (writes OUT.ddl and OUT.pdl)")
      ->required()->check(kNonEmptyPath);
  cmd->callback([options] { exit_code = run(*options); });
}

}  // namespace sc::cli
