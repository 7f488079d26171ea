#include "plan/gantt_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <queue>
#include <set>
#include <string_view>

#include "plan/check.hpp"
#include "plan/plan_text.hpp"
#include "plan/operator_name.hpp"
#include "plan/schedule.hpp"

namespace sc::plan {

namespace {

constexpr double kChartWidth = 960;
constexpr double kMargin = 10;
constexpr double kTitleHeight = 24;
constexpr double kHeaderHeight = 22;
constexpr double kRowHeight = 18;
constexpr double kLanePadding = 3;
constexpr double kAxisHeight = 26;
constexpr double kSectionGap = 14;
constexpr double kSubheaderHeight = 18;
constexpr double kStripHeight = 7;  // a row of the actions that change a state variable
constexpr double kCharWidth = 6.6;  // of the 11px monospace font
constexpr size_t kMaxLaneLabelChars = 32;
constexpr double kMinActionWidth = 2;
constexpr std::string_view kUnassigned = "unassigned";
constexpr std::array<std::string_view, 12> kPalette = {
    "#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462",
    "#b3de69", "#fccde5", "#d9d9d9", "#bc80bd", "#ccebc5", "#ffed6f"};
// Pale fills for the values of one state variable, by first appearance, so that a value
// coming back looks the same and neighbours differ.
constexpr std::array<std::string_view, 6> kValuePalette = {
    "#deebf7", "#fee6ce", "#e5f5e0", "#efedf5", "#fde0ef", "#f7f7c8"};

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // Control characters are not allowed in XML 1.0 text.
        out += static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' ? '?' : c;
    }
  }
  return out;
}

namespace {

std::string num(double value) { return fmt::format("{:.2f}", value); }

// Shortens text to at most `room` characters, marking the cut with "~".
std::string fit(std::string_view text, size_t room) {
  if (text.size() <= room) return std::string(text);
  if (room == 0) return {};
  return std::string(text.substr(0, room - 1)) + "~";
}

// Operators of all pictured plans by operator_key, with the first spelling seen and a
// colour: palette entries in name order, so the colours of a picture are distinct as long
// as the palette lasts and the same operator has one colour in every section.
struct OperatorKey {
  std::string name;
  std::string_view colour;
};
using OperatorColours = std::map<std::string, OperatorKey>;

struct Lane {
  std::string name;
  std::vector<int> actions;
  std::vector<size_t> row_of;  // parallel to actions
  size_t rows = 1;
};

// The lane of a state variable: a strip with the actions that open or close its values
// (rows as in a resource lane), above the row of its values.
struct TimelineLane {
  size_t timeline = 0;  // index into Plan::timelines
  Lane changes;
  [[nodiscard]] size_t strip_rows() const { return changes.actions.empty() ? 0 : changes.rows; }
  [[nodiscard]] double height() const {
    return static_cast<double>(strip_rows()) * kStripHeight + kRowHeight + 2 * kLanePadding;
  }
};

struct Section {
  Plan plan;  // with times
  std::vector<Lane> lanes;
  std::vector<TimelineLane> timelines;
  [[nodiscard]] double lanes_height() const {
    double height = 0;
    for (const auto& lane : lanes)
      height += static_cast<double>(lane.rows) * kRowHeight + 2 * kLanePadding;
    if (!timelines.empty()) height += kSubheaderHeight;
    for (const auto& lane : timelines) height += lane.height();
    return height;
  }
  [[nodiscard]] double height() const { return kHeaderHeight + lanes_height() + kAxisHeight; }
  // The makespan, or later if a state-variable value is known to last longer.
  [[nodiscard]] int64_t end() const {
    int64_t end = makespan(plan);
    for (const auto& timeline : plan.timelines)
      for (const auto& segment : timeline.segments) end = std::max(end, segment.earliest_end);
    return end;
  }
};

// Interval partitioning: each action, by start time, takes the row that frees up first if
// that row is free at its start, else a new row. A heap keeps this O(n log n) even when
// thousands of unassigned actions all start at 0.
void assign_rows(Lane& lane, const Plan& plan) {
  std::vector<size_t> order(lane.actions.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto start = [&](size_t k) { return plan.actions[lane.actions[k]].time->earliest_start; };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return start(a) < start(b); });
  using RowEnd = std::pair<double, size_t>;  // end time, row; ties go to the lower row
  std::priority_queue<RowEnd, std::vector<RowEnd>, std::greater<>> free_at;
  size_t rows = 0;
  lane.row_of.assign(lane.actions.size(), 0);
  for (size_t k : order) {
    const TimeWindow& t = *plan.actions[lane.actions[k]].time;
    // An instantaneous action still occupies its instant.
    double end = t.earliest_end > t.earliest_start ? static_cast<double>(t.earliest_end)
                                                    : static_cast<double>(t.earliest_start) + 1e-6;
    size_t row = rows;
    if (!free_at.empty() && free_at.top().first <= static_cast<double>(t.earliest_start)) {
      row = free_at.top().second;
      free_at.pop();
    } else {
      ++rows;
    }
    free_at.emplace(end, row);
    lane.row_of[k] = row;
  }
  lane.rows = std::max<size_t>(1, rows);
}

