#include "api/boundary.hpp"

#include <fmt/format.h>

namespace shopchimp {

std::string Diagnostic::str() const {
  const char* kind = severity == Severity::Error ? "error" : "warning";
  if (file.empty()) return fmt::format("{}: {}", kind, message);
  if (line == 0) return fmt::format("{}: {}: {}", file, kind, message);
  return fmt::format("{}:{}:{}: {}: {}", file, line, column, kind, message);
}

Error::Error(Diagnostic diagnostic) : std::runtime_error(diagnostic.str()), diagnostic_(std::move(diagnostic)) {}

}  // namespace shopchimp

namespace sc::api {

shopchimp::Diagnostic to_diagnostic(SourceLoc loc, const std::string& message, shopchimp::Severity severity) {
  shopchimp::Diagnostic d;
  d.severity = severity;
  d.message = message;
  if (loc.file != 0) {
    d.file = SourceManager::global().file(loc.file).path;
    d.line = loc.line;
    d.column = loc.column;
  }
  return d;
}

void append_warnings(const WarningCollector& collected, std::vector<shopchimp::Diagnostic>& out) {
  for (const auto& w : collected.entries()) out.push_back(to_diagnostic(w.loc, w.message, shopchimp::Severity::Warning));
}

}  // namespace sc::api
