#pragma once
// Writes translated schemas and the problem as CHIMP .ddl / .pdl text (docs/chimp-input.md).
// Constants inside fluents become variables restricted with Values, as CHIMP domains write
// them. Exclusions ("no fluent P(...) while the task runs") become reusable resources: every
// fluent P matching the filters uses 1 unit while it holds, and the task uses the whole
// capacity, so the resource scheduler can only order the two apart.
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "support/limits.hpp"
#include "translators/clause.hpp"
#include "translators/translation_report.hpp"

namespace sc::translators {

struct SchemaDraft {
  bool is_operator = false;
  std::string comment;
  Pattern head;
  Clause clause;
  std::vector<size_t> deleted;  // indices into clause.pre
  std::vector<Pattern> adds;
  std::vector<Pattern> subtasks;
  std::vector<std::pair<size_t, size_t>> orderings;
  bool before = true;              // orderings also constrain execution (Before)
  std::vector<std::string> lines;  // extra lines (Duration, ResourceUsage of a resource map)
  SourceLoc loc;
};

struct GroundFluentText {
  std::string predicate;
  std::vector<std::string> args;
};

class ChimpWriter {
 public:
  // `values_at(fluent, position)`: the constants a fluent argument can take (nullopt: any).
  // Values a fluent (predicate, arity) can hold at a 1-based position; nullopt = not known finite.
  using ValueDomain = std::function<std::optional<std::set<std::string>>(const std::string&, size_t, size_t)>;
  ChimpWriter(ValueDomain values_at, TranslationReport& report) : values_at_(std::move(values_at)), report_(report) {}

  void add(SchemaDraft schema) { schemas_.push_back(std::move(schema)); }
  void add_resource(const std::string& name, int64_t capacity);
  void set_constants(std::set<std::string> constants) { constants_ = std::move(constants); }
  // Subtasks are ordered for planning only: the summary then notes reads that may race a change.
  void set_parallel(bool parallel) { parallel_ = parallel; }
  // (StateVariable fluent position values...): at most one such fluent per value at a time.
  void add_state_variable(const std::string& fluent, size_t position, const std::set<std::string>& values);
  // Ticked per unit of work that can add up (schemas, watched fluents, filter combinations);
  // its hook enforces the translation's limits.
  void set_ticker(Ticker* ticker) { ticker_ = ticker; }
  // Declares a predicate the problem uses (the domain's PredicateSymbols list it).
  void declare(const std::string& predicate, size_t arity) { note(predicate, arity); }

  [[nodiscard]] std::string domain_text(const std::string& name, const std::vector<std::string>& comments);
  [[nodiscard]] std::string problem_text(const std::string& name, const std::vector<GroundFluentText>& fluents,
                                         const std::vector<Pattern>& tasks,
                                         const std::vector<std::pair<size_t, size_t>>& orderings, bool before) const;

 private:
  // Fluents an exclusion resource watches: predicate and (fluent position, constant) filters.
  struct WatchedFluents {
    std::string resource;
    std::string predicate;
    std::vector<std::pair<size_t, std::string>> filters;
  };

  std::string schema_text(const SchemaDraft& s, const std::vector<std::string>& exclusion_usage);
  std::vector<std::string> exclusion_usages(const SchemaDraft& s);
  std::vector<std::string> exclusion_lines(const SchemaDraft& s, const Exclusion& e);
  // The one usage line of a group of exclusions that count together (Exclusion::group).
  std::optional<std::string> group_line(const SchemaDraft& s, const std::vector<const Exclusion*>& members);
  // The resource that `key` names, made on first use: each fluent matching one of `fluents`
  // (predicate, position -> constant filters) uses one unit of it while it holds.
  std::string exclusion_resource(const std::string& key, const std::vector<WatchedFluents>& fluents);
  // Usages of 1 unit of every exclusion resource whose fluents the operator adds or deletes.
  [[nodiscard]] std::vector<std::string> change_usages(const SchemaDraft& s, const std::vector<std::string>& own) const;
  void note(const std::string& predicate, size_t arity);
  // Two patterns with one state-variable key: fluents that hold at one instant are one fluent.
  [[nodiscard]] bool same_state(const Clause& clause, const Pattern& a, const Pattern& b) const;

  ValueDomain values_at_;
  TranslationReport& report_;
  std::vector<SchemaDraft> schemas_;
  std::set<std::string> constants_;
  std::vector<std::string> predicates_;
  std::set<std::string> predicate_set_;
  std::vector<std::pair<std::string, int64_t>> resources_;
  std::set<std::string> resource_set_;
  std::vector<std::string> fluent_usages_;
  std::vector<std::string> state_variables_;
  std::map<std::string, std::string> exclusion_resource_;  // filter key -> resource name
  std::vector<WatchedFluents> watched_;
  std::map<std::string, std::vector<size_t>> watched_by_predicate_;  // predicate -> indices into watched_
  std::map<std::string, std::vector<std::pair<size_t, std::set<std::string>>>> state_keys_;  // fluent -> (position, values)
  std::vector<SourceLoc> start_only_;  // operators with a read that may be their own deletion
  bool parallel_ = false;
  Ticker* ticker_ = nullptr;
  size_t max_args_ = 1;
};

// Capacity of exclusion resources: larger than any number of fluents that can hold at once.
inline constexpr int64_t kExclusionCapacity = 1000000;
// Latest end of a task with exclusions (ms): below CHIMP's default horizon of one hour.
inline constexpr int64_t kExclusionDeadline = 3500000;

}  // namespace sc::translators
