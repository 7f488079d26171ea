#pragma once
// Interned names of a CHIMP domain and its problems. Predicates, task names, constants,
// resource names, element labels and types all live in one table, so a SymbolId compares
// and hashes as an integer. The table only grows: ids stay valid for the whole run.
//
// A domain's table is shared by every problem loaded for it, and loading a problem interns
// its constants and labels, so a program that loads a problem on one thread while another
// thread plans on the same domain writes the table while it is read. Every member therefore
// takes the table's lock; names live in a deque, so the reference name() returns stays valid
// while other names are added.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace sc::chimp {

using SymbolId = uint32_t;

class SymbolTable {
 public:
  SymbolTable() = default;
  SymbolTable(const SymbolTable&) = delete;
  SymbolTable& operator=(const SymbolTable&) = delete;

  // Returns the id of `name`, adding it on first use.
  SymbolId intern(std::string_view name);
  // The id of `name` if it was interned before.
  [[nodiscard]] std::optional<SymbolId> find(std::string_view name) const;
  [[nodiscard]] const std::string& name(SymbolId id) const;
  [[nodiscard]] size_t size() const;

 private:
  mutable std::mutex mutex_;
  std::deque<std::string> names_;
  std::map<std::string, SymbolId, std::less<>> ids_;
};

}  // namespace sc::chimp
