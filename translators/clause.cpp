#include "translators/clause.hpp"

#include <algorithm>

namespace sc::translators {

void Clause::merge(const Clause& other) {
  size_t offset = pre.size();
  pre.insert(pre.end(), other.pre.begin(), other.pre.end());
  for (const auto& [v, i] : other.individual_pre) individual_pre.emplace(v, i + offset);
  for (const auto& [v, set] : other.values) {
    auto [it, added] = values.try_emplace(v, set);
    if (added) continue;
    std::set<std::string> both;
    std::set_intersection(it->second.begin(), it->second.end(), set.begin(), set.end(),
                          std::inserter(both, both.begin()));
    it->second = std::move(both);
  }
  for (const auto& [v, set] : other.not_values) not_values[v].insert(set.begin(), set.end());
  different.insert(different.end(), other.different.begin(), other.different.end());
  exclusions.insert(exclusions.end(), other.exclusions.begin(), other.exclusions.end());
  binding.insert(other.binding.begin(), other.binding.end());
  checks.insert(checks.end(), other.checks.begin(), other.checks.end());
}

Arg Clause::resolve(const std::string& variable) const {
  std::string name = variable;
  for (int guard = 0; guard < 64; ++guard) {
    auto it = binding.find(name);
    if (it == binding.end() || (it->second.variable && it->second.text == name)) return {true, name};
    if (!it->second.variable) return it->second;
    name = it->second.text;
  }
  return {true, name};
}

}  // namespace sc::translators
