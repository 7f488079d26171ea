#include "chimp/heuristics/value_ordering.hpp"

#include <array>
#include <utility>

#include "support/diagnostic.hpp"

namespace sc::chimp::heuristics {
namespace {

struct NamedCriterion {
  std::string_view name;
  std::string_view digit;
  Criterion criterion;
};

constexpr std::array<NamedCriterion, 8> kNames{{
    {"unify", "1", Criterion::Unify},
    {"fewestsubs", "2", Criterion::FewestSubs},
    {"earliest", "3", Criterion::Earliest},
    {"newest", "4", Criterion::Newest},
    {"oldest", "", Criterion::Oldest},
    {"deepest", "5", Criterion::Deepest},
    {"shallowest", "", Criterion::Shallowest},
    {"weight", "6", Criterion::Weight},
}};

template <typename T>
int order(T preferred_smaller, T other) {
  if (preferred_smaller < other) return -1;
  if (other < preferred_smaller) return 1;
  return 0;
}

}  // namespace

ValueOrdering::ValueOrdering()
    : criteria_{Criterion::Unify, Criterion::Deepest, Criterion::Weight, Criterion::Newest} {}

ValueOrdering ValueOrdering::parse(std::string_view text) {
  std::vector<Criterion> criteria;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t comma = text.find(',', pos);
    if (comma == std::string_view::npos) comma = text.size();
    std::string_view item = text.substr(pos, comma - pos);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    if (!item.empty()) {
      bool found = false;
      for (const auto& named : kNames) {
        if (item == named.name || (!named.digit.empty() && item == named.digit)) {
          criteria.push_back(named.criterion);
          found = true;
          break;
        }
      }
      if (!found) {
        throw Error(fmt::format("unknown heuristic criterion '{}': expected one of unify, fewestsubs, "
                                "earliest, newest, oldest, deepest, shallowest, weight (or 1-6)",
                                item));
      }
    }
    pos = comma + 1;
  }
  return ValueOrdering(std::move(criteria));
}

int ValueOrdering::compare(const ValueKeys& a, const ValueKeys& b) const {
  for (Criterion criterion : criteria_) {
    int c = 0;
    switch (criterion) {
      case Criterion::Unify: c = order(!a.unification, !b.unification); break;
      case Criterion::FewestSubs: c = order(a.subtasks, b.subtasks); break;
      case Criterion::Earliest: c = order(a.task_earliest_start, b.task_earliest_start); break;
      case Criterion::Newest: c = order(b.precondition_start_sum, a.precondition_start_sum); break;
      case Criterion::Oldest: c = order(a.precondition_start_sum, b.precondition_start_sum); break;
      case Criterion::Deepest: c = order(b.depth, a.depth); break;
      case Criterion::Shallowest: c = order(a.depth, b.depth); break;
      case Criterion::Weight: c = order(b.weight, a.weight); break;
    }
    if (c != 0) return c;
  }
  if (int c = order(a.repeats_ancestor, b.repeats_ancestor); c != 0) return c;
  if (int c = order(a.new_fluents, b.new_fluents); c != 0) return c;
  return order(a.task_latest_start, b.task_latest_start);
}

std::string ValueOrdering::describe() const {
  std::string out;
  for (Criterion criterion : criteria_) {
    for (const auto& named : kNames) {
      if (named.criterion == criterion) {
        if (!out.empty()) out += ',';
        out += named.name;
      }
    }
  }
  return out;
}

}  // namespace sc::chimp::heuristics
