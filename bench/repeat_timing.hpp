#pragma once
// The timing rule both SHOP benchmarks share with SHOP3's measurements (bench/shop against
// the recorded times, bench/shop3 against SHOP3 in the same run): after a first call, calls
// under 1 s are repeated, 1-20 s calls are run once more, longer ones count as they were.
// A repeat is a batch of consecutive calls taking about 2 ms, timed together, because a
// process-clock reading costs about a microsecond, the order of the smallest problems.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace sc::bench {

// CPU time of the whole process in ms (all threads, as SHOP3's clock).
inline double process_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

// Calls per batch for a call of `ms`: enough for about 2 ms.
inline int batch_size(double ms) {
  return static_cast<int>(std::clamp(std::ceil(2.0 / std::max(ms, 1e-4)), 1.0, 100000.0));
}

// The reported CPU ms per call. `batch(k)` runs k consecutive calls and returns the CPU ms
// per call; `first_ms` is the first call's time. Under 1 s: batches until they add up to
// `budget_ms` (at least 3, at most `max_batches`), the median batch; the batch size is
// re-aimed after the first batch, since the first call is the coldest.
template <class Batch>
double repeat_median_ms(double first_ms, double budget_ms, size_t max_batches, Batch&& batch) {
  if (first_ms >= 20000) return first_ms;
  if (first_ms >= 1000) return batch(1);
  std::vector<double> times;
  double spent = 0;
  int calls = batch_size(first_ms);
  while (times.size() < max_batches && (times.size() < 3 || spent < budget_ms)) {
    times.push_back(batch(calls));
    spent += times.back() * calls;
    if (times.size() == 1) calls = batch_size(times.back());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace sc::bench
