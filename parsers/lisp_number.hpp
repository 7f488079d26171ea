#pragma once
// Classifies a Lisp token as a number (Common Lisp potential-number syntax, radix 10).
#include <optional>
#include <string_view>

#include "lisp/value.hpp"

namespace sc::parsers {

// Returns the number a token denotes, or nullopt if the token is a symbol.
// Throws sc::Error (without location) for numbers outside the supported range.
std::optional<lisp::Value> parse_lisp_number(std::string_view token);

}  // namespace sc::parsers
