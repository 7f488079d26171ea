#pragma once
// A CHIMP problem (thesis Def. 5.7): the initial constraint network (ground state fluents
// with their temporal constraints) and the goal tasks, for one Domain. Built from a .pdl
// file by chimp/model/build_problem.hpp; it shares the domain's SymbolTable.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "chimp/model/domain.hpp"

namespace sc::chimp {

// A fluent of the problem: (Fluent f1 On(mug1 counter1)) or (Task t0 serve(guest1)).
// State fluents are always ground. A goal task may leave arguments open, as in
// (Task t0 bring(?c p12)): such an argument holds the interned variable name ("?c", never an
// argument symbol) and its position is listed in variable_args; each task's variables are
// its own (the same name in two tasks does not link them).
struct GroundFluent {
  SymbolId label = 0;
  SymbolId predicate = 0;
  std::vector<SymbolId> args;
  std::vector<uint32_t> variable_args;  // 0-based positions into args; tasks only
  std::vector<int64_t> integer_args;
  SourceLoc loc;
  [[nodiscard]] bool is_ground() const { return variable_args.empty(); }
};

// A reference to a problem fluent: a state fluent (index into Problem::fluents) or a goal
// task (index into Problem::tasks).
struct ProblemRef {
  enum class Kind : uint8_t { Fluent, Task };
  Kind kind = Kind::Fluent;
  uint32_t index = 0;
  friend bool operator==(const ProblemRef&, const ProblemRef&) = default;
};

struct ProblemConstraint {
  Relation relation = Relation::Release;
  std::vector<Bounds> bounds;
  ProblemRef from;
  ProblemRef to;  // == from for unary relations
  SourceLoc loc;
};

class Problem {
 public:
  const Domain* domain = nullptr;
  std::shared_ptr<SymbolTable> symbols;       // the domain's table
  std::vector<SymbolId> argument_symbols;     // ArgumentSymbols, file order, no duplicates
  std::map<SymbolId, std::vector<SymbolId>> instances;  // Instances: type -> objects
  std::vector<GroundFluent> fluents;          // initial state, file order
  std::vector<GroundFluent> tasks;            // goal tasks, file order
  std::vector<ProblemConstraint> constraints; // file order
  std::vector<Ordering> orderings;            // indices into tasks
  std::vector<Warning> warnings;
  SourceLoc loc;

  [[nodiscard]] const std::string& text(SymbolId id) const { return symbols->name(id); }
  [[nodiscard]] bool is_argument_symbol(SymbolId id) const;
  // The instances of a type; empty if the problem does not declare it.
  [[nodiscard]] const std::vector<SymbolId>& instances_of(SymbolId type) const;
  // Constraints whose from or to is `ref`, in file order (indices into constraints).
  [[nodiscard]] std::vector<uint32_t> constraints_on(ProblemRef ref) const;

  void index();  // rebuilds the argument-symbol lookup; build_problem calls it

 private:
  std::vector<bool> is_argument_;
};

}  // namespace sc::chimp
