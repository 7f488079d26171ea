#pragma once
// The CHIMP side of a translated condition: what one operator or method alternative can
// state. A SHOP precondition becomes a disjunction of Clauses (one CHIMP schema each).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc::translators {

// A fluent argument: a variable ("?X") or a constant.
struct Arg {
  bool variable = true;
  std::string text;
  friend bool operator==(const Arg&, const Arg&) = default;
};

struct Pattern {
  std::string predicate;
  std::vector<Arg> args;
  bool is_static = false;  // a fact no operator changes
  SourceLoc loc;
};

// "No fluent matching `pattern` holds while the task runs", applying only when every
// variable in `when` has the given value. Variables of `pattern` that are bound by the
// schema are compared; the others (named in `free`) match anything.
//
// Exclusions of one `group` (non-zero) count together: at most `tolerated` fluents matching
// any of their patterns may hold at once ("at most one x with P(x)").
struct Exclusion {
  Pattern pattern;
  std::set<std::string> free;
  std::map<std::string, std::string> when;
  SourceLoc loc;
  size_t group = 0;
  size_t tolerated = 0;
  // The helper task (a method's check) whose methods state it, 0 for none. Helpers of one
  // branch run at the same time, and two of them may exclude the same fluent ("c is not on
  // the table" of one candidate, "nothing but c' is" of another): each helper gets its own
  // copy of the exclusion's resource, or their full usages would exclude each other.
  size_t copy = 0;
};

struct Clause {
  std::vector<Pattern> pre;
  std::map<std::string, size_t> individual_pre;  // record individual variable -> its precondition
  std::map<std::string, std::set<std::string>> values;  // variable -> allowed constants
  std::map<std::string, std::set<std::string>> not_values;
  std::vector<std::pair<Arg, Arg>> different;
  std::vector<Exclusion> exclusions;
  std::map<std::string, Arg> binding;  // SHOP variable -> the term it was unified with
  // Disjunctions that must hold as well, kept apart instead of multiplied out: a negation
  // over the candidates of a variable gives one per candidate, and their product would
  // have exponentially many alternatives. A method checks each with a helper task that has
  // one method per alternative.
  std::vector<std::vector<Clause>> checks;

  // A SHOP variable's term under `binding` (itself when unbound).
  [[nodiscard]] Arg resolve(const std::string& variable) const;

  // True when the clause requires nothing.
  [[nodiscard]] bool trivial() const {
    return pre.empty() && values.empty() && not_values.empty() && different.empty() && exclusions.empty() &&
           checks.empty();
  }
  // Adds the restrictions and exclusions of `other` (its preconditions too).
  void merge(const Clause& other);
};

}  // namespace sc::translators
