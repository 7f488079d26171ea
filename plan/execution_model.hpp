#pragma once
// The execution model: how long each action of a plan takes and which resources it occupies
// while it runs. One file drives the SHOP serial schedule, both post-passes and the
// translation's Duration/ResourceUsage, so that every makespan of a comparison comes from the
// same numbers. The format is described in docs/execution-model.md; in short:
//
//   unit s 1000                        # name of the time unit, ms per unit
//   resource base                      # capacity 1
//   resource objMove 2                 # capacity 2
//   bookkeeping CNT                    # predicates the causal analysis ignores (fresh names)
//   causal FOO                         # never treated as bookkeeping
//   table travel 2                     # a duration lookup with two keys
//     areaA areaB 4
//     *     *     [3, INF]             # '*' matches any key; first matching row wins
//   end
//   operator !move_base ?to            # a rule: operator and argument pattern
//     duration lookup travel ^$1 $1    # $N = argument N; ^$N = argument N of the previous
//                                      #   action of the plan that looked this table up
//     uses base torso:1                # resource[:amount]
//   operator !pick_up_object ?o leftArm1
//     duration [10, 20]
//     uses leftArm1 base
//
// A ground action gets the uses of every rule that matches it (as CHIMP's ResourceUsage with
// Param filters add up) and its duration from the one matching rule that gives a duration
// (rules whose patterns overlap must not both give one: checked when reading). An action
// that no rule matches is an error: the model must describe the whole plan.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"
#include "support/source.hpp"

namespace sc::plan {

// Largest duration or capacity the model accepts (about 31 years in ms): sums of a few
// million of them stay far below INT64_MAX, and every sum is checked anyway.
constexpr int64_t kMaxModelValue = 1'000'000'000'000'000;

struct DurationRange {
  int64_t min = 0;
  std::optional<int64_t> max;  // nullopt: unbounded (INF)
};

struct ResourceUse {
  std::string resource;  // as declared
  int64_t amount = 1;
};

struct Resource {
  std::string name;
  int64_t capacity = 1;
  SourceLoc loc;
};

// One argument of a rule's pattern: a variable (matches anything) or a constant (matches
// the same symbol, case-insensitively: SHOP prints symbols upper-case).
struct PatternArg {
  bool variable = false;
  std::string text;  // as written, e.g. "?arm" or "leftArm1"
};

// A key of a duration lookup: argument N of this action, argument N of the previous action
// that looked up the same table, or a constant.
struct LookupKey {
  enum class Kind { Argument, PreviousArgument, Constant };
  Kind kind = Kind::Constant;
  size_t argument = 0;  // 1-based, for Argument / PreviousArgument
  std::string constant;
};

struct DurationSpec {
  enum class Kind { Fixed, Lookup };
  Kind kind = Kind::Fixed;
  DurationRange range;  // Fixed
  std::string table;    // Lookup
  std::vector<LookupKey> keys;
  SourceLoc loc;
};

struct OperatorRule {
  std::string name;  // as written, e.g. "!move_base"
  std::vector<PatternArg> args;
  std::vector<ResourceUse> uses;
  std::optional<DurationSpec> duration;
  SourceLoc loc;
};

struct LookupRow {
  std::vector<std::string> keys;  // "*" matches anything
  DurationRange range;
  SourceLoc loc;
};

struct LookupTable {
  std::string name;
  size_t arity = 0;
  std::vector<LookupRow> rows;
  SourceLoc loc;
  // The first row whose keys match (case-insensitively), or nullptr.
  [[nodiscard]] const LookupRow* find(const std::vector<std::string>& keys) const;
};

// What the model says about one action of a plan.
struct ActionUsage {
  std::vector<ResourceUse> uses;  // summed per resource, in declaration order of the resources
  DurationRange duration;
};

class ExecutionModel {
 public:
  // Parses a file registered in SourceManager::global(); sc::Error "file:line:col: ..." on
  // malformed input.
  static ExecutionModel parse(uint32_t file);
  static ExecutionModel load(const std::string& path);

  [[nodiscard]] const std::string& time_unit() const { return unit_; }
  [[nodiscard]] int64_t ms_per_unit() const { return ms_per_unit_; }
  [[nodiscard]] const std::vector<Resource>& resources() const { return resources_; }
  [[nodiscard]] const Resource* resource(std::string_view name) const;
  [[nodiscard]] const std::vector<OperatorRule>& rules() const { return rules_; }
  // The rules of one operator (matched as the plan matches: case-insensitive, leading '!'s
  // ignored), in file order: what the translator turns into ResourceUsage and Duration.
  [[nodiscard]] std::vector<const OperatorRule*> rules_of(std::string_view op) const;
  [[nodiscard]] const LookupTable* table(std::string_view name) const;
  // Predicates declared with `bookkeeping` / `causal` (upper-cased, as SHOP prints them).
  [[nodiscard]] const std::vector<std::string>& bookkeeping() const { return bookkeeping_; }
  [[nodiscard]] const std::vector<std::string>& causal() const { return causal_; }

  // Usage of every action of a plan, in action order (lookups with ^$N read the actions
  // before). sc::Error naming the action when no rule matches it, none gives a duration, a
  // lookup finds no row, or the amounts on one resource exceed its capacity.
  [[nodiscard]] std::vector<ActionUsage> ground(const Plan& plan) const;

 private:
  std::string unit_ = "unit";
  int64_t ms_per_unit_ = 0;  // 0: not convertible to ms
  std::vector<Resource> resources_;
  std::vector<OperatorRule> rules_;
  std::vector<LookupTable> tables_;
  std::vector<std::string> bookkeeping_, causal_;
  friend class ModelReader;
};

// Symbols compared as SHOP prints them: case-insensitively.
bool same_symbol(std::string_view a, std::string_view b);
// The action's resources as names (each once) for display: Action::resources.
std::vector<std::string> resource_names(const ActionUsage& usage);
// a + b, sc::Error (naming `what`) instead of signed overflow.
int64_t checked_add(int64_t a, int64_t b, std::string_view what);

// Gives a totally ordered plan the model's resources and its serial schedule with the minimum
// durations (precedences become the chain). Returns the serial makespan.
int64_t schedule_serially(Plan& plan, const ExecutionModel& model);

}  // namespace sc::plan
