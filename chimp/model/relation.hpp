#pragma once
// Temporal relation names of CHIMP files and their metric bounds.
//
// Binary relations are Allen interval relations (and the convex disjunctions the Meta-CSP
// framework names) from the first argument A to the second B. Unary relations constrain one
// interval: Duration (A.e - A.s), Release (A.s absolute), Deadline (A.e absolute),
// At (A.s and A.e absolute: two bound groups), Forever (A.e = horizon, no bounds).
// The meaning and defaults of each bound group are documented in chimp/temporal/allen.hpp,
// whose relation table (chimp/temporal/relation_table.cpp) also defines the functions below;
// the model only stores the groups in file order.
#include <cstdint>
#include <limits>
#include <optional>
#include <string_view>

namespace sc::chimp {

enum class Relation : uint8_t {
  // binary, basic Allen relations
  Before, Meets, Overlaps, FinishedBy, Contains, StartedBy, Equals, Starts, During,
  Finishes, OverlappedBy, After, MetBy,
  // binary, convex disjunctions
  BeforeOrMeets, MetByOrAfter, MetByOrOverlappedBy, MetByOrOverlappedByOrAfter,
  MetByOrOverlappedByOrIsFinishedByOrDuring, MeetsOrOverlapsOrBefore, DuringOrEquals,
  DuringOrEqualsOrStartsOrFinishes, MeetsOrOverlapsOrFinishedByOrContains,
  ContainsOrStartedByOrOverlappedByOrMetBy, EndsDuring, EndsOrEndedBy, StartsOrStartedBy,
  NotBeforeAndNotAfter,
  // unary
  Duration, Release, Deadline, At, Forever,
};

inline constexpr int kRelationCount = static_cast<int>(Relation::Forever) + 1;

// The spelling used in .ddl/.pdl files.
[[nodiscard]] std::string_view relation_name(Relation relation);
[[nodiscard]] std::optional<Relation> relation_from_name(std::string_view name);
[[nodiscard]] bool is_unary(Relation relation);
// Largest number of [lo,hi] groups the relation accepts; for Duration, Release and Deadline
// exactly one group is required, for At exactly two, Forever takes none.
[[nodiscard]] int max_bound_groups(Relation relation);
[[nodiscard]] int min_bound_groups(Relation relation);

// Unbounded ("INF" in files). Kept as the largest int64 so comparisons need no special case.
inline constexpr int64_t kInf = std::numeric_limits<int64_t>::max();

struct Bounds {
  int64_t lo = 0;
  int64_t hi = kInf;
  friend bool operator==(const Bounds&, const Bounds&) = default;
};

}  // namespace sc::chimp
