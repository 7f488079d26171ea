#pragma once
// What a translation kept, changed or lost, construct by construct. Every finding names
// the SHOP form's file:line:col; the summary counts findings per construct kind and says
// whether the translation is exact (every CHIMP plan of it is a plan of the SHOP domain).
#include <array>
#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "support/source.hpp"

namespace sc::translators {

enum class Construct : uint8_t {
  ReifiedFluent,  // (Instance C ?i) + property atoms merged into one CHIMP fluent
  Counter,        // step counter atoms and their increment
  FreshName,      // new names built with intern/format
  StaticFact,     // facts no operator changes
  Axiom,          // axiom calls (unfolded, equality, recursive)
  Negation,       // (not ...)
  IfThenElse,     // method branches after the first
  Disjunction,    // (or ...)
  Forall,         // forall in preconditions or effects
  LispCall,       // eval / call / assign / other Lisp tests
  Effect,         // add and delete lists
  TaskList,       // subtask lists, :immediate
  kCount
};

enum class Outcome : uint8_t { Exact, Approximated, Dropped };

struct Finding {
  Construct construct = Construct::Axiom;
  Outcome outcome = Outcome::Exact;
  SourceLoc loc;
  std::string message;  // empty for plain exact counts
};

class TranslationReport {
 public:
  // Counts an exactly translated construct; no message is kept.
  void exact(Construct c, SourceLoc loc) { add({c, Outcome::Exact, loc, {}}); }
  void approximated(Construct c, SourceLoc loc, std::string message) {
    add({c, Outcome::Approximated, loc, std::move(message)});
  }
  void dropped(Construct c, SourceLoc loc, std::string message) {
    add({c, Outcome::Dropped, loc, std::move(message)});
  }
  // Findings so far, and dropping those made since: a compiler that tries one rewriting and
  // gives it up takes back what the attempt reported.
  [[nodiscard]] size_t mark() const { return findings_.size(); }
  void rollback(size_t mark) { erase(mark, findings_.size()); }
  // Drops the findings made between two marks.
  void erase(size_t from, size_t to);
  // True when every finding since `mark` is exact.
  [[nodiscard]] bool exact_since(size_t mark) const;
  // A note said once for the whole translation (e.g. "counters are dropped"), not counted.
  void note(std::string message);

  // True when nothing was approximated or dropped in a way that changes the plans.
  [[nodiscard]] bool exact() const;
  [[nodiscard]] const std::vector<Finding>& findings() const { return findings_; }
  // "file:line:col: warning: message" lines, one per approximated or dropped finding.
  [[nodiscard]] std::vector<std::string> warning_lines() const;
  // The one-screen summary: notes, per construct kind the counts, the order mode, exactness.
  [[nodiscard]] std::string summary(bool parallel) const;

  static const char* construct_name(Construct c);

 private:
  void add(Finding f);
  std::vector<Finding> findings_;
  // The findings other than Exact, as (outcome, file, line, column, message), to report each once.
  std::set<std::tuple<int, uint32_t, uint32_t, uint32_t, std::string>> reported_;
  std::vector<std::string> notes_;
};

}  // namespace sc::translators
