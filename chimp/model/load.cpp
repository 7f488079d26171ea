#include "chimp/model/load.hpp"

#include "chimp/model/build_domain.hpp"
#include "chimp/model/build_problem.hpp"
#include "parsers/chimp/chimp_syntax.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {
void print(const std::vector<Warning>& warnings) {
  for (const auto& w : warnings) sc::warn(w.loc, w.message);
}
}  // namespace

Domain load_domain_source(uint32_t file) {
  Domain domain = build_domain(sc::parsers::chimp::parse_domain(file));
  print(domain.warnings);
  return domain;
}

Problem load_problem_source(uint32_t file, const Domain& domain) {
  Problem problem = build_problem(sc::parsers::chimp::parse_problem(file), domain);
  print(problem.warnings);
  return problem;
}

Domain load_domain(const std::string& path) {
  return load_domain_source(SourceManager::global().load(path));
}

Problem load_problem(const std::string& path, const Domain& domain) {
  return load_problem_source(SourceManager::global().load(path), domain);
}

}  // namespace sc::chimp
