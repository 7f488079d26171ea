#pragma once
// Symbolic ground CSP of CHIMP: variables over finite domains of interned symbols, with the
// constraints = and != (binary) and "in" / "not in" a value set (unary).
//
// Domains are bitsets over symbol ids 0 .. universe-1, all of one width, stored side by side
// in one word array. Propagation is the fixpoint of
//   x = y:   D(x), D(y) <- D(x) & D(y)          (arc consistency)
//   x != y:  if D(x) = {v}, remove v from D(y), and symmetrically
// driven by a queue of changed variables. Unary restrictions act on the domain directly and are
// not stored as constraints.
//
// As with Stn, the network is always consistent (no empty domain): an addition that would empty
// a domain is refused (returns false) and leaves the network exactly as it was. Each changed
// domain word is trailed, so rollback(checkpoint) costs what changed since the checkpoint.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "chimp/model/symbols.hpp"

namespace sc::chimp {

using VarId = uint32_t;

struct SymbolicStats {
  uint64_t constraints_added = 0;  // successful additions (binary and unary)
  uint64_t failures = 0;           // refused additions
  uint64_t revisions = 0;          // constraint revisions during propagation
  uint64_t word_updates = 0;       // trailed domain words
  uint64_t rollbacks = 0;
};

class SymbolicNetwork {
 public:
  struct Checkpoint {
    size_t trail = 0;
    size_t constraints = 0;
    size_t variables = 0;
  };

  // Symbols are ids below `universe` (e.g. SymbolTable::size() once all files are read).
  explicit SymbolicNetwork(size_t universe);

  [[nodiscard]] size_t universe() const { return universe_; }
  [[nodiscard]] size_t variable_count() const { return variables_; }

  // A variable whose domain is every symbol of the universe.
  VarId add_variable();
  // A variable with the given domain; returns nullopt (nothing added) if `values` is empty.
  std::optional<VarId> add_variable(std::span<const SymbolId> values);

  // Each returns false, leaving the network unchanged, if it would empty a domain.
  bool add_equal(VarId x, VarId y);
  bool add_different(VarId x, VarId y);
  bool restrict_to(VarId x, std::span<const SymbolId> values);  // x in values
  bool exclude(VarId x, std::span<const SymbolId> values);      // x not in values

  [[nodiscard]] bool contains(VarId x, SymbolId value) const;
  [[nodiscard]] size_t domain_size(VarId x) const;
  // The value of a variable whose domain is a singleton.
  [[nodiscard]] std::optional<SymbolId> value(VarId x) const;
  // The domain in increasing symbol order.
  [[nodiscard]] std::vector<SymbolId> values(VarId x) const;

  [[nodiscard]] Checkpoint checkpoint() const;
  void rollback(const Checkpoint& checkpoint);

  [[nodiscard]] const SymbolicStats& stats() const { return stats_; }

 private:
  enum class Kind : uint8_t { Equal, Different };
  struct Constraint {
    Kind kind;
    VarId x;
    VarId y;
  };
  struct Incidence {
    uint32_t constraint;
    VarId other;
  };
  struct TrailEntry {
    size_t word;
    uint64_t old_value;
  };
  using Word = uint64_t;

  [[nodiscard]] Word* words(VarId x) { return &domains_[size_t{x} * width_]; }
  [[nodiscard]] const Word* words(VarId x) const { return &domains_[size_t{x} * width_]; }
  void check_variable(VarId x) const;
  [[nodiscard]] std::vector<Word> mask_of(std::span<const SymbolId> values) const;
  // Replace D(x) by D(x) & mask (trailing changed words); false if it became empty.
  bool intersect(VarId x, const Word* mask);
  bool remove_value(VarId x, SymbolId value);
  [[nodiscard]] std::optional<SymbolId> single_value(VarId x) const;
  bool add_binary(Kind kind, VarId x, VarId y);
  bool revise(const Constraint& c);
  bool propagate();
  bool finish(bool ok, const Checkpoint& before);
  void add_incidence(uint32_t constraint);

  size_t universe_;
  size_t width_;  // words per domain
  size_t variables_ = 0;
  std::vector<Word> domains_;
  std::vector<Constraint> constraints_;
  std::vector<std::vector<Incidence>> incident_;
  std::vector<TrailEntry> trail_;
  std::vector<VarId> queue_;
  std::vector<uint8_t> queued_;
  SymbolicStats stats_;
};

}  // namespace sc::chimp
