// libFuzzer target: the CHIMP .ddl reader and model builder; the input's second half, after
// a line "%%", is read as a .pdl problem of that domain. Anything but an sc::Error escaping
// is a finding; so is a crash or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>

#include "chimp/model/load.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const size_t split = text.find("\n%%\n");
  try {
    auto& sources = sc::SourceManager::global();
    const sc::chimp::Domain domain = sc::chimp::load_domain_source(sources.add("fuzz.ddl", text.substr(0, split)));
    if (split != std::string::npos) (void)sc::chimp::load_problem_source(sources.add("fuzz.pdl", text.substr(split + 4)), domain);
  } catch (const sc::Error&) {
  }
  return 0;
}
