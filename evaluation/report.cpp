#include "evaluation/report.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "evaluation/plots.hpp"
#include "evaluation/problem_set.hpp"
#include "plan/gantt_svg.hpp"

namespace sc::evaluation {

namespace {


std::string optional_text(std::optional<double> value, const char* format) {
  return value ? fmt::format(fmt::runtime(format), *value) : std::string("-");
}

// One line of the summary table, per pipeline, over the finished problems.
struct SummaryLine {
  std::string pipeline;
  size_t plans = 0;
  size_t valid = 0;
  size_t problems = 0;
  std::string makespan;  // median, ms
  std::string ratio;     // median of makespan / shop's makespan, where both have plans
  std::string planning;  // median, ms
  std::string failing;   // failing / replayed random linearisations summed over the problems
};

// "F/N" summed over cells of that form; "-" when no cell has one.
std::string add_counts(const std::vector<std::string>& cells) {
  size_t failing = 0, samples = 0;
  bool any = false;
  for (const auto& cell : cells) {
    size_t slash = cell.find('/');
    auto f = cell_number(cell.substr(0, slash == std::string::npos ? 0 : slash));
    auto n = slash == std::string::npos ? std::nullopt : cell_number(cell.substr(slash + 1));
    if (!f || !n) continue;
    failing += static_cast<size_t>(*f);
    samples += static_cast<size_t>(*n);
    any = true;
  }
  return any ? fmt::format("{}/{}", failing, samples) : std::string("-");
}

std::vector<SummaryLine> summary(const ReportInput& input) {
  std::vector<SummaryLine> out;
  for (const auto& pipeline : input.pipelines) {
    SummaryLine line;
    line.pipeline = pipeline;
    std::vector<double> makespans;
    std::vector<double> ratios;
    std::vector<double> planning;
    std::vector<std::string> failing;
    for (const auto& record : input.records) {
      const RecordRow* row = find_row(record, pipeline);
      if (row == nullptr) continue;
      ++line.problems;
      line.valid += row->valid == "yes" ? 1 : 0;
      if (!row->has_plan()) continue;
      ++line.plans;
      failing.push_back(row->failing_linearisations);
      std::optional<double> span = cell_number(row->makespan_ms);
      if (span) makespans.push_back(*span);
      if (auto ms = cell_number(row->planning_ms)) planning.push_back(*ms);
      const RecordRow* shop = find_row(record, "shop");
      if (shop != nullptr && shop->has_plan() && span)
        if (auto base = cell_number(shop->makespan_ms); base && *base > 0) ratios.push_back(*span / *base);
    }
    line.makespan = optional_text(median(makespans), "{:.0f}");
    line.ratio = optional_text(median(ratios), "{:.3f}");
    line.planning = optional_text(median(planning), "{:.1f}");
    line.failing = add_counts(failing);
    out.push_back(std::move(line));
  }
  return out;
}

const std::vector<std::string> kSummaryColumns = {"pipeline",
                                                   "plans",
                                                   "valid",
                                                   "median makespan (ms)",
                                                   "median makespan / shop",
                                                   "median planning (ms)",
                                                   "failing linearisations"};
const std::vector<std::string> kResultColumns = {
    "pipeline", "actions", "makespan (ms)", "planning (ms)", "max parallelism", "valid", "failing linearisations",
    "status"};

std::vector<std::string> summary_cells(const SummaryLine& line) {
  return {line.pipeline, fmt::format("{}/{}", line.plans, line.problems), fmt::format("{}/{}", line.valid, line.problems),
          line.makespan, line.ratio, line.planning, line.failing};
}

std::vector<std::string> result_cells(const RecordRow& row) {
  return {row.pipeline,        row.actions, row.makespan_ms,           row.planning_ms,
          row.max_parallelism, row.valid,   row.failing_linearisations, row.status};
}

std::vector<std::string> unfinished(const ReportInput& input) {
  std::vector<std::string> out;
  for (const auto& problem : input.problems)
    if (std::none_of(input.records.begin(), input.records.end(),
                     [&](const ProblemRecord& r) { return r.problem == problem; }))
      out.push_back(problem);
  return out;
}

std::string markdown_cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string markdown_table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const auto& h : header) out += " " + h + " |";
  out += "\n|---|";
  for (size_t i = 1; i < header.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const auto& cell : row) out += " " + markdown_cell(cell) + " |";
    out += "\n";
  }
  return out;
}

// Numbers (and the '-' of a missing one) are right-aligned, text left-aligned.
bool is_number_cell(const std::string& text) {
  return text == "-" || (!text.empty() && text.find_first_not_of("0123456789./") == std::string::npos);
}