Section build_section(const Plan& input) {
  check_plan(input);
  Section section{with_times(input), {}, {}};
  const Plan& plan = section.plan;
  std::map<std::string, size_t> lane_index;
  Lane unassigned{std::string(kUnassigned), {}, {}, 1};
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    const auto& resources = plan.actions[i].resources;
    if (resources.empty()) unassigned.actions.push_back(static_cast<int>(i));
    for (const auto& resource : resources) {
      auto [it, fresh] = lane_index.try_emplace(resource, section.lanes.size());
      if (fresh) section.lanes.push_back(Lane{resource, {}, {}, 1});
      auto& actions = section.lanes[it->second].actions;
      if (actions.empty() || actions.back() != static_cast<int>(i))
        actions.push_back(static_cast<int>(i));
    }
  }
  if (!unassigned.actions.empty()) section.lanes.push_back(std::move(unassigned));
  for (auto& lane : section.lanes) assign_rows(lane, plan);
  for (size_t t = 0; t < plan.timelines.size(); ++t) {
    std::set<int> changes;
    for (const auto& segment : plan.timelines[t].segments)
      for (int action : {segment.opened_by, segment.closed_by})
        if (action >= 0) changes.insert(action);
    TimelineLane lane{t, Lane{plan.timelines[t].name, {changes.begin(), changes.end()}, {}, 1}};
    assign_rows(lane.changes, plan);
    section.timelines.push_back(std::move(lane));
  }
  return section;
}

// Tick spacing 1, 2, 5, 10, 20, 50, ... giving at most 10 intervals.
int64_t tick_step(int64_t horizon) {
  int64_t magnitude = 1;
  while (true) {
    for (int64_t factor : {1, 2, 5})
      if (horizon / (factor * magnitude) <= 10) return factor * magnitude;
    magnitude *= 10;
  }
}

class SvgPainter {
 public:
  SvgPainter(double label_width, int64_t horizon, OperatorColours colours)
      : x0_(kMargin + label_width), scale_(kChartWidth / static_cast<double>(horizon)),
        horizon_(horizon), colours_(std::move(colours)) {}

  void title(const std::string& text, double y) {
    out_ += fmt::format("<text class=\"title\" x=\"{}\" y=\"{}\" font-size=\"14\">{}</text>\n",
                        num(kMargin), num(y + 16), xml_escape(text));
  }

  void section(const Section& section, double y) {
    const Plan& plan = section.plan;
    std::string unit = plan.time_unit.empty() ? "" : " " + plan.time_unit;
    out_ += fmt::format("<g class=\"plan\">\n<text class=\"header\" x=\"{}\" y=\"{}\" font-weight=\"bold\">{}</text>\n",
                        num(kMargin), num(y + 15),
                        xml_escape(fmt::format("{}: {} actions, makespan {}{}, max parallelism {}",
                                               plan.planner.empty() ? "plan" : plan.planner,
                                               plan.actions.size(), makespan(plan), unit,
                                               max_parallelism(plan))));
    double top = y + kHeaderHeight;
    double lane_y = top;
    for (size_t l = 0; l < section.lanes.size(); ++l) {
      lane(section.lanes[l], plan, lane_y, l % 2 == 0);
      lane_y += static_cast<double>(section.lanes[l].rows) * kRowHeight + 2 * kLanePadding;
    }
    if (!section.timelines.empty()) {
      out_ += fmt::format("<text class=\"subheader\" x=\"{}\" y=\"{}\" font-style=\"italic\">state variables</text>\n",
                          num(kMargin), num(lane_y + 13));
      lane_y += kSubheaderHeight;
    }
    int64_t end = section.end();
    for (size_t l = 0; l < section.timelines.size(); ++l) {
      timeline_lane(section.timelines[l], plan, end, lane_y, l % 2 == 0);
      lane_y += section.timelines[l].height();
    }
    axis(top, lane_y);
    out_ += "</g>\n";
  }

