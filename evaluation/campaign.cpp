#include "evaluation/campaign.hpp"

#include <fmt/format.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "evaluation/campaign_file.hpp"
#include "evaluation/report.hpp"
#include "evaluation/result_record.hpp"
#include "plan/gantt_svg.hpp"
#include "plan/json_writer.hpp"
#include "support/diagnostic.hpp"
#include "support/output_file.hpp"

namespace sc::evaluation {

namespace fs = std::filesystem;

namespace {

constexpr const char* kCampaignFile = "campaign.tsv";
constexpr const char* kRecordFile = "result.tsv";

// Every file is written under a temporary name and renamed (support/output_file.hpp): a
// reader (or a resumed run) sees the old file or the whole new one, never half of it.
void write_text(const fs::path& path, const std::string& text) { write_file(path.string(), text); }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(fmt::format("cannot read {}", path.string()));
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path problem_dir(const fs::path& out, const std::string& problem) { return out / "problems" / file_stem(problem); }

// The campaign folder's description: created by the first run, then compared.
void claim_folder(const fs::path& out, const std::string& description) {
  fs::create_directories(out / "problems");
  fs::path file = out / kCampaignFile;
  if (!fs::exists(file)) {
    write_text(file, description);
    return;
  }
  if (read_text(file) != description)
    throw Error(fmt::format(
        "{} holds a different campaign (other problems, pipelines or settings in {}): choose another --out folder",
        out.string(), file.string()));
}

// The records of the finished problems, in campaign order.
std::vector<ProblemRecord> finished_records(const fs::path& out, const std::vector<std::string>& problems) {
  std::vector<ProblemRecord> records;
  for (const auto& problem : problems) {
    fs::path file = problem_dir(out, problem) / kRecordFile;
    if (fs::exists(file)) records.push_back(load_record(file.string()));
  }
  return records;
}

void store_problem(const fs::path& dir, const ProblemResult& result) {
  fs::create_directories(dir);
  std::vector<const plan::Plan*> plans;
  for (const auto& r : result.pipelines) {
    fs::path json = dir / (file_stem(r.pipeline) + ".json");
    if (r.plan) {
      write_text(json, plan::plan_json(*r.plan));
      plans.push_back(&*r.plan);
    } else {
      fs::remove(json);  // a stale plan of an interrupted earlier attempt
    }
  }
  write_text(dir / "gantt.svg", plan::gantt_comparison_svg(plans, result.problem));
  write_text(dir / kRecordFile, record_text(make_record(result)));
}

std::string outcome_summary(const ProblemRecord& record) {
  size_t plans = 0;
  size_t valid = 0;
  for (const auto& r : record.rows) {
    plans += r.has_plan() ? 1 : 0;
    valid += r.valid == "yes" ? 1 : 0;
  }
  return fmt::format("{} plans of {} pipelines, {} valid", plans, record.rows.size(), valid);
}

// Plans one problem and stores it; the summary line for the progress display.
std::string plan_problem(const ProblemEntry& entry, Pipelines& pipelines, const fs::path& dir, Progress& progress) {
  ProblemResult result = pipelines.run(entry, [&](const std::string& name) { progress.pipeline(name); });
  result.problem = entry.name;
  store_problem(dir, result);
  return outcome_summary(make_record(result));
}

// The same in a child process. A child that dies leaves a record saying so; bad input
// (exit code 2, its message already printed by the child) stops the campaign.
std::string plan_problem_isolated(const ProblemEntry& entry, Pipelines& pipelines, const fs::path& dir,
                                  Progress& progress) {
  std::fflush(nullptr);
  pid_t child = ::fork();
  if (child < 0) throw Error("cannot start a process to plan " + entry.name);
  if (child == 0) {
    int code = 0;
    try {
      plan_problem(entry, pipelines, dir, progress);
    } catch (const Error& e) {
      std::fprintf(stderr, "\n%s\n", e.render().c_str());
      code = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "\nerror while planning %s: %s\n", entry.name.c_str(), e.what());
      code = 4;
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  int status = 0;
  while (::waitpid(child, &status, 0) < 0)
    if (errno != EINTR) throw Error("lost the process planning " + entry.name);
  if (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM || WTERMSIG(status) == SIGHUP)) {
    // The campaign itself is being stopped: leave the problem unfinished, so a resume redoes it.
    std::signal(WTERMSIG(status), SIG_DFL);
    std::raise(WTERMSIG(status));
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return outcome_summary(load_record((dir / kRecordFile).string()));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 2)
    throw Error(fmt::format("problem {}: bad input (see the message above)", entry.name));
  std::string how = WIFSIGNALED(status) ? fmt::format("killed by signal {}", WTERMSIG(status))
                                        : fmt::format("exited with code {}", WEXITSTATUS(status));
  ProblemResult died;
  died.problem = entry.name;
  for (const auto& name : pipelines.names()) {
    PipelineResult r;
    r.pipeline = name;
    r.outcome = Outcome::Error;
    r.detail = "the planning process " + how;
    r.measured = false;
    died.pipelines.push_back(std::move(r));
  }
  store_problem(dir, died);
  return outcome_summary(make_record(died));
}



}  // namespace

CampaignRun run_campaign(const std::vector<ProblemEntry>& problems, Pipelines& pipelines,
                         const CampaignOptions& options, Progress& progress) {
  check_unique_names(problems);
  CampaignDescription description{pipelines.names(), options.settings, {}};
  for (const auto& p : problems) description.problems.push_back(p.name);
  const fs::path out(options.out);
  claim_folder(out, campaign_text(description));

  CampaignRun run;
  std::vector<const ProblemEntry*> todo;
  for (size_t i = 0; i < problems.size(); ++i) {
    if (!in_shard(i, options.shard)) continue;
    ++run.in_shard;
    if (fs::exists(problem_dir(out, problems[i].name) / kRecordFile))
      ++run.resumed;
    else
      todo.push_back(&problems[i]);
  }
  progress.resumed(run.resumed);
  for (const ProblemEntry* entry : todo) {
    progress.start(entry->name);
    fs::path dir = problem_dir(out, entry->name);
    std::string summary = options.isolate ? plan_problem_isolated(*entry, pipelines, dir, progress)
                                          : plan_problem(*entry, pipelines, dir, progress);
    ++run.planned;
    progress.finish(entry->name, summary);
    // Kept current so an interrupted campaign still leaves a usable table.
    const std::vector<ProblemRecord> records = finished_records(out, description.problems);
    write_text(out / "results.csv", results_csv(records));
    write_text(out / "linearisations.csv", linearisations_csv(records));
  }
  progress.close();
  write_campaign_outputs(options.out);
  return run;
}

void write_campaign_outputs(const std::string& dir) {
  const fs::path out(dir);
  CampaignDescription campaign = load_campaign((out / kCampaignFile).string());
  ReportInput input;
  input.pipelines = campaign.pipelines;
  input.settings = campaign.settings;
  input.problems = campaign.problems;
  input.records = finished_records(out, campaign.problems);
  for (const auto& record : input.records) {
    fs::path svg = problem_dir(out, record.problem) / "gantt.svg";
    input.gantt[record.problem] = fs::exists(svg) ? read_text(svg) : std::string();
    input.plan_files[record.problem] = (fs::path("problems") / file_stem(record.problem)).string();
  }
  write_text(out / "results.csv", results_csv(input.records));
  write_text(out / "linearisations.csv", linearisations_csv(input.records));
  write_text(out / "report.md", report_markdown(input));
  write_text(out / "report.html", report_html(input));
}

std::vector<std::string> merge_campaigns(const std::vector<std::string>& shards, const std::string& out) {
  if (shards.empty()) throw Error("--merge needs at least one shard folder");
  std::string description;
  std::string first;
  for (const auto& shard : shards) {
    fs::path file = fs::path(shard) / kCampaignFile;
    if (!fs::exists(file)) throw Error(fmt::format("{} is not a campaign folder (no {})", shard, kCampaignFile));
    std::string text = read_text(file);
    load_campaign(file.string());  // well-formed
    if (description.empty()) {
      description = text;
      first = file.string();
    } else if (text != description) {
      throw Error(fmt::format("{} and {} describe different campaigns: only shards of one campaign can be merged",
                              first, file.string()));
    }
  }
  CampaignDescription campaign = load_campaign(first);
  const fs::path target(out);
  claim_folder(target, description);
  std::vector<std::string> missing;
  for (const auto& problem : campaign.problems) {
    fs::path to = problem_dir(target, problem);
    if (fs::exists(to / kRecordFile)) continue;
    bool found = false;
    for (const auto& shard : shards) {
      fs::path from = problem_dir(shard, problem);
      if (fs::absolute(from) == fs::absolute(to) || !fs::exists(from / kRecordFile)) continue;
      fs::create_directories(to);
      for (const auto& file : fs::directory_iterator(from))
        if (file.path().filename() != kRecordFile)
          write_text(to / file.path().filename(), read_text(file.path()));
      // The record last: the problem counts as finished only once its plans are there.
      write_text(to / kRecordFile, read_text(from / kRecordFile));
      found = true;
      break;
    }
    if (!found) missing.push_back(problem);
  }
  write_campaign_outputs(out);
  return missing;
}

}  // namespace sc::evaluation
