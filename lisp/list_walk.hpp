#pragma once
// Walking lists that user code may have made circular ((setf (cdr x) x)): the walks that
// could otherwise run for ever (LENGTH, printing, EQUAL, hashing, COPY-TREE) check with
// CdrCycleCheck and report sc::Error instead.
#include <cstdint>

#include "lisp/value.hpp"

namespace sc::lisp {

// Brent's cycle detection for a walk down the cdrs: call seen(cell) at every cell; it turns
// true once the walk is back at a cell it visited, i.e. the list is circular. Costs one
// comparison per cell and stores one cell.
class CdrCycleCheck {
 public:
  bool seen(Value cell) {
    if (cell == mark_) return true;
    if (++steps_ == span_) {
      mark_ = cell;
      span_ *= 2;
      steps_ = 0;
    }
    return false;
  }

 private:
  Value mark_ = NIL;  // never a cons, so nothing is seen before the first mark
  uint64_t steps_ = 0;
  uint64_t span_ = 2;
};

// Throws sc::Error("<what>: the list is circular", loc).
[[noreturn]] void circular_list_error(const char* what, SourceLoc loc = {});

// LENGTH of a list, an error at `loc` when it is circular.
size_t list_length(Value list, SourceLoc loc);

}  // namespace sc::lisp
