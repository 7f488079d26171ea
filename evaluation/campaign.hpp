#pragma once
// Batch campaigns: every problem of a list planned by every pipeline, written into one
// output folder that is also the campaign's state, so a run can be interrupted and resumed
// and shards run elsewhere can be merged.
//
// Folder layout:
//   campaign.tsv                  the campaign: pipelines, settings, every problem in order
//                                 (the same for all shards; a resume must match it)
//   problems/<problem>/result.tsv the finished problem's record (evaluation/result_record.hpp),
//                                 written last and renamed into place: its presence is what
//                                 "finished" means
//   problems/<problem>/<pipeline>.json   each plan (plan/json_writer.hpp)
//   problems/<problem>/gantt.svg  all pipelines' Gantt charts on one time axis
//   results.csv, linearisations.csv, report.md, report.html  rebuilt from the records after
//                                 every run
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "evaluation/pipeline.hpp"
#include "evaluation/problem_set.hpp"
#include "evaluation/progress.hpp"

namespace sc::evaluation {

// Settings shown in the report and compared on resume, e.g. {"model", "pr2.model"}.
using Settings = std::vector<std::pair<std::string, std::string>>;

struct CampaignOptions {
  std::string out;  // output folder, created when missing
  Shard shard;
  Settings settings;
  // Plan each problem in a forked child process: every problem then starts from the same
  // process state (the same gensym counters whatever ran before, so sharded, resumed and
  // whole runs write the same plans), and a crash costs one problem, not the campaign.
  bool isolate = false;
};

struct CampaignRun {
  size_t in_shard = 0;  // problems this run is responsible for
  size_t resumed = 0;   // of those, already finished in the folder
  size_t planned = 0;   // planned now
};

// sc::Error when the folder holds a different campaign (problems, pipelines or settings).
CampaignRun run_campaign(const std::vector<ProblemEntry>& problems, Pipelines& pipelines,
                         const CampaignOptions& options, Progress& progress);

// Rebuilds results.csv, report.md and report.html from the folder's campaign.tsv and the
// records present (problems not finished yet are listed as such in the reports).
void write_campaign_outputs(const std::string& dir);

// Joins shard folders of one campaign into `out`: sc::Error when their campaign.tsv differ.
// Returns the problems no shard has finished (the merged reports list them too).
std::vector<std::string> merge_campaigns(const std::vector<std::string>& shards, const std::string& out);

}  // namespace sc::evaluation
