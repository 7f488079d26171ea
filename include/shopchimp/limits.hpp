#pragma once
// Limits of one search (also the engines' own: support/limits.hpp).
#include <cstdint>

namespace shopchimp {

// 0 = none; for memory: half the machine's physical memory, so that a search which keeps
// growing stops before the kernel's OOM killer picks a process.
struct Limits {
  double time_seconds = 0;
  uint64_t nodes = 0;
  uint64_t memory_mb = 0;  // compared against the resident set of the process
};

}  // namespace shopchimp
