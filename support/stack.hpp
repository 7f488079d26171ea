#pragma once
// Room left on this thread's C++ stack. Walks that recurse into user data (printing a list,
// EQUAL / EQUALP, hashing a state atom) call check_stack_room() before each descent, so data
// nested deeper than the stack can hold is reported as an error instead of a SIGSEGV.
#include <cstdint>

#include "support/source.hpp"

namespace sc {

namespace stack_detail {
extern thread_local uintptr_t bottom;  // lowest usable address of this thread's stack; 0 = unknown yet
uintptr_t compute_bottom();
[[noreturn]] void fail(const char* what, SourceLoc loc);
}  // namespace stack_detail

// Bytes of stack left below the caller's frame.
inline uintptr_t stack_room() {
  auto here = reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
  uintptr_t bottom = stack_detail::bottom;
  if (bottom == 0) bottom = stack_detail::compute_bottom();
  return here > bottom ? here - bottom : 0;
}

// What one more level of a data walk plus throwing an error may need.
inline constexpr uintptr_t kStackReserve = uintptr_t{256} << 10;

// Throws sc::Error("<what>: data nested too deeply for the stack", loc) when less than
// kStackReserve bytes remain.
inline void check_stack_room(const char* what, SourceLoc loc = {}) {
  if (stack_room() < kStackReserve) stack_detail::fail(what, loc);
}

}  // namespace sc
