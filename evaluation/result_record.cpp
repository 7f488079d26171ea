#include "evaluation/result_record.hpp"

#include <fmt/format.h>

#include <charconv>

#include "plan/compare.hpp"
#include "support/diagnostic.hpp"

namespace sc::evaluation {

namespace {

constexpr size_t kRowFields = 9;

std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  return text;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct Line {
  std::vector<std::string> fields;
  size_t offset = 0;
};

std::vector<Line> tsv_lines(std::string_view text) {
  std::vector<Line> out;
  size_t offset = 0;
  while (offset < text.size()) {
    size_t end = text.find('\n', offset);
    if (end == std::string_view::npos) end = text.size();
    Line line;
    line.offset = offset;
    std::string_view rest = text.substr(offset, end - offset);
    size_t start = 0;
    for (;;) {
      size_t tab = rest.find('\t', start);
      line.fields.emplace_back(rest.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    if (!rest.empty()) out.push_back(std::move(line));
    offset = end + 1;
  }
  return out;
}

}  // namespace

const RecordRow* find_row(const ProblemRecord& record, const std::string& pipeline) {
  for (const auto& row : record.rows)
    if (row.pipeline == pipeline) return &row;
  return nullptr;
}

std::optional<double> cell_number(const std::string& text) {
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

ProblemRecord make_record(const ProblemResult& result) {
  ProblemRecord record;
  record.problem = result.problem;
  record.size = result.size;
  for (const auto& r : result.pipelines) {
    RecordRow row;
    row.pipeline = r.pipeline;
    row.status = one_line(r.status());
    row.detail = one_line(r.detail);
    row.valid = validity_word(r.valid);
    if (r.linearisations)
      row.failing_linearisations = fmt::format("{}/{}", r.linearisations->failing, r.linearisations->samples);
    if (r.measured && r.outcome != Outcome::Unavailable) row.planning_ms = fmt::format("{:.1f}", r.planning_ms);
    if (r.plan) {
      plan::PlanSummary summary = plan::summarize(*r.plan);
      row.actions = std::to_string(summary.actions);
      row.makespan_ms = std::to_string(summary.makespan);
      row.max_parallelism = std::to_string(summary.max_parallelism);
    }
    record.rows.push_back(std::move(row));
  }
  return record;
}

std::string record_text(const ProblemRecord& record) {
  std::string out = fmt::format("problem\t{}\t{}\n", one_line(record.problem), record.size);
  for (const auto& row : record.rows)
    out += fmt::format("{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\t{}\n", row.pipeline, row.actions, row.makespan_ms,
                       row.planning_ms, row.max_parallelism, row.valid, row.failing_linearisations, row.status,
                       row.detail);
  return out;
}

ProblemRecord read_record(uint32_t file) {
  const SourceManager& sources = SourceManager::global();
  std::vector<Line> lines = tsv_lines(sources.file(file).text);
  ProblemRecord record;
  if (lines.empty() || lines[0].fields.size() != 3 || lines[0].fields[0] != "problem")
    throw Error("expected a first line 'problem<TAB>NAME<TAB>SIZE' of a campaign result",
                sources.locate(file, lines.empty() ? 0 : lines[0].offset));
  record.problem = lines[0].fields[1];
  const std::string& size = lines[0].fields[2];
  auto [end, ec] = std::from_chars(size.data(), size.data() + size.size(), record.size);
  if (ec != std::errc() || end != size.data() + size.size())
    throw Error(fmt::format("expected a problem size (a whole number) but found '{}'", size),
                sources.locate(file, lines[0].offset + 9 + record.problem.size()));
  for (size_t i = 1; i < lines.size(); ++i) {
    const auto& f = lines[i].fields;
    if (f.size() != kRowFields)
      throw Error(fmt::format("expected {} tab-separated fields of a pipeline row but found {}", kRowFields, f.size()),
                  sources.locate(file, lines[i].offset));
    record.rows.push_back({f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8]});
  }
  return record;
}

ProblemRecord load_record(const std::string& path) { return read_record(SourceManager::global().load(path)); }

std::string results_csv(const std::vector<ProblemRecord>& records) {
  std::string out = "problem,pipeline,actions,makespan_ms,planning_ms,valid,status\n";
  for (const auto& record : records)
    for (const auto& row : record.rows)
      out += fmt::format("{},{},{},{},{},{},{}\n", csv_field(record.problem), csv_field(row.pipeline), row.actions,
                         row.makespan_ms, row.planning_ms, row.valid, csv_field(row.status));
  return out;
}

std::string linearisations_csv(const std::vector<ProblemRecord>& records) {
  std::string out = "problem,pipeline,failing,samples\n";
  for (const auto& record : records)
    for (const auto& row : record.rows) {
      size_t slash = row.failing_linearisations.find('/');
      if (slash == std::string::npos) continue;
      out += fmt::format("{},{},{},{}\n", csv_field(record.problem), csv_field(row.pipeline),
                         row.failing_linearisations.substr(0, slash), row.failing_linearisations.substr(slash + 1));
    }
  return out;
}

}  // namespace sc::evaluation
