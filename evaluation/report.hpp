#pragma once
// The campaign report, as Markdown (report.md, pictures linked) and as one self-contained
// HTML page (report.html, every picture inline SVG, no scripts, no external files):
// settings, a summary per pipeline, the results per problem and pipeline, the plots
// (evaluation/plots.hpp) and per problem the Gantt charts of all its pipelines on one time
// axis. Same input, same bytes; the only measured numbers are the planning times.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "evaluation/result_record.hpp"

namespace sc::evaluation {

struct ReportInput {
  std::vector<std::string> pipelines;
  std::vector<std::pair<std::string, std::string>> settings;
  std::vector<std::string> problems;  // the whole campaign, in order
  std::vector<ProblemRecord> records;  // the finished ones, in campaign order
  std::map<std::string, std::string> gantt;       // problem -> SVG document
  std::map<std::string, std::string> plan_files;  // problem -> folder of its plans, relative
};

std::string report_markdown(const ReportInput& input);
std::string report_html(const ReportInput& input);

// Median of the values (mean of the middle two for an even count); nullopt when empty.
std::optional<double> median(std::vector<double> values);

}  // namespace sc::evaluation
