// libFuzzer target: the CHIMP .ddl and .pdl readers (fuzz/inputs.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sc::fuzz::chimp_reader_input({reinterpret_cast<const char*>(data), size});
  return 0;
}
