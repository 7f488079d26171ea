#pragma once
// Errors that reach the user. An Error carries an optional source location; the CLI prints
// "file:line:col: error: message" and exits with code 2 (bad input).
#include <fmt/format.h>

#include <stdexcept>
#include <string>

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

// Warnings go to stderr immediately, in the same format.
void warn(SourceLoc loc, const std::string& message);

}  // namespace sc
