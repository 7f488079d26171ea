#include "translators/resource_lines.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "support/ascii.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

namespace {

std::string bound_text(const std::optional<int64_t>& bound) { return bound ? std::to_string(*bound) : "INF"; }

std::string range_text(const plan::DurationRange& r) { return fmt::format("[{},{}]", r.min, bound_text(r.max)); }

// The smallest range holding both.
plan::DurationRange hull(const plan::DurationRange& a, const plan::DurationRange& b) {
  plan::DurationRange out;
  out.min = std::min(a.min, b.min);
  if (a.max && b.max) out.max = std::max(*a.max, *b.max);
  return out;
}

// A model duration in CHIMP's ms (the model's own unit when it names no ms factor).
plan::DurationRange in_ms(plan::DurationRange r, int64_t ms_per_unit) {
  if (ms_per_unit <= 0) return r;
  auto scale = [&](int64_t v) {
    if (v > plan::kMaxModelValue / ms_per_unit) throw Error(fmt::format("duration {} is too large in ms", v));
    return v * ms_per_unit;
  };
  r.min = scale(r.min);
  if (r.max) r.max = scale(*r.max);
  return r;
}

std::string where(SourceLoc loc) { return SourceManager::global().describe(loc); }

// The bounds a duration spec can give: a fixed range, or the hull of a lookup's rows.
plan::DurationRange bounds_of(const plan::ExecutionModel& model, const plan::DurationSpec& spec) {
  if (spec.kind == plan::DurationSpec::Kind::Fixed) return spec.range;
  const plan::LookupTable* table = model.table(spec.table);
  if (table == nullptr || table->rows.empty()) throw Error(fmt::format("{}: no rows in table {}", where(spec.loc), spec.table));
  plan::DurationRange out = table->rows.front().range;
  for (const auto& row : table->rows) out = hull(out, row.range);
  return out;
}

}  // namespace

ModelLines model_lines(const plan::ExecutionModel& model, const std::string& op_name, size_t arity,
                       const std::function<void(const std::string&, int64_t)>& declare) {
  ModelLines out;
  // SHOP's internal operators (!!name) never appear in a plan, so the model need not time them.
  if (op_name.starts_with("!!")) return out;
  std::vector<const plan::OperatorRule*> rules;
  for (const plan::OperatorRule* r : model.rules_of(op_name))
    if (r->args.size() == arity) rules.push_back(r);
  if (rules.empty()) {
    out.approximations.push_back(fmt::format("the model has no rule for {} with {} arguments: no Duration or ResourceUsage",
                                             op_name, arity));
    return out;
  }
  std::optional<plan::DurationRange> duration;
  std::vector<const plan::OperatorRule*> timed;
  for (const plan::OperatorRule* rule : rules) {
    std::string params;
    for (size_t i = 0; i < rule->args.size(); ++i)
      if (!rule->args[i].variable) params += fmt::format(" (Param {} {})", i + 1, ascii_upper(rule->args[i].text));
    for (const plan::ResourceUse& use : rule->uses) {
      const plan::Resource* resource = model.resource(use.resource);
      std::string name = chimp_name(use.resource);
      declare(name, resource != nullptr ? resource->capacity : 1);
      out.lines.push_back(fmt::format("  (ResourceUsage (Usage {} {}){})", name, use.amount, params));
    }
    if (!rule->duration) continue;
    plan::DurationRange b = bounds_of(model, *rule->duration);
    duration = duration ? hull(*duration, b) : b;
    timed.push_back(rule);
  }
  if (!duration) {
    out.approximations.push_back(
        fmt::format("{}: no rule of {} gives a duration: no Duration constraint", where(rules.front()->loc), op_name));
    return out;
  }
  plan::DurationRange ms = in_ms(*duration, model.ms_per_unit());
  if (model.ms_per_unit() <= 0)
    out.approximations.push_back(fmt::format("the model's unit '{}' names no ms factor: CHIMP durations are in '{}'",
                                             model.time_unit(), model.time_unit()));
  out.lines.push_back(fmt::format("  (Constraint Duration[{},{}](task))", ms.min, bound_text(ms.max)));
  const plan::OperatorRule& first = *timed.front();
  bool general = std::all_of(first.args.begin(), first.args.end(), [](const plan::PatternArg& a) { return a.variable; });
  const std::string unit = model.ms_per_unit() > 0 ? "ms" : model.time_unit();
  if (timed.size() > 1 || !general) {
    std::string which;
    for (const plan::OperatorRule* r : timed) which += (which.empty() ? "" : ", ") + where(r->duration->loc);
    out.approximations.push_back(fmt::format(
        "{}: the durations of {} depend on its arguments ({}); CHIMP's Duration cannot, so every {} gets their hull "
        "{} {}",
        where(first.duration->loc), op_name, which, op_name, range_text(ms), unit));
  } else if (first.duration->kind == plan::DurationSpec::Kind::Lookup) {
    out.approximations.push_back(fmt::format(
        "{}: duration lookup {} of {} becomes the bounds of all its rows, Duration{} {} (CHIMP's move-duration "
        "reasoning only knows the thesis domain's !move_base/RobotAt)",
        where(first.duration->loc), first.duration->table, op_name, range_text(ms), unit));
  }
  return out;
}

}  // namespace sc::translators
