#include <string>

#include "chimp/model/load.hpp"
#include "fuzz/input_scope.hpp"
#include "fuzz/inputs.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

void chimp_reader_input(std::string_view text) {
  const InputScope scope;
  const size_t split = text.find("\n%%\n");
  try {
    auto& sources = SourceManager::global();
    const chimp::Domain domain = chimp::load_domain_source(sources.add("fuzz.ddl", std::string(text.substr(0, split))));
    if (split != std::string_view::npos) {
      (void)chimp::load_problem_source(sources.add("fuzz.pdl", std::string(text.substr(split + 4))), domain);
    }
  } catch (const Error&) {
  }
}

}  // namespace sc::fuzz
