#pragma once
// Value-ordering heuristics for HTN meta-values (thesis §5.4). A meta-value is summarised by
// the keys below; a heuristic is a lexicographic list of criteria, each preferring one side.
// Criteria 1-6 of §5.4 plus the "oldest" and "shallowest" inversions used by the original's
// comparator classes:
//   unify     1  prefer unification with an already planned task
//   fewestsubs 2 fewer subtasks
//   earliest  3  earlier earliest start of the task being planned
//   newest    4  larger sum of the precondition fluents' earliest starts (newer bindings)
//   oldest       smaller such sum
//   deepest   5  deeper task in the decomposition tree (depth-first flavour)
//   shallowest   shallower task (breadth-first flavour)
//   weight    6  higher method/operator weight
// The default is the original CLI's UnifyDeepestWeightNewestbindings. Values the criteria
// cannot separate are ordered by the tie-breaks below, then by generation order:
//   - a method whose new subtask repeats one of the task's ancestors (same name, same ground
//     arguments, e.g. navigate(r a b) -> move(r a c), navigate(r c b) under navigate(r c b))
//     comes after the ones that do not: it is a detour back to a state already being planned;
//   - fewer new fluents (subtasks or effects) first: the value that commits the network to
//     the least, e.g. a method that finds its task already achieved;
//   - the task's latest start, the most urgent task first.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace sc::chimp::heuristics {

struct ValueKeys {
  bool unification = false;
  int32_t subtasks = 0;
  int64_t task_earliest_start = 0;
  int64_t task_latest_start = 0;
  int64_t precondition_start_sum = 0;
  int32_t depth = 0;
  int64_t weight = 0;
  bool repeats_ancestor = false;
  int32_t new_fluents = 0;
};

enum class Criterion : uint8_t { Unify, FewestSubs, Earliest, Newest, Oldest, Deepest, Shallowest, Weight };

class ValueOrdering {
 public:
  ValueOrdering();  // the default: unify, deepest, weight, newest
  explicit ValueOrdering(std::vector<Criterion> criteria) : criteria_(std::move(criteria)) {}
  // "unify,deepest,weight,newest" (names above, or the digits 1-6); throws sc::Error on an
  // unknown name.
  static ValueOrdering parse(std::string_view text);
  // Negative if a is preferred, positive if b is, 0 if the criteria cannot tell them apart.
  [[nodiscard]] int compare(const ValueKeys& a, const ValueKeys& b) const;
  [[nodiscard]] bool prefers(const ValueKeys& a, const ValueKeys& b) const { return compare(a, b) < 0; }
  [[nodiscard]] const std::vector<Criterion>& criteria() const { return criteria_; }
  [[nodiscard]] std::string describe() const;

 private:
  std::vector<Criterion> criteria_;
};

}  // namespace sc::chimp::heuristics
