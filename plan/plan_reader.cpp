#include "plan/plan_reader.hpp"

#include <fmt/format.h>

#include <cctype>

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

// A printed plan list is one top-level list whose first element is itself a list.
std::vector<Sexp> plan_steps(std::vector<Sexp> data) {
  if (data.size() == 1 && data.front().is_list && !data.front().items.empty() &&
      data.front().items.front().is_list)
    return std::move(data.front().items);
  if (data.size() == 1 && is_nil(data.front())) return {};
  return data;
}

}  // namespace

Plan read_shop_plan(uint32_t file) {
  Plan plan;
  plan.planner = "shop";
  std::vector<Sexp> steps = plan_steps(read_sexps(file));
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

Plan load_shop_plan(const std::string& path) {
  return read_shop_plan(SourceManager::global().load(path));
}

}  // namespace sc::plan
