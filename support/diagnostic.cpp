#include "support/diagnostic.hpp"

#include <cstdio>

namespace sc {

std::string Error::render() const {
  auto where = SourceManager::global().describe(loc_);
  if (where.empty()) return fmt::format("error: {}", what());
  return fmt::format("{}: error: {}", where, what());
}

namespace {
thread_local WarningCollector* active_collector = nullptr;
}  // namespace

WarningCollector::WarningCollector() : previous_(active_collector) { active_collector = this; }
WarningCollector::~WarningCollector() { active_collector = previous_; }

void warn(SourceLoc loc, const std::string& message) {
  if (active_collector != nullptr) {
    active_collector->entries_.push_back({loc, message});
    return;
  }
  auto where = SourceManager::global().describe(loc);
  if (where.empty())
    fmt::print(stderr, "warning: {}\n", message);
  else
    fmt::print(stderr, "{}: warning: {}\n", where, message);
}

}  // namespace sc
