#include "evaluation/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "plan/gantt_svg.hpp"

namespace sc::evaluation {

namespace {

constexpr std::array<const char*, 8> kColours = {"#4e79a7", "#f28e2b", "#59a14f", "#e15759",
                                                 "#b07aa1", "#76b7b2", "#edc948", "#9c755f"};
constexpr double kLeft = 80;  // room for the y tick labels
constexpr double kTop = 40;   // room for the legend
constexpr double kPlotHeight = 240;
constexpr double kBottom = 190;  // room for rotated problem names / the x label

// The pipeline's row when it has a plan.
const RecordRow* row_of(const ProblemRecord& record, const std::string& pipeline) {
  const RecordRow* row = find_row(record, pipeline);
  return row != nullptr && row->has_plan() ? row : nullptr;
}

// A round step giving about five ticks up to `top`.
double tick_step(double top) {
  double raw = top / 5;
  double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * power) return m * power;
  return 10 * power;
}

std::string legend(const std::vector<std::string>& pipelines) {
  std::string out;
  double x = kLeft;
  for (size_t i = 0; i < pipelines.size(); ++i) {
    out += fmt::format("<rect x=\"{:.1f}\" y=\"12\" width=\"12\" height=\"12\" fill=\"{}\"/>", x, pipeline_colour(i));
    out += fmt::format("<text x=\"{:.1f}\" y=\"22\" font-size=\"12\">{}</text>\n", x + 16, plan::xml_escape(pipelines[i]));
    x += 30 + 7.0 * static_cast<double>(pipelines[i].size());
  }
  return out;
}

std::string open_svg(double width, double height, const std::string& label) {
  return fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
      "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"sans-serif\" role=\"img\" aria-label=\"{2}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height, plan::xml_escape(label));
}

std::string y_label(const std::string& text) {
  return fmt::format("<text x=\"14\" y=\"{0:.1f}\" font-size=\"12\" text-anchor=\"middle\" "
                     "transform=\"rotate(-90 14 {0:.1f})\">{1}</text>\n",
                     kTop + kPlotHeight / 2, plan::xml_escape(text));
}

}  // namespace

std::string pipeline_colour(size_t index) { return kColours[index % kColours.size()]; }


std::string makespan_plot_svg(const std::vector<ProblemRecord>& records, const std::vector<std::string>& pipelines) {
  const double bar = 10;
  const double group = bar * static_cast<double>(std::max<size_t>(pipelines.size(), 1)) + 14;
  const double width = std::max(600.0, kLeft + group * static_cast<double>(records.size()) + 20);
  double top = 1;
  for (const auto& record : records)
    for (const auto& p : pipelines)
      if (const RecordRow* row = row_of(record, p)) top = std::max(top, cell_number(row->makespan_ms).value_or(0));
  const double step = tick_step(top);
  top = std::ceil(top / step) * step;
  auto y_of = [&](double v) { return kTop + kPlotHeight * (1 - v / top); };

  std::string out = open_svg(width, kTop + kPlotHeight + kBottom, "makespan per problem and pipeline");
  out += legend(pipelines);
  for (double v = 0; v <= top + step / 2; v += step) {
    out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>", kLeft,
                       y_of(v), width - 10, y_of(v));
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"end\">{:.0f}</text>\n",
                       kLeft - 4, y_of(v) + 4, v);
  }
  out += y_label("makespan (ms)");
  for (size_t r = 0; r < records.size(); ++r) {
    double x0 = kLeft + 7 + group * static_cast<double>(r);
    for (size_t p = 0; p < pipelines.size(); ++p) {
      const RecordRow* row = row_of(records[r], pipelines[p]);
      if (row == nullptr) continue;
      double v = cell_number(row->makespan_ms).value_or(0);
      out += fmt::format(
          "<rect class=\"bar\" x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\">"
          "<title>{} {}: {} ms</title></rect>\n",
          x0 + bar * static_cast<double>(p), y_of(v), bar - 1, kTop + kPlotHeight - y_of(v), pipeline_colour(p),
          plan::xml_escape(records[r].problem), plan::xml_escape(pipelines[p]), row->makespan_ms);
    }
    double cx = x0 + group / 2 - 7;
    double cy = kTop + kPlotHeight + 10;
    out += fmt::format("<text x=\"{0:.1f}\" y=\"{1:.1f}\" font-size=\"11\" text-anchor=\"end\" "
                       "transform=\"rotate(-60 {0:.1f} {1:.1f})\">{2}</text>\n",
                       cx, cy, plan::xml_escape(records[r].problem));
  }
  out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\"/>\n", kLeft,
                     kTop + kPlotHeight, width - 10);
  return out + "</svg>\n";
}

