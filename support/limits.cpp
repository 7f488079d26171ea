#include "support/limits.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <cstring>

namespace sc {

LimitGuard::LimitGuard(SearchLimits limits)
    : limits_(limits), start_(std::chrono::steady_clock::now()) {}

double LimitGuard::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LimitGuard::fail_nodes() const {
  throw LimitReached(fmt::format("node limit of {} reached", limits_.nodes));
}

void LimitGuard::check_clock_and_memory() const {
  if (limits_.time_seconds > 0 && elapsed_seconds() > limits_.time_seconds)
    throw LimitReached(fmt::format("time limit of {} s reached", limits_.time_seconds));
  if (limits_.memory_mb != 0 && resident_megabytes() > limits_.memory_mb)
    throw LimitReached(fmt::format("memory limit of {} MB reached", limits_.memory_mb));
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
uint64_t peak_resident_megabytes() { return read_status_kib("VmHWM:") / 1024; }

}  // namespace sc
