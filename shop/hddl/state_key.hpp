#pragma once
// The engine for a compiled HDDL model: the interpreter evaluator plus %STATE-KEY, a Lisp
// function that returns a 60-bit fingerprint of the current state's fluent atoms (the atoms
// of predicates that some action changes; types, static atoms and the compiler's own %
// marks are left out). Cycle avoidance (compile.hpp) records it with a task instance to
// recognise the same instance recurring under the same state. The fingerprint is a sum of
// per-atom hashes, so it does not depend on the order the engine keeps atoms in.
// It also holds the failure memo's table: (%VISIT args...) records the arguments' hash and
// answers whether it was new, (%LEFT args...) erases it, (%PROGRESS) is the path's progress
// (StateView::progress); the table is outside the search's trails, so backtracking keeps it.
#include <memory>

#include "lisp/interpreter.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/hddl/compile.hpp"

namespace sc::shop::hddl {

// `model` and `interpreter` must outlive the evaluator; a Planner built on it plans `model`.
std::unique_ptr<Evaluator> make_evaluator(lisp::Interpreter& interpreter, const Compiled& model);

}  // namespace sc::shop::hddl
