#pragma once
// Internal: helpers shared by the sequence, list and array builtins.
#include <span>
#include <vector>

#include "lisp/interpreter_state.hpp"

namespace sc::lisp {

// The element of an array at the given subscripts (row-major), with bounds checks.
Value& array_element(Value array, std::span<const Value> indices, SourceLoc loc);
// The elements of a list or vector ("The value X is not of type SEQUENCE" otherwise).
std::vector<Value> sequence_items(Value seq, SourceLoc loc);
// A sequence of the same kind as `like` (list or vector) holding `items`.
Value sequence_like(Value like, const std::vector<Value>& items);
// Checks a proper list.
void require_list(Value v, SourceLoc loc);
// Stable merge sort with a Lisp predicate, safe for inconsistent predicates.
void merge_sort(State& st, std::vector<Value>& items, Value pred, Value key, SourceLoc loc);

}  // namespace sc::lisp
