#pragma once
// Random problems for domains of the SHOP3 oracle (../shared/oracle/shop3), for differential
// testing against the real SHOP3 on inputs that are not in ../shared. Everything is derived
// from the seed by our own splitmix64 stream, so a seed names one problem on every platform.
#include <cstdint>
#include <string>
#include <vector>

namespace sc::test {

struct GeneratedProblem {
  std::string name;  // the problem's symbol name, e.g. GEN-BLOCKS-17
  std::string text;  // a Lisp file defining it, to load after the domain file(s)
};

struct GeneratorDomain {
  std::string key;                        // blocks, logistic, depots, satellite-cleaned, ...
  std::vector<std::string> domain_files;  // relative to ../shared/oracle/shop3, loaded first
  GeneratedProblem (*generate)(uint64_t seed, const std::string& name);
  // Where a file the domain reads at load time lives, relative to $SHOP3_DIR (openstacks'
  // PDDL domain); empty when it needs none.
  std::string include_dir = {};
};

// The domains with generators, in a fixed order.
const std::vector<GeneratorDomain>& generator_domains();

// A seed for problem `index` of domain `key` under the base seed (stable across runs).
uint64_t problem_seed(uint64_t base, const std::string& key, uint64_t index);

}  // namespace sc::test
