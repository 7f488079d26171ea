#include "support/limits.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstring>

#include <unistd.h>

namespace sc {

LimitGuard::LimitGuard(SearchLimits limits)
    : limits_(limits), memory_default_(limits.memory_mb == 0), start_(std::chrono::steady_clock::now()) {
  if (memory_default_) limits_.memory_mb = default_memory_mb();
}

double LimitGuard::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LimitGuard::fail_nodes() const {
  throw LimitReached(fmt::format("node limit of {} reached", limits_.nodes));
}

void LimitGuard::fail_time() const { throw LimitReached(fmt::format("time limit of {} s reached", limits_.time_seconds)); }

void LimitGuard::check_clock_and_memory() const {
  if (limits_.time_seconds > 0 && elapsed_seconds() > limits_.time_seconds) fail_time();
  if (limits_.memory_mb != 0 && resident_megabytes() > limits_.memory_mb)
    throw LimitReached(fmt::format("memory limit of {} MB reached{}", limits_.memory_mb,
                                   memory_default_ ? " (the default: half the physical memory; see --memory-limit)" : ""));
}

void LimitGuard::poll() {
  const double now = elapsed_seconds();
  if (limits_.time_seconds > 0 && now > limits_.time_seconds) fail_time();
  if (now >= next_memory_poll_) {
    next_memory_poll_ = now + kMemoryPollSeconds;
    check_clock_and_memory();
  }
}

namespace {
uint64_t read_status_kib(const char* key) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return 0;
  char line[256];
  uint64_t kib = 0;
  size_t keylen = std::strlen(key);
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::strncmp(line, key, keylen) == 0) {
      kib = std::strtoull(line + keylen, nullptr, 10);
      break;
    }
  }
  std::fclose(f);
  return kib;
}
}  // namespace

uint64_t resident_megabytes() { return read_status_kib("VmRSS:") / 1024; }

uint64_t default_memory_mb() {
  static const uint64_t mb = [] {
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long page_size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page_size <= 0) return uint64_t{0};  // unknown: no default limit
    return static_cast<uint64_t>(pages) / 2 * static_cast<uint64_t>(page_size) >> 20;
  }();
  return mb;
}
uint64_t peak_resident_megabytes() { return read_status_kib("VmHWM:") / 1024; }

}  // namespace sc