  // Colour key of the operators, wrapped to the chart width; returns its height.
  double legend(double y) {
    double x = kMargin;
    double row_y = y;
    double right = x0_ + kChartWidth;
    for (const auto& [key, entry] : colours_) {
      const std::string& name = entry.name;
      double width = 16 + static_cast<double>(name.size()) * kCharWidth + 14;
      if (x > kMargin && x + width > right) {
        x = kMargin;
        row_y += kRowHeight;
      }
      out_ += fmt::format(
          "<rect class=\"legend\" x=\"{}\" y=\"{}\" width=\"12\" height=\"12\" fill=\"{}\" stroke=\"#555555\" stroke-width=\"0.5\"/>\n"
          "<text class=\"legend-label\" x=\"{}\" y=\"{}\">{}</text>\n",
          num(x), num(row_y + 2), entry.colour, num(x + 16), num(row_y + 12), xml_escape(name));
      x += width;
    }
    return colours_.empty() ? 0 : row_y - y + kRowHeight;
  }

  [[nodiscard]] std::string finish(double height) const {
    double width = x0_ + kChartWidth + 3 * kMargin;
    return fmt::format(
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
               "viewBox=\"0 0 {0} {1}\" font-family=\"monospace\" font-size=\"11\">\n"
               "<rect class=\"background\" x=\"0\" y=\"0\" width=\"{0}\" height=\"{1}\" fill=\"#ffffff\"/>\n",
               num(width), num(height)) +
           out_ + "</svg>\n";
  }

 private:
  [[nodiscard]] double x_of(int64_t time) const { return x0_ + static_cast<double>(time) * scale_; }

  void lane_background(std::string_view kind, const std::string& name, double y, double height, bool shaded) {
    out_ += fmt::format(
        "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n"
        "<text class=\"lane-label\" x=\"{}\" y=\"{}\">{}</text>\n",
        kind, num(kMargin), num(y), num(x0_ - kMargin + kChartWidth), num(height),
        shaded ? "#f2f2f2" : "#fafafa", num(kMargin + 2), num(y + height / 2 + 4),
        xml_escape(fit(name, kMaxLaneLabelChars)));
  }

  void lane(const Lane& lane, const Plan& plan, double y, bool shaded) {
    lane_background("lane", lane.name, y, static_cast<double>(lane.rows) * kRowHeight + 2 * kLanePadding, shaded);
    for (size_t k = 0; k < lane.actions.size(); ++k)
      action(plan, lane.actions[k], y + kLanePadding + static_cast<double>(lane.row_of[k]) * kRowHeight);
  }

  // The strip of changing actions, then the values; a value still holding at the end of the
  // plan continues dashed to `end`.
  void timeline_lane(const TimelineLane& lane, const Plan& plan, int64_t end, double y, bool shaded) {
    const StateTimeline& timeline = plan.timelines[lane.timeline];
    lane_background("state-lane", timeline.name, y, lane.height(), shaded);
    double strip_y = y + kLanePadding;
    for (size_t k = 0; k < lane.changes.actions.size(); ++k)
      action_rect("change", plan, lane.changes.actions[k],
                  strip_y + static_cast<double>(lane.changes.row_of[k]) * kStripHeight, kStripHeight);
    double value_y = strip_y + static_cast<double>(lane.strip_rows()) * kStripHeight;
    std::map<std::string, std::string_view> value_colours;
    for (const StateSegment& s : timeline.segments) {
      std::string_view colour =
          value_colours.try_emplace(s.value, kValuePalette[value_colours.size() % kValuePalette.size()]).first->second;
      segment(timeline.name, s, plan, end, value_y, colour);
    }
  }

  void segment(const std::string& variable, const StateSegment& s, const Plan& plan, int64_t end, double y,
               std::string_view colour) {
    double x = x_of(s.earliest_start);
    double width = std::max(kMinActionWidth, x_of(s.earliest_end) - x);
    std::string tooltip = xml_escape(fmt::format(
        "{} = {} [{}, {}), {}, {}", variable, s.value, s.earliest_start, s.earliest_end,
        s.opened_by < 0 ? "initially" : "set by " + action_text(plan.actions[s.opened_by]),
        s.closed_by < 0 ? "still holding at the end" : "ended by " + action_text(plan.actions[s.closed_by])));
    out_ += fmt::format(
        "<rect class=\"segment\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
        "stroke=\"#555555\" stroke-width=\"0.5\"><title>{}</title></rect>\n",
        num(x), num(y + 1), num(width), num(kRowHeight - 2), colour, tooltip);
    double drawn = width;
    double tail = x_of(end) - (x + width);
    if (s.closed_by < 0 && tail > 0) {
      out_ += fmt::format(
          "<rect class=\"segment-open\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
          "fill-opacity=\"0.5\" stroke=\"#555555\" stroke-width=\"0.5\" stroke-dasharray=\"3,2\">"
          "<title>{}</title></rect>\n",
          num(x + width), num(y + 1), num(tail), num(kRowHeight - 2), colour, tooltip);
      drawn += tail;
    }
    label("segment-label", s.value, x, drawn, y);
  }

