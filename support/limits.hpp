#pragma once
// Resource limits shared by every search. A search calls `check()` at each node; when a
// limit is hit it throws LimitReached, which the CLI reports with exit code 3.
#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "shopchimp/limits.hpp"

namespace sc {

// Public (the library API's options hold it); memory 0 = default_memory_mb().
using SearchLimits = shopchimp::Limits;

// The memory limit of a search that names none: half the machine's physical memory, so that
// a search which keeps growing ends with exit code 3 before the kernel's OOM killer picks
// a process (perhaps another one).
uint64_t default_memory_mb();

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
  // For searches whose nodes are expensive (CHIMP: a node propagates whole networks): the
  // clock at every call (a vDSO read), the resident set at most every kMemoryPollSeconds.
  void poll();
  static constexpr double kMemoryPollSeconds = 0.005;
  [[nodiscard]] uint64_t nodes() const { return nodes_; }
  [[nodiscard]] double elapsed_seconds() const;

 private:
  [[noreturn]] void fail_nodes() const;
  [[noreturn]] void fail_time() const;
  SearchLimits limits_;
  bool memory_default_;  // the memory limit is default_memory_mb(), not asked for
  double next_memory_poll_ = 0;  // elapsed seconds at which poll() reads the resident set again
  uint64_t nodes_ = 0;
  std::chrono::steady_clock::time_point start_;
};

// Work inside one search node that can run long (an STN propagation, a meta-constraint's
// loop over fluents or candidates) ticks once per small unit of work; every kEvery-th tick
// runs the hook the search installed (LimitGuard::poll), which may throw LimitReached.
// Without a hook a tick costs an increment and a test.
class Ticker {
 public:
  static constexpr uint32_t kEvery = 256;
  void set_hook(std::function<void()> hook) { hook_ = std::move(hook); }
  void tick() {
    if ((++count_ & (kEvery - 1)) == 0 && hook_) hook_();
  }
  // For a unit of work that is itself long (thousands of ticks' worth): the hook now.
  void poll() {
    if (hook_) hook_();
  }

 private:
  std::function<void()> hook_;
  uint32_t count_ = 0;
};

// Resident set size of this process in MiB (Linux /proc; 0 if unknown).
uint64_t resident_megabytes();
// Peak resident set size (VmHWM) in MiB.
uint64_t peak_resident_megabytes();

}  // namespace sc
