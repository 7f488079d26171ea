#include "shop/engine/stack_room.hpp"

#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <exception>

#include "support/limits.hpp"

namespace sc::shop::engine {

namespace {

// What one search level may need below a check: Lisp calls (the interpreter's own budget is
// 2 MiB of C++ stack) plus the prover's recursion through a conjunction.
constexpr uintptr_t kRedZone = uintptr_t{3} << 20;
// All fresh stacks of one descent together.
constexpr size_t kFreshBudget = size_t{1} << 30;

#if defined(__SANITIZE_ADDRESS__)
#define SHOPCHIMP_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SHOPCHIMP_ASAN 1
#endif
#endif
#ifdef SHOPCHIMP_ASAN
// ASan unpoisons the stack at a throw only within 64 MiB of the thread's stack top (see the
// header): no thread's stack is used deeper than this.
constexpr size_t kFreshStack = size_t{48} << 20;
#else
constexpr size_t kFreshStack = kFreshBudget;
#endif

// How many fresh stacks lie below this thread's (0 on a thread the search did not start).
thread_local size_t t_fresh_depth = 0;

struct Job {
  const std::function<void()>* body;
  size_t depth;
  std::exception_ptr error;
};

void* run_job(void* p) {
  auto* job = static_cast<Job*>(p);
  t_fresh_depth = job->depth;
  try {
    (*job->body)();
  } catch (...) {
    job->error = std::current_exception();
  }
  return nullptr;
}

}  // namespace

namespace stack_detail {

thread_local uintptr_t limit = 0;

namespace {
// The main thread's stack grows down to its rlimit from near the top of the address space.
// pthread_getattr_np would find its bounds by reading /proc/self/maps, which costs more than
// a small problem; the frame of the first check, less a margin for the frames above it
// (main, the caller), is a close enough top.
bool main_thread_bounds(uintptr_t& bottom, size_t& size) {
  if (static_cast<pid_t>(syscall(SYS_gettid)) != getpid()) return false;
  rlimit lim{};
  if (getrlimit(RLIMIT_STACK, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return false;
  constexpr size_t kAbove = size_t{256} << 10;
  auto here = reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
  if (lim.rlim_cur <= kAbove || here < lim.rlim_cur) return false;
  size = std::min<size_t>(lim.rlim_cur - kAbove, kFreshStack);
  bottom = here - size;
  return true;
}
}  // namespace

uintptr_t compute_limit() {
  uintptr_t bottom = 0;
  size_t size = 0;
  if (!main_thread_bounds(bottom, size)) {
    pthread_attr_t attr;
    void* low = nullptr;
    if (pthread_getattr_np(pthread_self(), &attr) == 0) {
      pthread_attr_getstack(&attr, &low, &size);
      pthread_attr_destroy(&attr);
    }
    bottom = reinterpret_cast<uintptr_t>(low);
    // Only the top kFreshStack bytes (all of a fresh stack, whose guard page is below).
    if (size > kFreshStack) {
      bottom += size - kFreshStack;
      size = kFreshStack;
    }
  }
  // Unknown bounds or a stack smaller than the red zone: every check asks for a fresh stack.
  limit = size > kRedZone ? bottom + kRedZone : ~uintptr_t{0};
  return limit;
}

}  // namespace stack_detail

void run_on_fresh_stack(const std::function<void()>& body) {
  if ((t_fresh_depth + 1) * kFreshStack > kFreshBudget) throw LimitReached("search recursion too deep for the stack");
  Job job{&body, t_fresh_depth + 1, nullptr};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kFreshStack);
  pthread_t thread;
  int failed = pthread_create(&thread, &attr, run_job, &job);
  pthread_attr_destroy(&attr);
  if (failed != 0) throw LimitReached("search recursion too deep for the stack (no thread for a bigger one)");
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

}  // namespace sc::shop::engine
