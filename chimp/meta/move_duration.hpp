#pragma once
// Move-duration meta-constraint (thesis Def. 5.11): every planned `!move_base` without a
// duration gets exactly one meta-value, a moveduration constraint bounding its duration by the
// minimal travel time from the area of its RobotAt precondition to its target area. A pair
// missing from the table leaves no meta-value, so the branch fails (as in the original).
//
// Table file: tab-separated, one header line, then `from_area to_area min_ms max_ms` per line
// (max may be INF); `#` starts a comment. This is the layout of the original's lookup table.
#include <map>
#include <string>
#include <utility>

#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class MoveDurationTable {
 public:
  // Throws sc::Error with file:line for malformed lines.
  static MoveDurationTable load(const std::string& path);
  void add(std::string from, std::string to, Bounds bounds) { entries_[{std::move(from), std::move(to)}] = bounds; }
  [[nodiscard]] std::optional<Bounds> find(const std::string& from, const std::string& to) const;
  [[nodiscard]] size_t size() const { return entries_.size(); }

 private:
  std::map<std::pair<std::string, std::string>, Bounds> entries_;
};

class MoveDurationMetaConstraint : public search::MetaConstraint {
 public:
  MoveDurationMetaConstraint(MoveDurationTable table, SymbolId move_base, SymbolId robot_at)
      : table_(std::move(table)), move_base_(move_base), robot_at_(robot_at) {}
  [[nodiscard]] std::string_view name() const override { return "MoveDuration"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;

 private:
  MoveDurationTable table_;
  SymbolId move_base_;
  SymbolId robot_at_;
};

}  // namespace sc::chimp::meta
