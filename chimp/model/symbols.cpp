#include "chimp/model/symbols.hpp"

#include <stdexcept>

namespace sc::chimp {

SymbolId SymbolTable::intern(std::string_view name) {
  const std::lock_guard lock(mutex_);
  if (auto it = ids_.find(name); it != ids_.end()) return it->second;
  auto id = static_cast<SymbolId>(names_.size());
  names_.emplace_back(name);
  ids_.emplace(std::string(name), id);
  return id;
}

std::optional<SymbolId> SymbolTable::find(std::string_view name) const {
  const std::lock_guard lock(mutex_);
  if (auto it = ids_.find(name); it != ids_.end()) return it->second;
  return std::nullopt;
}

const std::string& SymbolTable::name(SymbolId id) const {
  const std::lock_guard lock(mutex_);
  return names_.at(id);
}

size_t SymbolTable::size() const {
  const std::lock_guard lock(mutex_);
  return names_.size();
}

}  // namespace sc::chimp
