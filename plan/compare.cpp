#include "plan/compare.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <set>

#include "plan/check.hpp"
#include "plan/json.hpp"
#include "plan/plan_text.hpp"
#include "plan/schedule.hpp"

namespace sc::plan {

namespace {

constexpr std::array<const char*, 6> kColumns = {"planner",   "actions",         "makespan",
                                                 "lanes",     "max parallelism", "total cost"};

std::vector<std::string> cells(const PlanSummary& row) {
  std::string span = std::to_string(row.makespan);
  if (!row.time_unit.empty()) span += " " + row.time_unit;
  return {row.planner,
          std::to_string(row.actions),
          span,
          std::to_string(row.lanes),
          std::to_string(row.max_parallelism),
          row.total_cost.empty() ? "-" : row.total_cost};
}

}  // namespace

PlanSummary summarize(const Plan& input) {
  check_plan(input);
  Plan plan = with_times(input);
  PlanSummary summary;
  summary.planner = plan.planner;
  summary.actions = plan.actions.size();
  summary.makespan = makespan(plan);
  summary.time_unit = plan.time_unit;
  std::set<std::string> resources;
  bool unassigned = false;
  for (const auto& action : plan.actions) {
    resources.insert(action.resources.begin(), action.resources.end());
    unassigned = unassigned || action.resources.empty();
  }
  summary.lanes = resources.size() + (unassigned ? 1 : 0);
  summary.max_parallelism = max_parallelism(plan);
  summary.total_cost = plan.total_cost.empty() ? sum_costs(plan.actions) : plan.total_cost;
  return summary;
}

std::string comparison_text(const std::vector<PlanSummary>& rows) {
  std::vector<std::vector<std::string>> table{{kColumns.begin(), kColumns.end()}};
  for (const auto& row : rows) table.push_back(cells(row));
  std::vector<size_t> width(kColumns.size(), 0);
  for (const auto& line : table)
    for (size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  std::string out;
  for (const auto& line : table) {
    std::string text;
    for (size_t c = 0; c < line.size(); ++c) {
      // Planner names left-aligned, numbers right-aligned.
      text += c == 0 ? fmt::format("{:<{}}", line[c], width[c]) : fmt::format("  {:>{}}", line[c], width[c]);
    }
    out += text + "\n";
  }
  return out;
}

std::string comparison_markdown(const std::vector<PlanSummary>& rows) {
  std::string out = "|";
  for (const char* column : kColumns) out += fmt::format(" {} |", column);
  out += "\n|---|---:|---:|---:|---:|---:|\n";
  for (const auto& row : rows) {
    out += "|";
    for (auto cell : cells(row)) {
      // A '|' inside a cell would end it early.
      std::string escaped;
      for (char c : cell) escaped += c == '|' ? std::string("\\|") : std::string(1, c);
      out += " " + escaped + " |";
    }
    out += "\n";
  }
  return out;
}

std::string comparison_json(const std::vector<PlanSummary>& rows) {
  std::string out = "[\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const PlanSummary& row = rows[i];
    out += fmt::format(
        "  {{\"planner\": {}, \"actions\": {}, \"makespan\": {}, \"time_unit\": {}, \"lanes\": {}, "
        "\"max_parallelism\": {}, \"total_cost\": {}}}{}\n",
        json_quote(row.planner), row.actions, row.makespan, json_quote(row.time_unit), row.lanes,
        row.max_parallelism, row.total_cost.empty() ? std::string("null") : json_quote(row.total_cost),
        i + 1 < rows.size() ? "," : "");
  }
  out += "]\n";
  return out;
}

}  // namespace sc::plan
