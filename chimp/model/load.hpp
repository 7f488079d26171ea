#pragma once
// Entry points: read a .ddl / .pdl file through SourceManager::global(), parse it and build
// the model. Errors are thrown as sc::Error with the location of the offending datum;
// warnings are kept in Domain::warnings / Problem::warnings and printed with sc::warn.
#include <string>
#include <string_view>

#include "chimp/model/domain.hpp"
#include "chimp/model/problem.hpp"

namespace sc::chimp {

[[nodiscard]] Domain load_domain(const std::string& path);
// The problem keeps a pointer to `domain`: the domain must outlive it.
[[nodiscard]] Problem load_problem(const std::string& path, const Domain& domain);

// The same for text already registered with SourceManager::global() (tests, generated input).
[[nodiscard]] Domain load_domain_source(uint32_t file);
[[nodiscard]] Problem load_problem_source(uint32_t file, const Domain& domain);

}  // namespace sc::chimp
