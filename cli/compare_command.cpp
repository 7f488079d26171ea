// shopchimp compare SHOP-FILE... --model MODEL [--problem NAME... | --all-problems | --manifest FILE]
//                   [--chimp-domain DDL --chimp-problem PDL] [--time-limit S] [--memory-limit MB]
//                   [--out DIR [--shard I/N]] [--format text|markdown|json] [--gantt FILE.svg]
// shopchimp compare --merge DIR... --out DIR
// Plans each problem with every pipeline (cli/compare_pipelines.hpp) under one model and
// puts plan length, makespan (ms), planning time, maximal parallelism and validity side by
// side. Without --out: a table per problem on stdout (and --gantt draws the plans). With
// --out: a campaign (evaluation/campaign.hpp) with progress, resume, shards and reports.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <set>

#include "cli/chimp_options.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/compare_pipelines.hpp"
#include "cli/shop_session.hpp"
#include "evaluation/campaign.hpp"
#include "evaluation/result_record.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/json.hpp"
#include "support/ascii.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"

namespace sc::cli {

namespace {

struct CompareOptions {
  std::vector<std::string> files;  // SHOP domain, helpers, problems: loaded in order
  std::string model;
  std::vector<std::string> problems;
  bool all_problems = false;
  std::string manifest;
  std::string chimp_domain;
  std::string chimp_problem;
  SearchLimits limits;
  bool no_hint = false;   // the decomposition check without CHIMP's tree as a hint
  ChimpSearchArgs chimp;  // how the CHIMP pipelines search
  std::string out;
  std::string shard;
  std::vector<std::string> merge;
  std::string format = "text";
  std::string gantt;
};

// Problem names of `files` in definition order, each read from a fresh session.
std::vector<std::string> problem_names(const std::vector<std::string>& files) {
  auto session = std::make_unique<ShopSession>();
  session->load(files);
  std::vector<std::string> out;
  for (const auto& p : session->loader.problems()) out.push_back(lisp::SymbolTable::global().name(p.name));
  return out;
}

std::vector<evaluation::ProblemEntry> command_line_problems(const CompareOptions& o) {
  std::vector<std::string> defined = problem_names(o.files);
  if (defined.empty()) throw Error("the SHOP files define no problem (defproblem / make-problem)");
  std::vector<std::string> chosen;
  if (o.all_problems) {
    chosen = defined;
  } else if (!o.problems.empty()) {
    for (const auto& name : o.problems) {
      auto it = std::find(defined.begin(), defined.end(), ascii_upper(name));
      if (it == defined.end())
        throw Error(fmt::format("--problem {}: the SHOP files define no such problem (defined: {})", name,
                                fmt::join(defined, ", ")));
      chosen.push_back(*it);
    }
  } else if (defined.size() == 1) {
    chosen = defined;
  } else {
    throw Error(fmt::format("the SHOP files define {} problems: choose with --problem NAME... or --all-problems",
                            defined.size()));
  }
  std::vector<evaluation::ProblemEntry> out;
  for (const auto& name : chosen) out.push_back({name, o.files, {}, o.chimp_domain, o.chimp_problem});
  return out;
}

std::vector<evaluation::ProblemEntry> manifest_problems(const CompareOptions& o) {
  const size_t shared = problem_names(o.files).size();
  std::vector<evaluation::ProblemEntry> out;
  for (const auto& line : evaluation::load_manifest(o.manifest)) {
    std::vector<std::string> files = o.files;
    files.push_back(line.file);
    std::vector<std::string> all = problem_names(files);
    // The problem file's own problems come after those of the shared files.
    std::vector<std::string> own(all.begin() + static_cast<std::ptrdiff_t>(std::min(shared, all.size())), all.end());
    if (line.names.empty()) {
      if (own.empty()) throw Error(fmt::format("{} defines no problem", line.file), line.file_loc);
      for (const auto& name : own) out.push_back({name, files, line.file_loc, line.chimp_domain, line.chimp_problem});
      continue;
    }
    for (size_t i = 0; i < line.names.size(); ++i) {
      auto it = std::find(own.begin(), own.end(), ascii_upper(line.names[i]));
      if (it == own.end())
        throw Error(fmt::format("{} defines no problem {} (it defines: {})", line.file, line.names[i],
                                own.empty() ? std::string("none") : fmt::format("{}", fmt::join(own, ", "))),
                    line.name_locs[i]);
      out.push_back({*it, files, line.name_locs[i], line.chimp_domain, line.chimp_problem});
    }
  }
  return out;
}

// Plain table of one problem's rows for the terminal.
std::string text_table(const evaluation::ProblemRecord& record) {
  std::vector<std::vector<std::string>> table{
      {"pipeline", "actions", "makespan (ms)", "planning (ms)", "max parallelism", "valid", "failing linearisations",
       "status"}};
  for (const auto& r : record.rows)
    table.push_back({r.pipeline, r.actions, r.makespan_ms, r.planning_ms, r.max_parallelism, r.valid,
                     r.failing_linearisations, r.status});
  std::vector<size_t> width(table[0].size(), 0);
  for (const auto& line : table)
    for (size_t c = 0; c + 1 < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::string out;
  for (const auto& line : table) {
    std::string text = fmt::format("{:<{}}", line[0], width[0]);
    for (size_t c = 1; c + 1 < line.size(); ++c) text += fmt::format("  {:>{}}", line[c], width[c]);
    out += text + "  " + line.back() + "\n";
  }
  return out;
}

std::string markdown_table(const evaluation::ProblemRecord& record) {
  std::string out =
      "| pipeline | actions | makespan (ms) | planning (ms) | max parallelism | valid | failing linearisations | status "
      "|\n|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const auto& r : record.rows)
    out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} |\n", r.pipeline, r.actions, r.makespan_ms,
                       r.planning_ms, r.max_parallelism, r.valid, r.failing_linearisations, r.status);
  return out;
}

std::string json_rows(const evaluation::ProblemRecord& record) {
  std::string out;
  for (size_t i = 0; i < record.rows.size(); ++i) {
    const auto& r = record.rows[i];
    auto num = [](const std::string& v) { return v == "-" ? std::string("null") : v; };
    // "F/N" as {"failing": F, "samples": N}.
    const size_t slash = r.failing_linearisations.find('/');
    std::string linearisations =
        slash == std::string::npos
            ? std::string("null")
            : fmt::format("{{\"failing\": {}, \"samples\": {}}}", r.failing_linearisations.substr(0, slash),
                          r.failing_linearisations.substr(slash + 1));
    out += fmt::format(
        "  {{\"problem\": {}, \"pipeline\": {}, \"actions\": {}, \"makespan_ms\": {}, \"planning_ms\": {}, "
        "\"max_parallelism\": {}, \"valid\": {}, \"linearisations\": {}, \"status\": {}, \"detail\": {}}}",
        plan::json_quote(record.problem), plan::json_quote(r.pipeline), num(r.actions), num(r.makespan_ms),
        num(r.planning_ms), num(r.max_parallelism), plan::json_quote(r.valid), linearisations,
        plan::json_quote(r.status), plan::json_quote(r.detail));
    out += i + 1 < record.rows.size() ? ",\n" : "\n";
  }
  return out;
}

// The heading and text of a translation summary as compare shows it on stderr.
std::string summary_text(const std::string& domain, bool parallel, const std::string& problem,
                         const std::string& summary) {
  return fmt::format("translation of domain {}{} (with problem {}; `shopchimp translate` lists its warnings):\n{}",
                     domain, parallel ? " --parallel" : "", problem, summary);
}

// Printed: each domain's summary once per mode, for the first problem translated with it.
TranslationSummarySink printed_summaries() {
  auto shown = std::make_shared<std::set<std::pair<std::string, bool>>>();
  return [shown](const std::string& domain, bool parallel, const std::string& problem, const std::string& summary) {
    if (shown->insert({domain, parallel}).second)
      fmt::print(stderr, "{}", summary_text(domain, parallel, problem, summary));
  };
}

// A campaign plans each problem in its own process, so "once" is kept in the folder:
// DIR/translations/DOMAIN[-parallel].txt is written, and printed, when it is not there yet.
TranslationSummarySink campaign_summaries(const std::string& out) {
  return [out](const std::string& domain, bool parallel, const std::string& problem, const std::string& summary) {
    const std::filesystem::path dir = std::filesystem::path(out) / "translations";
    const std::filesystem::path file = dir / (evaluation::file_stem(domain) + (parallel ? "-parallel" : "") + ".txt");
    if (std::filesystem::exists(file)) return;
    std::filesystem::create_directories(dir);
    const std::string text = summary_text(domain, parallel, problem, summary);
    write_file(file.string(), text);
    fmt::print(stderr, "\n{}", text);
  };
}

// One problem or a few, printed: no campaign folder.
int print_comparison(const std::vector<evaluation::ProblemEntry>& problems, evaluation::Pipelines& pipelines,
                     const CompareOptions& o, const TimingModel& model) {
  if (!o.gantt.empty() && problems.size() != 1)
    throw Error("--gantt draws one problem: choose it with --problem, or use --out for a campaign report");
  std::string json;
  bool all_planned = true;
  for (size_t i = 0; i < problems.size(); ++i) {
    evaluation::ProblemResult result = pipelines.run(problems[i], [](const std::string&) {});
    evaluation::ProblemRecord record = evaluation::make_record(result);
    for (const auto& r : result.pipelines)
      all_planned = all_planned && (r.plan.has_value() || r.outcome == evaluation::Outcome::Unavailable);
    if (o.format == "json") {
      json += json_rows(record);
      if (i + 1 < problems.size() && !json.empty()) json.insert(json.size() - 1, ",");
      continue;
    }
    if (i > 0) fmt::print("\n");
    fmt::print("problem {} (size {}), model {} (durations in {}, shown in ms), CHIMP options: {}\n", record.problem,
               record.size, model.path, model.unit(), describe(o.chimp));
    fmt::print("{}", o.format == "markdown" ? markdown_table(record) : text_table(record));
    for (const auto& r : record.rows)
      if (r.status == "ok" && !r.detail.empty()) fmt::print("  {}: {}\n", r.pipeline, r.detail);
    if (!o.gantt.empty()) {
      std::vector<const plan::Plan*> plans;
      for (const auto& r : result.pipelines)
        if (r.plan) plans.push_back(&*r.plan);
      write_file(o.gantt, plan::gantt_comparison_svg(plans, record.problem));
    }
  }
  if (o.format == "json") fmt::print("[\n{}]\n", json);
  return all_planned ? kPlanFound : kNoPlan;
}

int run(const CompareOptions& o) {
  if (!o.merge.empty()) {
    if (o.out.empty()) throw Error("--merge needs --out DIR for the joined campaign");
    if (!o.files.empty() || !o.model.empty())
      throw Error("--merge joins finished shard folders: give no SHOP files or --model");
    std::vector<std::string> missing = evaluation::merge_campaigns(o.merge, o.out);
    fmt::print("merged {} folders into {}; report: {}/report.html\n", o.merge.size(), o.out, o.out);
    if (!missing.empty()) fmt::print(stderr, "not finished in any shard: {}\n", fmt::join(missing, " "));
    return missing.empty() ? kPlanFound : kNoPlan;
  }
  if (o.files.empty()) throw Error("nothing to compare: give the SHOP files (domain, helpers, problems)");
  if (o.model.empty()) throw Error("compare needs --model MODEL: the durations and resources every pipeline uses");
  if (!o.manifest.empty() && (o.all_problems || !o.problems.empty() || !o.chimp_domain.empty()))
    throw Error("--manifest lists the problems (and their CHIMP files): give no --problem, --all-problems or "
                "--chimp-domain with it");
  if (o.chimp_domain.empty() != o.chimp_problem.empty())
    throw Error("the hand-written CHIMP pipeline needs both --chimp-domain and --chimp-problem");
  if (!o.shard.empty() && o.out.empty()) throw Error("--shard needs --out DIR");
  TimingModel model = TimingModel::load(o.model);
  std::vector<evaluation::ProblemEntry> problems = o.manifest.empty() ? command_line_problems(o) : manifest_problems(o);
  evaluation::check_unique_names(problems);

  PipelineSettings settings;
  settings.model = &model;
  settings.limits = o.limits;
  settings.tree_hint = !o.no_hint;
  settings.chimp = planner_options(o.chimp);
  if (!o.chimp_domain.empty() && problems.size() != 1)
    throw Error("--chimp-domain/--chimp-problem belong to one SHOP problem: choose it with --problem, or give "
                "them per problem file in a --manifest");
  settings.hand_written_chimp = std::any_of(problems.begin(), problems.end(),
                                            [](const evaluation::ProblemEntry& p) { return !p.chimp_domain.empty(); });
  settings.translation_summary = o.out.empty() ? printed_summaries() : campaign_summaries(o.out);
  auto pipelines = make_compare_pipelines(settings);
  if (o.out.empty()) return print_comparison(problems, *pipelines, o, model);

  evaluation::CampaignOptions campaign;
  campaign.out = o.out;
  campaign.isolate = true;
  if (!o.shard.empty()) campaign.shard = evaluation::parse_shard(o.shard);
  campaign.settings = {{"model", model.path},
                       {"time unit of the model", model.unit()},
                       {"time limit per pipeline", o.limits.time_seconds > 0 ? fmt::format("{} s", o.limits.time_seconds) : "none"},
                       {"node limit per pipeline", o.limits.nodes > 0 ? fmt::format("{}", o.limits.nodes) : "none"},
                       {"memory limit", o.limits.memory_mb > 0 ? fmt::format("{} MB", o.limits.memory_mb) : "none"},
                       {"CHIMP options", describe(o.chimp)}};
  if (o.no_hint) campaign.settings.emplace_back("decomposition check", "without the plan's tree as a hint (--no-hint)");
  size_t in_shard = 0;
  for (size_t i = 0; i < problems.size(); ++i) in_shard += evaluation::in_shard(i, campaign.shard) ? 1 : 0;
  evaluation::Progress progress(stderr, ::isatty(STDERR_FILENO) != 0, in_shard);
  evaluation::CampaignRun done = evaluation::run_campaign(problems, *pipelines, campaign, progress);
  fmt::print("{} problems in this run: {} planned, {} already finished; results: {}/results.csv, report: {}/report.html\n",
             done.in_shard, done.planned, done.resumed, o.out, o.out);
  return kPlanFound;
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare",
      "Compare planners under one model: SHOP2 serial, SHOP2 + post-passes, CHIMP on the translated and on a "
      "hand-written domain; one problem as a table, or a campaign with --out");
  command->add_option("files", o->files, "SHOP files loaded in order: domain, helpers, problems");
  command->add_option("--model", o->model,
                      "execution model: resources and durations of every operator (docs/execution-model.md)");
  command->add_option("--problem", o->problems, "problem(s) to plan (read like Lisp symbols)");
  command->add_flag("--all-problems", o->all_problems, "plan every problem the files define");
  command->add_option("--manifest", o->manifest,
                      "file listing problem files, one a line: PROBLEM-FILE [NAME...] (see docs/evaluation.md)");
  command->add_option("--chimp-domain", o->chimp_domain, "hand-written CHIMP domain (.ddl) for the `chimp` pipeline");
  command->add_option("--chimp-problem", o->chimp_problem, "hand-written CHIMP problem (.pdl)");
  add_limit_options(*command, o->limits, "per pipeline and problem");
  add_chimp_search_options(*command, o->chimp);
  command->add_flag("--no-hint", o->no_hint,
                    "check chimp-translated's plans without CHIMP's decomposition tree ordering the check's choices "
                    "(same verdicts, to measure; docs/validate.md)");
  command->add_option("--out", o->out, "campaign folder: results.csv, report.md, report.html, plans; resumable");
  command->add_option("--shard", o->shard, "I/N: plan only problems I, I+N, I+2N, ... (1-based) of the campaign");
  command->add_option("--merge", o->merge, "join these shard folders of one campaign into --out");
  add_format_option(*command, o->format, {"text", "markdown", "json"}, "without --out");
  command->add_option("--gantt", o->gantt, "without --out: write the plans' Gantt charts to this SVG file");
  command->callback([o] { exit_code = run(*o); });
}

}  // namespace sc::cli
