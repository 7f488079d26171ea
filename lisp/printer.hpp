#pragma once
// Printing Lisp values the way SBCL prints them: `princ` (FORMAT ~A) and `prin1` (~S),
// including SBCL's float syntax (shortest round-trip digits; positional for 1e-3 <= |x| < 1e7,
// otherwise an exponent; double-floats marked with `d`).
#include <cstddef>
#include <string>

#include "lisp/value.hpp"

namespace sc::lisp {

enum class PrintStyle { Princ, Prin1 };

std::string print(Value v, PrintStyle style = PrintStyle::Prin1);
void print_to(std::string& out, Value v, PrintStyle style);

// A value as a diagnostic shows it: prin1, cut to at most kBriefLength characters with the
// cut marked by "...", so that one huge datum cannot swamp a message. Every message that
// quotes a Lisp value uses this one length.
inline constexpr size_t kBriefLength = 100;
std::string brief(Value v);

// The number printers, exposed for tests and for cost output.
std::string format_single(float f);
std::string format_double(double d);

}  // namespace sc::lisp
