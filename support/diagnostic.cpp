#include "support/diagnostic.hpp"

#include <cstdio>

namespace sc {

std::string Error::render() const {
  auto where = SourceManager::global().describe(loc_);
  if (where.empty()) return fmt::format("error: {}", what());
  return fmt::format("{}: error: {}", where, what());
}

void warn(SourceLoc loc, const std::string& message) {
  auto where = SourceManager::global().describe(loc);
  if (where.empty())
    fmt::print(stderr, "warning: {}\n", message);
  else
    fmt::print(stderr, "{}: warning: {}\n", where, message);
}

}  // namespace sc