std::string html_table(const std::string& css_class, const std::vector<std::string>& header,
                       const std::vector<std::vector<std::string>>& rows) {
  std::string out = fmt::format("<table class=\"{}\">\n<tr>", css_class);
  for (const auto& h : header) out += "<th>" + plan::xml_escape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (size_t i = 0; i < row.size(); ++i)
      out += (is_number_cell(row[i]) ? "<td class=\"n\">" : "<td>") + plan::xml_escape(row[i]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string settings_line(const ReportInput& input) {
  std::string out;
  for (const auto& [key, value] : input.settings) out += fmt::format("{}{}: {}", out.empty() ? "" : "; ", key, value);
  return out;
}

// The problem's SVG document without its XML declaration, for inline use in HTML.
std::string inline_svg(const std::string& document) {
  size_t start = document.find("<svg");
  return start == std::string::npos ? std::string() : document.substr(start);
}

std::string anchor(const std::string& problem) { return "problem-" + file_stem(problem); }

}  // namespace

std::optional<double> median(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
}

std::string report_markdown(const ReportInput& input) {
  std::string out = "# Planner comparison\n\n";
  out += fmt::format("{} of {} problems finished. {}.\n", input.records.size(), input.problems.size(), settings_line(input));
  out += "All makespans are in ms, read off the earliest-start schedule of each plan under the one model above;"
         " planning times are measured and include the stages a pipeline builds on. Failing linearisations: of"
         " the random linearisations of a plan's partial order that were replayed in SHOP2, how many fail.\n\n";
  if (auto missing = unfinished(input); !missing.empty()) {
    out += "Not finished yet:";
    for (const auto& p : missing) out += " " + p;
    out += "\n\n";
  }
  out += "## Summary\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : summary(input)) rows.push_back(summary_cells(line));
  out += markdown_table(kSummaryColumns, rows);
  out += "\n## Results\n";
  for (const auto& record : input.records) {
    out += fmt::format("\n### {}\n\nsize {}; plans in `{}/`\n\n", record.problem, record.size,
                       input.plan_files.count(record.problem) != 0 ? input.plan_files.at(record.problem) : "");
    rows.clear();
    for (const auto& row : record.rows) rows.push_back(result_cells(row));
    out += markdown_table(kResultColumns, rows);
    std::string notes;
    for (const auto& row : record.rows)
      if (row.status == "ok" && !row.detail.empty()) notes += fmt::format("- {}: {}\n", row.pipeline, row.detail);
    if (!notes.empty()) out += "\n" + notes;
    if (input.plan_files.count(record.problem) != 0)
      out += fmt::format("\n![Gantt charts of {0}]({1}/gantt.svg)\n", record.problem, input.plan_files.at(record.problem));
  }
  return out;
}

std::string report_html(const ReportInput& input) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Planner comparison</title>\n"
      "<style>\nbody{font-family:sans-serif;margin:2em;max-width:1400px}\n"
      "table{border-collapse:collapse;margin:0.5em 0}\nth,td{border:1px solid #bbb;padding:2px 8px}\n"
      "th{background:#eee}\ntd.n{text-align:right}\nfigure{margin:1em 0;overflow-x:auto}\n"
      "figcaption{font-weight:bold;margin-bottom:0.3em}\n.detail{color:#555;font-size:90%}\n</style>\n</head>\n<body>\n"
      "<h1>Planner comparison</h1>\n";
  out += fmt::format("<p>{} of {} problems finished. {}.</p>\n", input.records.size(), input.problems.size(),
                     plan::xml_escape(settings_line(input)));
  out += "<p>All makespans are in ms, read off the earliest-start schedule of each plan under the one model above; "
         "planning times are measured and include the stages a pipeline builds on. Failing linearisations: of the "
         "random linearisations of a plan's partial order that were replayed in SHOP2, how many fail.</p>\n";
  if (auto missing = unfinished(input); !missing.empty()) {
    out += "<p>Not finished yet:";
    for (const auto& p : missing) out += " " + plan::xml_escape(p);
    out += "</p>\n";
  }
  out += "<h2>Summary</h2>\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : summary(input)) rows.push_back(summary_cells(line));
  out += html_table("summary", kSummaryColumns, rows);
  out += "<h2>Plots</h2>\n<figure class=\"plot-makespan\"><figcaption>Makespan per problem and pipeline</figcaption>\n";
  out += makespan_plot_svg(input.records, input.pipelines) + "</figure>\n";
  out += "<figure class=\"plot-planning\"><figcaption>Planning time against problem size</figcaption>\n";
  out += planning_time_plot_svg(input.records, input.pipelines) + "</figure>\n";
  out += "<h2>Results</h2>\n";
  for (const auto& record : input.records) {
    out += fmt::format("<section class=\"problem\" id=\"{}\">\n<h3>{}</h3>\n<p>size {}</p>\n", anchor(record.problem),
                       plan::xml_escape(record.problem), record.size);
    rows.clear();
    for (const auto& row : record.rows) rows.push_back(result_cells(row));
    out += html_table("results", kResultColumns, rows);
    for (const auto& row : record.rows)
      if (row.status == "ok" && !row.detail.empty())
        out += fmt::format("<p class=\"detail\">{}: {}</p>\n", plan::xml_escape(row.pipeline), plan::xml_escape(row.detail));
    auto svg = input.gantt.find(record.problem);
    if (svg != input.gantt.end() && !svg->second.empty())
      out += fmt::format("<figure class=\"gantt\"><figcaption>Gantt charts of {}, all pipelines on one time axis"
                         "</figcaption>\n{}</figure>\n",
                         plan::xml_escape(record.problem), inline_svg(svg->second));
    out += "</section>\n";
  }
  return out + "</body>\n</html>\n";
}

}  // namespace sc::evaluation
