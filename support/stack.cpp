#include "support/stack.hpp"

#include <fmt/format.h>
#include <pthread.h>

#include "support/diagnostic.hpp"

namespace sc::stack_detail {

thread_local uintptr_t bottom = 0;

// pthread_getattr_np knows every thread's stack; for the main thread it reads
// /proc/self/maps, once per thread, so the cost is paid once per process.
uintptr_t compute_bottom() {
  pthread_attr_t attr;
  void* low = nullptr;
  size_t size = 0;
  if (pthread_getattr_np(pthread_self(), &attr) == 0) {
    pthread_attr_getstack(&attr, &low, &size);
    pthread_attr_destroy(&attr);
  }
  // Unknown bounds (not seen on Linux): no check rather than failing every walk.
  bottom = low != nullptr ? reinterpret_cast<uintptr_t>(low) : 1;
  return bottom;
}

void fail(const char* what, SourceLoc loc) {
  throw Error(fmt::format("{}: data nested too deeply for the stack", what), loc);
}

}  // namespace sc::stack_detail