  // The rectangle of an action, coloured by its operator; returns its left edge and width.
  std::pair<double, double> action_rect(std::string_view kind, const Plan& plan, int index, double y, double height) {
    const Action& a = plan.actions[index];
    const TimeWindow& t = *a.time;
    double x = x_of(t.earliest_start);
    double width = std::max(kMinActionWidth, x_of(t.earliest_end) - x);
    std::string tooltip = fmt::format("{} [{}, {})", action_text(a), t.earliest_start, t.earliest_end);
    out_ += fmt::format(
        "<rect class=\"{}\" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" "
        "stroke=\"#555555\" stroke-width=\"0.5\"><title>{}</title></rect>\n",
        kind, num(x), num(y + 1), num(width), num(height - 2), colours_.at(operator_key(a.name)).colour,
        xml_escape(tooltip));
    return {x, width};
  }

  // Text inside a rectangle of a row, cut to fit; nothing when fewer than 3 characters fit.
  void label(std::string_view kind, std::string_view text, double x, double width, double y) {
    auto room = static_cast<size_t>(std::max(0.0, (width - 4) / kCharWidth));
    if (room >= 3)
      out_ += fmt::format("<text class=\"{}\" x=\"{}\" y=\"{}\">{}</text>\n", kind, num(x + 2),
                          num(y + kRowHeight - 5), xml_escape(fit(text, room)));
  }

  void action(const Plan& plan, int index, double y) {
    const Action& a = plan.actions[index];
    auto [x, width] = action_rect("action", plan, index, y, kRowHeight);
    std::string_view name = a.name;
    while (!name.empty() && name.front() == '!') name.remove_prefix(1);
    label("action-label", name, x, width, y);
  }

  void axis(double top, double bottom) {
    out_ += fmt::format("<line class=\"axis\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#000000\"/>\n",
                        num(x0_), num(bottom), num(x_of(horizon_)), num(bottom));
    int64_t step = tick_step(horizon_);
    for (int64_t t = 0; t <= horizon_; t += step) {
      double x = x_of(t);
      out_ += fmt::format(
          "<line class=\"grid\" x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#cccccc\" "
          "stroke-dasharray=\"2,2\"/>\n"
          "<line class=\"tick\" x1=\"{0}\" y1=\"{2}\" x2=\"{0}\" y2=\"{3}\" stroke=\"#000000\"/>\n"
          "<text class=\"tick-label\" x=\"{0}\" y=\"{4}\" text-anchor=\"middle\">{5}</text>\n",
          num(x), num(top), num(bottom), num(bottom + 4), num(bottom + 16), t);
    }
  }

  double x0_;
  double scale_;
  int64_t horizon_;
  OperatorColours colours_;
  std::string out_;
};

}  // namespace

std::string gantt_comparison_svg(const std::vector<const Plan*>& plans, const std::string& title) {
  std::vector<Section> sections;
  int64_t horizon = 1;
  size_t label_chars = kUnassigned.size();
  for (const Plan* plan : plans) {
    sections.push_back(build_section(*plan));
    horizon = std::max(horizon, sections.back().end());
    for (const auto& lane : sections.back().lanes)
      label_chars = std::max(label_chars, std::min(lane.name.size(), kMaxLaneLabelChars));
    for (const auto& timeline : sections.back().plan.timelines)
      label_chars = std::max(label_chars, std::min(timeline.name.size(), kMaxLaneLabelChars));
  }
  OperatorColours colours;
  for (const auto& section : sections)
    for (const auto& action : section.plan.actions)
      colours.try_emplace(operator_key(action.name), OperatorKey{action.name, {}});
  size_t next_colour = 0;
  for (auto& [key, entry] : colours) entry.colour = kPalette[next_colour++ % kPalette.size()];
  SvgPainter painter(static_cast<double>(label_chars) * kCharWidth + 12, horizon, std::move(colours));
  double y = kMargin;
  if (!title.empty()) {
    painter.title(title, y);
    y += kTitleHeight;
  }
  for (const auto& section : sections) {
    painter.section(section, y);
    y += section.height() + kSectionGap;
  }
  y += painter.legend(y);
  return painter.finish(y + kMargin);
}

std::string gantt_svg(const Plan& plan, const std::string& title) {
  return gantt_comparison_svg({&plan}, title);
}

}  // namespace sc::plan
