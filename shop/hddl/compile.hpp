#pragma once
// The HDDL front end of the SHOP engine: an HDDL domain and problem (parsers/hddl) become
// the engine's SHOP domain and problem (shop/model), so that total-order HDDL is planned by
// the same search as SHOP files. What is compiled and why: docs/hddl.md.
//  - types become static predicates: the state holds (%T o) for every object o of type T or
//    of a subtype of T, and every typed variable is bound or checked by such an atom;
//  - each HDDL method becomes a one-branch SHOP method named as in the domain, with its
//    precondition ordered so that state atoms bind variables before type enumeration, the
//    atom with the fewest unbound variables first, filters as soon as they are ground;
//  - precondition pull-up: a method whose first subtask is an action also checks that
//    action's precondition (the action runs in the state the method is chosen in), and the
//    static conjuncts of its later action subtasks (no action changes them);
//  - cycle avoidance: a task that can recur in its own decomposition is marked with the
//    state's fingerprint while a method that can lead back to it decomposes an instance;
//    such a method does not decompose the same instance again under the same state
//    (internal !! operators, fingerprint from state_key.hpp);
//  - failure memo: such a method that leads back other than by its last subtask (left or
//    middle recursion) also records (method, args, fingerprint, progress) in a table that
//    backtracking keeps, erased when its subtasks complete: a record left is not retried;
//  - deferred binding: a variable only passed on to a non-recursive abstract subtask is left
//    to that subtask's methods to bind (their type checks of the task's arguments);
//  - settled goal literals: before each task of the initial task network, the goal literals
//    that no task from there on can change must hold (settled_goals.hpp);
//  - the initial task network becomes the one method of a synthetic root task, and the goal
//    a final internal operator !!%GOAL whose precondition is the goal.
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "parsers/hddl/syntax.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::hddl {

struct CompileOptions {
  bool pull_up = true;          // precondition pull-up (see above)
  bool literal_order = true;    // fewest unbound variables first, filters early (else as written)
  bool lazy_binding = true;     // a method's later binding conjuncts are solved in internal levels
  bool cycle_avoidance = true;  // a recursive task instance is not re-entered under the same state
  // Left/middle recursion: an instance that failed under a state is not retried at the same
  // point of the path (beside the path marks, which keep the cycle cut exact).
  bool failure_memo = true;
  bool deferred_binding = true;  // a variable only passed on to an abstract subtask is bound there
  // Before each task of the initial network, the goal literals no later task can change.
  bool settled_goals = true;
};

struct Compiled {
  Domain domain;
  Problem problem;
  // Every symbol made from an HDDL name (operator symbols !NAME included) -> the spelling in
  // the HDDL files (the domain's first, for names used in both).
  std::unordered_map<lisp::SymbolId, std::string> spelling;
  lisp::SymbolId root_task = 0;    // the synthetic root task (not part of HDDL plans)
  lisp::SymbolId goal_action = 0;  // !!%GOAL (not part of HDDL plans)
  std::set<lisp::SymbolId> hidden_tasks;  // internal tasks of lazy binding (not part of HDDL plans)
};

Compiled compile(const parsers::hddl::Domain& domain, const parsers::hddl::Problem& problem, const CompileOptions& options = {});

}  // namespace sc::shop::hddl
