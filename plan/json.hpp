#pragma once
// The few JSON primitives the writers need (no JSON library is a project dependency).
#include <string>
#include <string_view>
#include <vector>

namespace sc::plan {

// A JSON string literal with quotes. Escapes '"', '\\' and control characters; passes valid
// UTF-8 through and replaces each byte of an invalid UTF-8 sequence by U+FFFD, so the
// output is always valid JSON.
std::string json_quote(std::string_view text);
// ["a", "b"] on one line.
std::string json_string_array(const std::vector<std::string>& items);

}  // namespace sc::plan