std::string planning_time_plot_svg(const std::vector<ProblemRecord>& records,
                                   const std::vector<std::string>& pipelines) {
  const double width = 640;
  const double plot_width = width - kLeft - 30;
  constexpr double kFloorMs = 0.1;
  double min_size = 0;
  double max_size = 1;
  double max_ms = 1;
  bool first = true;
  for (const auto& record : records) {
    auto size = static_cast<double>(record.size);
    min_size = first ? size : std::min(min_size, size);
    max_size = first ? size : std::max(max_size, size);
    first = false;
    for (const auto& p : pipelines)
      if (const RecordRow* row = row_of(record, p)) max_ms = std::max(max_ms, cell_number(row->planning_ms).value_or(0));
  }
  if (max_size <= min_size) max_size = min_size + 1;
  const double low = std::log10(kFloorMs);
  const double high = std::ceil(std::log10(max_ms));
  auto x_of = [&](double s) { return kLeft + 10 + (plot_width - 20) * (s - min_size) / (max_size - min_size); };
  auto y_of = [&](double ms) {
    return kTop + kPlotHeight * (1 - (std::log10(std::max(ms, kFloorMs)) - low) / (high - low));
  };

  std::string out = open_svg(width, kTop + kPlotHeight + 60, "planning time against problem size");
  out += legend(pipelines);
  for (double e = low; e <= high + 0.5; e += 1) {
    double ms = std::pow(10.0, e);
    out += fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"#ddd\"/>", kLeft,
                       y_of(ms), kLeft + plot_width, y_of(ms));
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"end\">{:g}</text>\n",
                       kLeft - 4, y_of(ms) + 4, ms);
  }
  const double size_step = tick_step(max_size - min_size);
  for (double s = std::ceil(min_size / size_step) * size_step; s <= max_size + size_step / 100; s += size_step)
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"11\" text-anchor=\"middle\">{:g}</text>\n",
                       x_of(s), kTop + kPlotHeight + 16, s);
  out += y_label("planning time (ms, log scale)");
  out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\" text-anchor=\"middle\">"
                     "problem size (initial-state atoms + tasks)</text>\n",
                     kLeft + plot_width / 2, kTop + kPlotHeight + 40);
  out += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"black\"/>\n", kLeft,
                     kTop + kPlotHeight, kLeft + plot_width);
  for (const auto& record : records)
    for (size_t p = 0; p < pipelines.size(); ++p)
      if (const RecordRow* row = row_of(record, pipelines[p])) {
        double ms = cell_number(row->planning_ms).value_or(0);
        // Pipelines side by side at one size, so equal times do not hide each other.
        double dx = (static_cast<double>(p) - static_cast<double>(pipelines.size() - 1) / 2) * 3;
        out += fmt::format(
            "<circle class=\"point\" cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"4\" fill=\"{}\" fill-opacity=\"0.8\">"
            "<title>{} {}: {} ms</title></circle>\n",
            x_of(static_cast<double>(record.size)) + dx, y_of(ms), pipeline_colour(p), plan::xml_escape(record.problem),
            plan::xml_escape(pipelines[p]), row->planning_ms);
      }
  return out + "</svg>\n";
}

}  // namespace sc::evaluation
