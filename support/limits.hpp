#pragma once
// Resource limits shared by every search. A search calls `check()` at each node; when a
// limit is hit it throws LimitReached, which the CLI reports with exit code 3.
#include <chrono>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace sc {

struct SearchLimits {
  double time_seconds = 0;   // 0 = unlimited
  uint64_t nodes = 0;        // 0 = unlimited
  uint64_t memory_mb = 0;    // 0 = unlimited; compared against the process's resident set
};

class LimitReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Cheap per-node check: the clock and the resident set are read only every 1024 nodes.
// Work between nodes that can run long (a precondition's join, a Lisp helper's loop) calls
// check_clock_and_memory() itself from time to time.
class LimitGuard {
 public:
  explicit LimitGuard(SearchLimits limits);
  void check() {
    ++nodes_;
    if (limits_.nodes != 0 && nodes_ > limits_.nodes) fail_nodes();
    if ((nodes_ & 1023u) == 0) check_clock_and_memory();
  }
  // Throws LimitReached when the time or memory limit is exceeded.
  void check_clock_and_memory() const;
  [[nodiscard]] uint64_t nodes() const { return nodes_; }
  [[nodiscard]] double elapsed_seconds() const;

 private:
  [[noreturn]] void fail_nodes() const;
  SearchLimits limits_;
  uint64_t nodes_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Resident set size of this process in MiB (Linux /proc; 0 if unknown).
uint64_t resident_megabytes();
// Peak resident set size (VmHWM) in MiB.
uint64_t peak_resident_megabytes();

}  // namespace sc
