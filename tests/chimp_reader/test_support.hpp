#pragma once
// Helpers for the CHIMP reader tests: locating ../shared, registering text as a source file,
// and catching the rendered error of a failing load.
#include <filesystem>
#include <string>

#include "chimp/model/domain.hpp"
#include "chimp/model/problem.hpp"

namespace sc::chimp::testing {

// ../shared (the oracle / spec folder); empty if it is absent.
std::filesystem::path shared_dir();

// Registers `text` under `name` with the global SourceManager and loads it.
Domain domain_from_text(const std::string& name, const std::string& text);
Problem problem_from_text(const std::string& name, const std::string& text, const Domain& domain);

// The rendered "file:line:col: error: ..." of loading `text` as a domain (or problem for
// `domain`), or "" if it loads.
std::string domain_error(const std::string& name, const std::string& text);
std::string problem_error(const std::string& name, const std::string& text, const Domain& domain);

// Files below `dir` ending in `extension`, sorted.
std::vector<std::filesystem::path> files_below(const std::filesystem::path& dir,
                                               const std::string& extension);

// The symbol's text.
inline const std::string& text(const Domain& d, SymbolId id) { return d.symbols->name(id); }

}  // namespace sc::chimp::testing
