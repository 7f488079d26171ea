#pragma once
// Stack room for the deeply recursive search and prover. The search runs on the caller's
// thread (starting a thread per plan() costs more than a whole small problem); the
// recursion points (a search node, an axiom expansion) ask `stack_room_low()` and, when the
// caller's stack has less than a red zone left, continue that subtree on a fresh thread with
// a big stack while the caller waits. The fresh stacks of one descent together hold at most
// 1 GiB; deeper than that is a LimitReached, as before.
//
// Under AddressSanitizer a stack is used only to 48 MiB and the descent goes on in a chain
// of 48 MiB stacks: when an exception is thrown more than 64 MiB below the top of a thread's
// stack, ASan leaves the unwound frames' poison in place (google/sanitizers#189) and reports
// a false stack-buffer-overflow at the next throw, which ended a search stopped by its
// limit with exit 1 instead of 3.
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
// LimitReached when the fresh stacks below the caller already hold the whole budget (the
// recursion is too deep).
void run_on_fresh_stack(const std::function<void()>& body);

}  // namespace sc::shop::engine
