#pragma once
// Reads HDDL domain and problem files (IPC 2020 HDDL 1.0, total order). Errors are
// sc::Error at the offending token, phrased "expected X but found Y". The problem reader
// checks the problem against its domain (declared objects, types, predicates and tasks).
#include <string>
#include <string_view>

#include "parsers/hddl/syntax.hpp"

namespace sc::parsers::hddl {

// What a file holds, judged by its first s-expression.
enum class FileKind { Domain, Problem, NotHddl };
// `text` is the file's content; does not throw.
FileKind sniff(const std::string& text);

Domain read_domain(uint32_t file);
Problem read_problem(uint32_t file, const Domain& domain);

// Loads from disk (through SourceManager::global()).
Domain read_domain_file(const std::string& path);
Problem read_problem_file(const std::string& path, const Domain& domain);

// PDDL names are case-insensitive: the folded (lower-case) form identifies a name.
// Both without a temporary string: names are folded and compared at every reference.
std::string folded(std::string_view name);
bool same_name(std::string_view a, std::string_view b);

}  // namespace sc::parsers::hddl
