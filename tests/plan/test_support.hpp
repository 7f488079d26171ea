#pragma once
// Helpers for the plan tests: registered in-memory sources, small independent checkers of
// JSON and XML syntax (so the writers are not checked by their own code), file reading.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan::test {

uint32_t add_source(const std::string& name, const std::string& text);
// Empty when `text` is one syntactically valid JSON value, else what is wrong and where.
std::string json_syntax_error(std::string_view text);
// Empty when `text` is well-formed XML as far as tags go: every start tag closed in order,
// attributes quoted, no raw '<' or unescaped '&' in text. Else what is wrong.
std::string xml_syntax_error(std::string_view text);
// Occurrences of `needle`.
size_t count(std::string_view haystack, std::string_view needle);
std::string read_file(const std::string& path);
bool exists(const std::string& path);
// Rows of a TSV with a header line, as column -> value maps.
std::vector<std::map<std::string, std::string>> read_tsv(const std::string& path);
std::string shared_dir();

// Action with a name, arguments and resources.
Action make_action(std::string name, std::vector<std::string> args = {},
                   std::vector<std::string> resources = {});

}  // namespace sc::plan::test
