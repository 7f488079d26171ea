#pragma once
// Stack room for the deeply recursive search and prover. The search runs on the caller's
// thread (starting a thread per plan() costs more than a whole small problem); the
// recursion points (a search node, an axiom expansion) ask `stack_room_low()` and, when the
// caller's stack has less than a red zone left, continue that subtree on a fresh thread with
// a 1 GiB stack while the caller waits. Deeper than that is a LimitReached, as before.
#include <cstdint>
#include <functional>

namespace sc::shop::engine {

namespace stack_detail {
extern thread_local uintptr_t limit;  // lowest frame address with a red zone below; 0 = unknown
uintptr_t compute_limit();
}  // namespace stack_detail

inline bool stack_room_low() {
  auto here = reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
  uintptr_t limit = stack_detail::limit;
  if (limit == 0) limit = stack_detail::compute_limit();
  return here < limit;
}

// Runs `body` on a fresh big stack and waits; exceptions come back to the caller. Throws
// LimitReached when called from such a fresh stack already (the recursion is too deep).
void run_on_fresh_stack(const std::function<void()>& body);

}  // namespace sc::shop::engine
