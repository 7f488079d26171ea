#pragma once
// Interned names of a CHIMP domain and its problems. Predicates, task names, constants,
// resource names, element labels and types all live in one table, so a SymbolId compares
// and hashes as an integer. The table only grows: ids stay valid for the whole run.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sc::chimp {

using SymbolId = uint32_t;

class SymbolTable {
 public:
  // Returns the id of `name`, adding it on first use.
  SymbolId intern(std::string_view name);
  // The id of `name` if it was interned before.
  [[nodiscard]] std::optional<SymbolId> find(std::string_view name) const;
  [[nodiscard]] const std::string& name(SymbolId id) const { return names_.at(id); }
  [[nodiscard]] size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::map<std::string, SymbolId, std::less<>> ids_;
};

}  // namespace sc::chimp
