// The one table of CHIMP temporal relations: names, bound groups and their defaults. It also
// implements the name functions declared in chimp/model/relation.hpp.
#include <fmt/format.h>

#include <array>
#include <string>

#include "chimp/temporal/allen.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {

constexpr Bounds kGap{1, kInf};    // strict relations: at least 1 ms
constexpr Bounds kOpen{0, kInf};   // non-strict relations, durations, absolute times
constexpr Bounds kNone{0, kInf};   // unused slot

constexpr RelationSpec binary(Relation r, std::string_view name, uint8_t groups, Bounds d) {
  return {r, name, false, 0, groups, {groups > 0 ? d : kNone, groups > 1 ? d : kNone,
                                      groups > 2 ? d : kNone},
          {d.lo, d.lo, d.lo}};
}
constexpr RelationSpec unary(Relation r, std::string_view name, uint8_t min_groups,
                             uint8_t max_groups) {
  return {r, name, true, min_groups, max_groups, {kOpen, kOpen, kNone}, {0, 0, 0}};
}

using R = Relation;
constexpr std::array<RelationSpec, kRelationCount> kTable{{
    binary(R::Before, "Before", 1, kGap),
    binary(R::Meets, "Meets", 0, kNone),
    binary(R::Overlaps, "Overlaps", 3, kGap),
    binary(R::FinishedBy, "FinishedBy", 1, kGap),
    binary(R::Contains, "Contains", 2, kGap),
    binary(R::StartedBy, "StartedBy", 1, kGap),
    binary(R::Equals, "Equals", 0, kNone),
    binary(R::Starts, "Starts", 1, kGap),
    binary(R::During, "During", 2, kGap),
    binary(R::Finishes, "Finishes", 1, kGap),
    binary(R::OverlappedBy, "OverlappedBy", 3, kGap),
    binary(R::After, "After", 1, kGap),
    binary(R::MetBy, "MetBy", 0, kNone),
    binary(R::BeforeOrMeets, "BeforeOrMeets", 1, kOpen),
    binary(R::MetByOrAfter, "MetByOrAfter", 1, kOpen),
    binary(R::MetByOrOverlappedBy, "MetByOrOverlappedBy", 1, kOpen),
    binary(R::MetByOrOverlappedByOrAfter, "MetByOrOverlappedByOrAfter", 0, kNone),
    binary(R::MetByOrOverlappedByOrIsFinishedByOrDuring,
           "MetByOrOverlappedByOrIsFinishedByOrDuring", 1, kOpen),
    binary(R::MeetsOrOverlapsOrBefore, "MeetsOrOverlapsOrBefore", 0, kNone),
    binary(R::DuringOrEquals, "DuringOrEquals", 2, kOpen),
    binary(R::DuringOrEqualsOrStartsOrFinishes, "DuringOrEqualsOrStartsOrFinishes", 2, kOpen),
    binary(R::MeetsOrOverlapsOrFinishedByOrContains, "MeetsOrOverlapsOrFinishedByOrContains", 1,
           kOpen),
    binary(R::ContainsOrStartedByOrOverlappedByOrMetBy,
           "ContainsOrStartedByOrOverlappedByOrMetBy", 1, kOpen),
    binary(R::EndsDuring, "EndsDuring", 0, kNone),
    binary(R::EndsOrEndedBy, "EndsOrEndedBy", 1, kOpen),
    binary(R::StartsOrStartedBy, "StartsOrStartedBy", 1, kOpen),
    binary(R::NotBeforeAndNotAfter, "NotBeforeAndNotAfter", 0, kNone),
    unary(R::Duration, "Duration", 1, 1),
    unary(R::Release, "Release", 1, 1),
    unary(R::Deadline, "Deadline", 1, 1),
    unary(R::At, "At", 2, 2),
    unary(R::Forever, "Forever", 0, 0),
}};

constexpr bool table_in_enum_order() {
  for (size_t i = 0; i < kTable.size(); ++i) {
    if (static_cast<size_t>(kTable[i].relation) != i) return false;
  }
  return true;
}
static_assert(table_in_enum_order(), "kTable must list relations in enum order");

std::string bound_text(Time value) { return value == kInf ? "INF" : std::to_string(value); }

}  // namespace

const RelationSpec& relation_spec(Relation relation) {
  return kTable[static_cast<size_t>(relation)];
}

std::string_view relation_name(Relation relation) { return relation_spec(relation).name; }

std::optional<Relation> relation_from_name(std::string_view name) {
  for (const RelationSpec& spec : kTable) {
    if (spec.name == name) return spec.relation;
  }
  return std::nullopt;
}

bool is_unary(Relation relation) { return relation_spec(relation).unary; }
int max_bound_groups(Relation relation) { return relation_spec(relation).max_groups; }
int min_bound_groups(Relation relation) { return relation_spec(relation).min_groups; }

Relation relation_named(std::string_view name, SourceLoc loc) {
  if (auto found = relation_from_name(name)) return *found;
  std::string known;
  for (const RelationSpec& spec : kTable) {
    if (!known.empty()) known += ", ";
    known += spec.name;
  }
  throw Error(fmt::format("unknown temporal relation '{}'; expected one of: {}", name, known),
              loc);
}

TemporalRelation make_relation(Relation relation, std::span<const Bounds> groups,
                               SourceLoc loc) {
  const RelationSpec& spec = relation_spec(relation);
  if (groups.size() < spec.min_groups || groups.size() > spec.max_groups) {
    const std::string expected =
        spec.min_groups == spec.max_groups
            ? fmt::format("exactly {}", spec.max_groups)
            : fmt::format("{} to {}", spec.min_groups, spec.max_groups);
    throw Error(fmt::format("{} takes {} [lo,hi] bound group(s), found {}", spec.name, expected,
                            groups.size()),
                loc);
  }
  TemporalRelation result{relation, spec.defaults};
  for (size_t i = 0; i < groups.size(); ++i) {
    const Bounds& g = groups[i];
    const auto shown = fmt::format("[{},{}]", bound_text(g.lo), bound_text(g.hi));
    if (g.lo == kInf) {
      throw Error(fmt::format("{}: bound group {} {} has lower bound INF; expected a number",
                              spec.name, i + 1, shown),
                  loc);
    }
    if (g.lo > g.hi) {
      throw Error(fmt::format("{}: bound group {} {} has lower bound above upper bound",
                              spec.name, i + 1, shown),
                  loc);
    }
    if (g.lo < spec.least_lower[i]) {
      throw Error(fmt::format("{}: bound group {} {} needs a lower bound of at least {}",
                              spec.name, i + 1, shown, spec.least_lower[i]),
                  loc);
    }
    result.bounds[i] = g;
  }
  return result;
}

}  // namespace sc::chimp
