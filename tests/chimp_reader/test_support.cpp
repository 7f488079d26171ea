#include "tests/chimp_reader/test_support.hpp"

#include <algorithm>

#include "chimp/model/load.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::chimp::testing {

std::filesystem::path shared_dir() {
  std::filesystem::path dir = SHOPCHIMP_SHARED_DIR;
  return std::filesystem::is_directory(dir / "oracle" / "chimp") ? dir : std::filesystem::path{};
}

Domain domain_from_text(const std::string& name, const std::string& text) {
  return load_domain_source(SourceManager::global().add(name, text));
}

Problem problem_from_text(const std::string& name, const std::string& text,
                          const Domain& domain) {
  return load_problem_source(SourceManager::global().add(name, text), domain);
}

std::string domain_error(const std::string& name, const std::string& text) {
  try {
    (void)domain_from_text(name, text);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

std::string problem_error(const std::string& name, const std::string& text,
                          const Domain& domain) {
  try {
    (void)problem_from_text(name, text, domain);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

std::vector<std::filesystem::path> files_below(const std::filesystem::path& dir,
                                               const std::string& extension) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == extension)
      found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

}  // namespace sc::chimp::testing
