// A libFuzzer target: one entry of fuzz/inputs.hpp, named by SHOPCHIMP_FUZZ_ENTRY when
// compiling (fuzz/CMakeLists.txt builds this file once per target).
#include <cstddef>
#include <cstdint>

#include "fuzz/inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sc::fuzz::SHOPCHIMP_FUZZ_ENTRY({reinterpret_cast<const char*>(data), size});
  return 0;
}
