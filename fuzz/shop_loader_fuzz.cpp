// libFuzzer target: the Lisp reader, the SHOP loader and a short search (fuzz/inputs.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz/inputs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sc::fuzz::shop_loader_input({reinterpret_cast<const char*>(data), size});
  return 0;
}
