#pragma once
// What the library API reports besides plans: diagnostics with their place in the input
// (file:line:col), and the two exceptions a call ends with instead of a process exit.
// Any other exception (std::bad_alloc aside) is a bug in shopchimp.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "shopchimp/limits.hpp"

// The symbols of the shared library that form its interface; everything else is hidden.
#define SHOPCHIMP_API __attribute__((visibility("default")))

namespace shopchimp {

enum class Severity { Error, Warning };

struct SHOPCHIMP_API Diagnostic {
  Severity severity = Severity::Error;
  std::string file;  // as given by the caller; empty when the message concerns no file
  uint32_t line = 0;    // 1-based; 0 = unknown
  uint32_t column = 0;  // 1-based, in bytes; 0 = unknown
  std::string message;
  // "file:line:col: error: message", as the shopchimp program prints it.
  [[nodiscard]] std::string str() const;
};

// Bad input: a malformed file, an unknown problem, a plan that does not read, an option out
// of range. what() is the rendered diagnostic.
class SHOPCHIMP_API Error : public std::runtime_error {
 public:
  explicit Error(Diagnostic diagnostic);
  [[nodiscard]] const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

// A time, node or memory limit stopped a search (or the loading of a file). what() says which.
class SHOPCHIMP_API LimitReached : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shopchimp
