#include "chimp/model/problem.hpp"

namespace sc::chimp {

bool Problem::is_argument_symbol(SymbolId id) const {
  return id < is_argument_.size() && is_argument_[id];
}

const std::vector<SymbolId>& Problem::instances_of(SymbolId type) const {
  static const std::vector<SymbolId> kNone;
  auto it = instances.find(type);
  return it == instances.end() ? kNone : it->second;
}

std::vector<uint32_t> Problem::constraints_on(ProblemRef ref) const {
  std::vector<uint32_t> found;
  for (size_t i = 0; i < constraints.size(); ++i)
    if (constraints[i].from == ref || constraints[i].to == ref)
      found.push_back(static_cast<uint32_t>(i));
  return found;
}

void Problem::index() {
  is_argument_.assign(symbols->size(), false);
  for (SymbolId id : argument_symbols) is_argument_[id] = true;
}

}  // namespace sc::chimp
