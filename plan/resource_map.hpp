#pragma once
// The hand-written map operator -> resources of the post-pass (thesis §3.4.4, docs/postpass.md;
// every resource has capacity 1), with optional durations.
//
// File format (text, one operator a line):
//   # comment                      ('#' to the end of a line starts a comment anywhere)
//   OPERATOR  RESOURCES  [DURATION]
// Fields are separated by tabs or spaces. OPERATOR is matched case-insensitively and with
// any leading '!' ignored, so "!move_base", "move_base" and "!MOVE_BASE" are one operator.
// RESOURCES is a comma-separated list without blanks, or "-" for none. A resource may name
// action arguments: "$1" is replaced by the first argument, so "arm_$1" on
// (!move_arm LEFTARM1) is the resource "arm_LEFTARM1". DURATION is a non-negative integer
// (default 1 time unit). Operators missing from the map use no resource and duration 1:
// they are assumed to run in parallel with everything (the thesis's caveat).
//
// A durations file ("OPERATOR DURATION" lines, same comment and matching rules) overrides
// the durations of the map.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"
#include "support/source.hpp"

namespace sc::plan {

class ResourceMap {
 public:
  // Parses a file registered in SourceManager::global(); sc::Error "file:line:col: ..." for
  // malformed lines and operators given twice.
  static ResourceMap parse(uint32_t file);
  static ResourceMap load(const std::string& path);
  // Merges a durations file (registered in SourceManager::global()) over this map.
  void parse_durations(uint32_t file);
  void load_durations(const std::string& path);

  [[nodiscard]] bool knows(const Action& action) const;
  // Resources of one ground action, "$N" replaced, duplicates dropped, in map order.
  // sc::Error at the map entry when "$N" names an argument the action lacks.
  [[nodiscard]] std::vector<std::string> resources_of(const Action& action) const;
  [[nodiscard]] int64_t duration_of(const Action& action) const;

 private:
  struct Entry {
    std::vector<std::string> resources;
    SourceLoc loc;
  };
  // Keys are operator_key() of the spelled name.
  std::map<std::string, Entry, std::less<>> entries_;
  std::map<std::string, int64_t, std::less<>> durations_;
};

// Upper-cased name without leading '!': the matching rule of the map.
std::string operator_key(std::string_view name);

}  // namespace sc::plan
