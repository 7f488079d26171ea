#pragma once
// The engine for a compiled HDDL model: the interpreter evaluator plus %STATE-KEY, a Lisp
// function that returns a 60-bit fingerprint of the current state (StateView::fingerprint:
// the types and the compiler's own % marks are left out; static atoms only add a constant).
// Cycle avoidance (compile.hpp) records it with a task instance to recognise the same
// instance recurring under the same state. The state keeps it up to date as atoms change
// (a sum of per-atom hashes, so it does not depend on the order of the atoms): reading it
// costs nothing, where summing the fluent atoms at each recursive method took most of the
// search time on large states (Blocksworld-HPDDL pfile_1000: 58% of the samples).
// It also holds the failure memo's table: (%VISIT args...) records the arguments' hash and
// answers whether it was new, (%LEFT args...) erases it, (%PROGRESS) is the path's progress
// (StateView::progress); the table is outside the search's trails, so backtracking keeps it.
#include <memory>

#include "lisp/interpreter.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/hddl/compile.hpp"

namespace sc::shop::hddl {

// `interpreter` must outlive the evaluator; a Planner built on it plans a compiled HDDL model.
std::unique_ptr<Evaluator> make_evaluator(lisp::Interpreter& interpreter);

}  // namespace sc::shop::hddl
