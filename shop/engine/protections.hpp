#pragma once
// The protected conditions of the current search path: SHOP3's protections list, newest
// first, with a count per atom. Changes go on an undo trail, so that a search step rolls them
// back with the rest of its checkpoint instead of copying the list.
#include <cstdint>
#include <vector>

#include "lisp/value.hpp"

namespace sc::shop::engine {

class Protections {
 public:
  struct Entry {
    lisp::Value atom;
    int count;
  };
  [[nodiscard]] const std::vector<Entry>& entries() const { return list_; }
  // One more protection of `atom` (a new atom goes to the front).
  void add(lisp::Value atom);
  // One fewer; the entry goes when its count reaches zero. An atom not protected: nothing.
  void remove(lisp::Value atom);

  [[nodiscard]] size_t mark() const { return trail_.size(); }
  void undo_to(size_t mark);

 private:
  struct Change {
    enum Kind : uint8_t { Counted, Inserted, Erased } kind;
    uint32_t index;
    Entry old;
  };
  [[nodiscard]] size_t find(lisp::Value atom) const;
  std::vector<Entry> list_;
  std::vector<Change> trail_;
};

}  // namespace sc::shop::engine
