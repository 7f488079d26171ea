#pragma once
// A seeded random source whose sequence is fixed by this file alone (SplitMix64 and
// rejection sampling), so a generated problem has the same bytes on every platform and
// standard library; std::uniform_int_distribution does not promise that.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sc::generators {

class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : state_(seed) {}

  uint64_t next();
  // Uniform in [0, bound); bound > 0.
  uint64_t below(uint64_t bound);

  template <typename T>
  const T& pick(const std::vector<T>& items) {
    return items[below(items.size())];
  }

  // Fisher-Yates with this source.
  template <typename T>
  void shuffle(std::vector<T>& items) {
    for (std::size_t i = items.size(); i > 1; --i) std::swap(items[i - 1], items[below(i)]);
  }

 private:
  uint64_t state_;
};

}  // namespace sc::generators
