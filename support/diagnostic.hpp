#pragma once
// Errors that reach the user. An Error carries an optional source location; the CLI prints
// "file:line:col: error: message" and exits with code 2 (bad input).
#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc {

class Error : public std::runtime_error {
 public:
  explicit Error(std::string message, SourceLoc loc = {})
      : std::runtime_error(std::move(message)), loc_(loc) {}
  [[nodiscard]] SourceLoc where() const { return loc_; }
  // "file:line:col: error: message" using the global SourceManager.
  [[nodiscard]] std::string render() const;

 private:
  SourceLoc loc_;
};

// Warnings go to stderr immediately, in the same format, unless a WarningCollector is
// active on this thread.
void warn(SourceLoc loc, const std::string& message);

// While it lives, warn() on this thread records warnings here instead of printing them: the
// library API hands them to its caller. Collectors nest; the innermost one records.
class WarningCollector {
 public:
  struct Entry {
    SourceLoc loc;
    std::string message;
  };
  WarningCollector();
  ~WarningCollector();
  WarningCollector(const WarningCollector&) = delete;
  WarningCollector& operator=(const WarningCollector&) = delete;
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }

 private:
  friend void warn(SourceLoc loc, const std::string& message);
  WarningCollector* previous_;
  std::vector<Entry> entries_;
};

}  // namespace sc
