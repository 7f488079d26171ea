#include "plan/plan_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <string_view>

#include "plan/plan_sexp.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

bool is_nil(const Sexp& datum) {
  if (datum.is_list) return datum.items.empty();
  if (datum.atom.size() != 3) return false;
  std::string upper;
  for (char c : datum.atom) upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return upper == "NIL";
}

bool is_number(const Sexp& datum) { return !datum.is_list && parse_number(datum.atom).has_value(); }

std::string describe(const Sexp& datum) {
  std::string text = sexp_text(datum);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return "'" + text + "'";
}

Action to_action(const Sexp& datum) {
  if (!datum.is_list || datum.items.empty() || datum.items.front().is_list ||
      is_number(datum.items.front()))
    throw Error("expected an action such as (!op arg...), found " + describe(datum), datum.loc);
  Action action;
  action.name = datum.items.front().atom;
  for (size_t i = 1; i < datum.items.size(); ++i) action.args.push_back(sexp_text(datum.items[i]));
  return action;
}

// Line numbers of the "; plan K of N" headers that `shopchimp shop` prints before each plan.
std::vector<uint32_t> plan_header_lines(std::string_view text) {
  std::vector<uint32_t> lines;
  uint32_t line = 1;
  for (size_t start = 0; start < text.size(); ++line) {
    size_t end = std::min(text.find('\n', start), text.size());
    std::string_view content = text.substr(start, end - start);
    if (content.rfind("; plan ", 0) == 0 && content.size() > 7 &&
        std::isdigit(static_cast<unsigned char>(content[7])) != 0)
      lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

bool is_plan_list(const Sexp& datum) {
  return datum.is_list && !datum.items.empty() && datum.items.front().is_list;
}

[[noreturn]] void no_such_plan(size_t which, size_t count, SourceLoc loc) {
  throw Error(fmt::format("plan {} was asked for, but the file holds {} plan(s)", which, count), loc);
}

// The steps of plan `which` (1-based). A printed plan list is one top-level list whose
// first element is a list; a list of such lists (or NILs) is a list of plans.
std::vector<Sexp> plan_steps(uint32_t file, size_t which) {
  std::vector<Sexp> data = read_sexps(file);
  SourceLoc file_start = SourceManager::global().locate(file, 0);
  if (data.size() == 1 && is_plan_list(data.front())) {
    std::vector<Sexp> items = std::move(data.front().items);
    bool list_of_plans = is_plan_list(items.front()) || is_nil(items.front());
    if (!list_of_plans) {
      if (which != 1) no_such_plan(which, 1, file_start);
      return items;
    }
    if (which > items.size()) no_such_plan(which, items.size(), file_start);
    Sexp chosen = std::move(items[which - 1]);
    if (is_nil(chosen)) return {};
    if (!chosen.is_list) throw Error("expected a plan (a list of actions), found " + describe(chosen), chosen.loc);
    return std::move(chosen.items);
  }
  if (data.size() == 1 && is_nil(data.front())) {
    if (which != 1) no_such_plan(which, 1, file_start);
    return {};
  }
  std::vector<uint32_t> headers = plan_header_lines(SourceManager::global().file(file).text);
  if (headers.empty()) {
    if (which != 1) no_such_plan(which, 1, file_start);
    return data;
  }
  if (which > headers.size()) no_such_plan(which, headers.size(), file_start);
  uint32_t first = headers[which - 1];
  uint32_t last = which < headers.size() ? headers[which] : UINT32_MAX;
  std::vector<Sexp> chosen;
  for (auto& datum : data)
    if (datum.loc.line > first && datum.loc.line < last) chosen.push_back(std::move(datum));
  return chosen;
}

}  // namespace

Plan read_shop_plan(uint32_t file, size_t which) {
  if (which == 0) throw Error("plans are numbered from 1");
  Plan plan;
  plan.planner = "shop";
  std::vector<Sexp> steps = plan_steps(file, which);
  for (size_t i = 0; i < steps.size(); ++i) {
    const Sexp& step = steps[i];
    if (is_number(step))
      throw Error("expected an action such as (!op arg...), found the number " + describe(step) +
                      (plan.actions.empty() ? "" : " (a cost may follow each action only once)"),
                  step.loc);
    Action action = to_action(step);
    if (i + 1 < steps.size() && is_number(steps[i + 1])) action.cost = steps[++i].atom;
    plan.actions.push_back(std::move(action));
  }
  plan.total_cost = sum_costs(plan.actions);
  return plan;
}

Plan load_shop_plan(const std::string& path, size_t which) {
  return read_shop_plan(SourceManager::global().load(path), which);
}

}  // namespace sc::plan
