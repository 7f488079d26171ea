#pragma once
// Variable cells of every live binding frame, on one stack shared by the search and the
// prover (a frame is a schema's standardisation: fresh cells, no copied terms), with a
// trail for undo. A cell is unbound, bound to a Lisp value, or a reference to another cell.
// Task variables (a variable a reduction leaves unbound, named by a fresh symbol) are on the
// same trail, so backtracking past the reduction forgets the name.
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "lisp/value.hpp"

namespace sc::shop::engine {

using lisp::SymbolId;
using lisp::Value;

// Never a real Lisp value (an object pointer of 0); marks "unbound" in cells and tuples.
inline constexpr Value kUnbound = Value::from_bits(0);
inline bool is_unbound(Value v) { return v == kUnbound; }

// Backtracking truncation of an arena: erase-at-end inlines to a pointer move, where
// resize() is an out-of-line call that also handles growth.
template <class T>
inline void truncate(std::vector<T>& v, size_t n) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(n), v.end());
}

// lisp::equal with its common cases inline: the same bits, or an immediate (symbol, fixnum,
// single-float) against anything with other bits, which `equal` never finds equal.
inline bool same_datum(Value a, Value b) { return a == b || (a.is_object() && b.is_object() && lisp::equal(a, b)); }

class Bindings {
 public:
  struct Cell {
    Value value = kUnbound;
    uint32_t ref = ~0u;
    uint32_t term = ~0u;  // bound to a compound pattern (structure sharing): terms[term] in frame term_base
    uint32_t term_base = 0;
  };
  // Builds the datum of a structure binding (set by the prover's term helpers).
  std::function<Value(uint32_t term, uint32_t base)> materialize_structure;

  void clear() {
    cells_.clear();
    trail_.clear();
    task_vars_.clear();
    named_.clear();
  }
  uint32_t push_frame(uint32_t n) {
    auto base = static_cast<uint32_t>(cells_.size());
    cells_.resize(cells_.size() + n);
    return base;
  }
  void pop_to(uint32_t size) { truncate(cells_, size); }
  // Whether a cell below `frame` that the trail since `mark` bound refers into the frame (is
  // bound to a pattern of it); otherwise nothing outside the frame reads its cells.
  [[nodiscard]] bool refers_into(uint32_t frame, size_t mark) const {
    for (size_t i = mark; i < trail_.size(); ++i) {
      const uint32_t c = trail_[i];
      if (c < frame && cells_[c].term != ~0u && cells_[c].term_base >= frame) return true;
    }
    return false;
  }
  [[nodiscard]] uint32_t top() const { return static_cast<uint32_t>(cells_.size()); }

  [[nodiscard]] uint32_t deref(uint32_t c) const {
    while (cells_[c].ref != ~0u) c = cells_[c].ref;
    return c;
  }
  [[nodiscard]] Value value(uint32_t c) const {
    const Cell& cell = cells_[deref(c)];
    if (cell.term != ~0u) return materialize_structure(cell.term, cell.term_base);
    return cell.value;
  }
  [[nodiscard]] const Cell& cell(uint32_t c) const { return cells_[c]; }
  void bind_structure(uint32_t c, uint32_t term, uint32_t base) {
    cells_[c].term = term;
    cells_[c].term_base = base;
    trail_.push_back(c);
  }
  void bind(uint32_t c, Value v) {
    cells_[c].value = v;
    trail_.push_back(c);
  }
  // Makes the younger of two unbound cells refer to the older one.
  void alias(uint32_t a, uint32_t b) {
    if (a == b) return;
    if (a < b) std::swap(a, b);
    cells_[a].ref = b;
    trail_.push_back(a);
  }
  [[nodiscard]] size_t mark() const { return trail_.size(); }
  void undo_to(size_t mark) {
    while (trail_.size() > mark) {
      uint32_t c = trail_.back();
      trail_.pop_back();
      if (c < cells_.size()) {
        cells_[c] = Cell{};
      } else if (c == kNaming) {
        task_vars_.erase(named_.back());
        named_.pop_back();
      }
    }
  }

  // Task variables: symbols standing for a cell (a variable left unbound in a reduction).
  void name_cell(SymbolId symbol, uint32_t cell) {
    task_vars_[symbol] = cell;
    named_.push_back(symbol);
    trail_.push_back(kNaming);
  }
  [[nodiscard]] uint32_t cell_named(SymbolId symbol) const {
    auto it = task_vars_.find(symbol);
    return it == task_vars_.end() ? ~0u : it->second;
  }
  [[nodiscard]] bool has_task_vars() const { return !task_vars_.empty(); }

 private:
  std::vector<Cell> cells_;
  // A trail entry that is no cell: the newest task variable's naming (in named_).
  static constexpr uint32_t kNaming = ~0u;
  std::vector<uint32_t> trail_;
  std::unordered_map<SymbolId, uint32_t> task_vars_;
  std::vector<SymbolId> named_;  // task variables in naming order
};

}  // namespace sc::shop::engine
