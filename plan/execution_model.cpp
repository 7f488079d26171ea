// What an execution model says about the actions of a plan (the reader is
// execution_model_reader.cpp).
#include "plan/execution_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "plan/plan_text.hpp"
#include "plan/operator_name.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

bool same_symbol(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
         });
}

int64_t checked_add(int64_t a, int64_t b, std::string_view what) {
  int64_t sum = 0;
  if (__builtin_add_overflow(a, b, &sum)) throw Error(fmt::format("{} overflows 64-bit time ({} + {})", what, a, b));
  return sum;
}

const LookupRow* LookupTable::find(const std::vector<std::string>& keys) const {
  for (const auto& row : rows) {
    bool match = true;
    for (size_t i = 0; i < arity && match; ++i) match = row.keys[i] == "*" || same_symbol(row.keys[i], keys[i]);
    if (match) return &row;
  }
  return nullptr;
}

const Resource* ExecutionModel::resource(std::string_view name) const {
  for (const auto& r : resources_)
    if (r.name == name) return &r;
  return nullptr;
}

std::vector<const OperatorRule*> ExecutionModel::rules_of(std::string_view op) const {
  std::vector<const OperatorRule*> out;
  const std::string key = operator_key(op);
  for (const auto& rule : rules_)
    if (operator_key(rule.name) == key) out.push_back(&rule);
  return out;
}

const LookupTable* ExecutionModel::table(std::string_view name) const {
  for (const auto& t : tables_)
    if (t.name == name) return &t;
  return nullptr;
}

namespace {

bool matches(const OperatorRule& rule, const Action& action) {
  if (operator_key(rule.name) != operator_key(action.name) || rule.args.size() != action.args.size()) return false;
  for (size_t i = 0; i < rule.args.size(); ++i)
    if (!rule.args[i].variable && !same_symbol(rule.args[i].text, action.args[i])) return false;
  return true;
}

}  // namespace

std::vector<ActionUsage> ExecutionModel::ground(const Plan& plan) const {
  std::vector<ActionUsage> out;
  out.reserve(plan.actions.size());
  std::map<std::string, const Action*> last_lookup;  // per table: the previous action that read it
  for (const auto& action : plan.actions) {
    ActionUsage usage;
    std::vector<int64_t> amount(resources_.size(), 0);
    const OperatorRule* timed = nullptr;
    bool any = false;
    for (const auto& rule : rules_) {
      if (!matches(rule, action)) continue;
      any = true;
      for (const auto& use : rule.uses) {
        auto index = static_cast<size_t>(resource(use.resource) - resources_.data());
        amount[index] = checked_add(amount[index], use.amount, "a resource amount");
      }
      if (rule.duration) timed = &rule;
    }
    if (!any) throw Error(fmt::format("the execution model has no rule for {}", action_text(action)));
    if (timed == nullptr)
      throw Error(fmt::format("no rule of the execution model that matches {} gives its duration", action_text(action)));
    const DurationSpec& spec = *timed->duration;
    if (spec.kind == DurationSpec::Kind::Fixed) {
      usage.duration = spec.range;
    } else {
      const LookupTable& table = *this->table(spec.table);
      const Action* previous = last_lookup.count(spec.table) != 0 ? last_lookup[spec.table] : nullptr;
      std::vector<std::string> keys;
      for (const auto& key : spec.keys) {
        if (key.kind == LookupKey::Kind::Constant) keys.push_back(key.constant);
        else if (key.kind == LookupKey::Kind::Argument) keys.push_back(action.args[key.argument - 1]);
        else if (previous != nullptr && key.argument <= previous->args.size()) keys.push_back(previous->args[key.argument - 1]);
        else keys.emplace_back();  // no previous lookup: only '*' matches
      }
      const LookupRow* row = table.find(keys);
      if (row == nullptr)
        throw Error(fmt::format("table '{}' has no row for ({}) of {}", spec.table, fmt::join(keys, " "), action_text(action)),
                    spec.loc);
      usage.duration = row->range;
      last_lookup[spec.table] = &action;
    }
    for (size_t r = 0; r < resources_.size(); ++r) {
      if (amount[r] == 0) continue;
      if (amount[r] > resources_[r].capacity)
        throw Error(fmt::format("{} uses {} of '{}', whose capacity is {}", action_text(action), amount[r],
                                resources_[r].name, resources_[r].capacity),
                    timed->loc);
      usage.uses.push_back(ResourceUse{resources_[r].name, amount[r]});
    }
    out.push_back(std::move(usage));
  }
  return out;
}

std::vector<std::string> resource_names(const ActionUsage& usage) {
  std::vector<std::string> names;
  for (const auto& use : usage.uses) names.push_back(use.resource);
  return names;
}

int64_t schedule_serially(Plan& plan, const ExecutionModel& model) {
  std::vector<ActionUsage> usage = model.ground(plan);
  int64_t now = 0;
  plan.precedences.clear();
  plan.time_unit = model.time_unit();
  for (size_t i = 0; i < plan.actions.size(); ++i) {
    Action& action = plan.actions[i];
    int64_t end = checked_add(now, usage[i].duration.min, "the serial makespan");
    action.time = TimeWindow{now, now, end, end};
    action.resources = resource_names(usage[i]);
    now = end;
    if (i > 0) plan.precedences.emplace_back(static_cast<int>(i - 1), static_cast<int>(i));
  }
  return now;
}

}  // namespace sc::plan
