#pragma once
// The world state, reproducing SHOP3's :mixed state ORDER exactly: per predicate a list of
// ground atoms with insertion at the FRONT, deletion keeping the order of the rest, undo of
// a delete re-inserting at the front, and equalp-dedup on insert (SHOP3-SEMANTICS §3.1).
// Atoms are interned records; every record sits on intrusive doubly linked chains (one per
// predicate, one per (predicate, argument position, value)) so that candidates for a goal
// are enumerated front-to-back (DFS) or back-to-front (ALL) in list order from the
// shortest chain. Changes go to an undo trail, never a state copy.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lisp/value.hpp"

namespace sc::shop::engine {

using lisp::SymbolId;
using lisp::Value;

constexpr uint32_t kNone = ~0u;

struct Chain {
  uint32_t head = kNone;  // front of the list (most recently inserted)
  uint32_t tail = kNone;
  uint32_t size = 0;
  uint32_t slot = 0;  // link slot of this chain in its records: 0 predicate, 1 + i argument i
};

struct AtomRecord {
  SymbolId predicate;
  uint32_t args_begin;  // into WorldState::args_
  uint32_t arity;
  bool present = false;
  // links[0] on the predicate chain, links[1 + i] on argument i's chain
  uint32_t links_begin;  // into WorldState::links_ (pairs prev/next)
  uint32_t chains_begin;  // into WorldState::chain_of_ (chain index per link)
};

class WorldState {
 public:
  // Inserts at the front unless an equalp atom is present. Returns true if changed.
  bool insert(SymbolId predicate, const Value* args, uint32_t arity);
  // Removes an equal atom if present. Returns true if changed.
  bool remove(SymbolId predicate, const Value* args, uint32_t arity);
  // Record index of an equal atom that is present, or kNone.
  [[nodiscard]] uint32_t find_present(SymbolId predicate, const Value* args, uint32_t arity) const;

  // The chain to enumerate for a goal: the predicate chain, or the shortest chain of a
  // bound argument (given as value per position; `bound[i]` false for free positions).
  [[nodiscard]] const Chain* best_chain(SymbolId predicate, uint32_t arity, const Value* values,
                                        const bool* bound) const;
  [[nodiscard]] const Chain* predicate_chain(SymbolId predicate) const;
  // Walking a chain: link slot of the chain inside each record.
  [[nodiscard]] uint32_t next_in(const Chain* chain, uint32_t record) const {
    return links_[records_[record].links_begin + 2 * chain->slot + 1];
  }
  [[nodiscard]] uint32_t prev_in(const Chain* chain, uint32_t record) const {
    return links_[records_[record].links_begin + 2 * chain->slot];
  }

  [[nodiscard]] const AtomRecord& record(uint32_t r) const { return records_[r]; }
  [[nodiscard]] const Value* args(uint32_t r) const { return &args_[records_[r].args_begin]; }

  // Undo trail.
  [[nodiscard]] size_t mark() const { return trail_.size(); }
  void undo_to(size_t mark);

  // Every present atom of a predicate in list order (front first), as Lisp lists.
  [[nodiscard]] std::vector<Value> atoms_of(SymbolId predicate) const;
  [[nodiscard]] std::vector<SymbolId> predicates() const;

 private:
  struct Key {
    SymbolId predicate;
    const Value* args;
    uint32_t arity;
  };
  struct ChainKey {
    SymbolId predicate;
    uint32_t position;
    Value value;
  };
  struct ChainKeyHash {
    size_t operator()(const ChainKey& k) const;
  };
  struct ChainKeyEq {
    bool operator()(const ChainKey& a, const ChainKey& b) const;
  };

  uint32_t intern_record(SymbolId predicate, const Value* args, uint32_t arity);
  uint32_t find_record(SymbolId predicate, const Value* args, uint32_t arity) const;
  uint32_t chain_index(SymbolId predicate, uint32_t position, Value value);
  void link_front(uint32_t r);
  void unlink(uint32_t r);

  std::vector<AtomRecord> records_;
  std::vector<Value> args_;
  std::vector<uint32_t> links_;     // prev,next per link
  std::vector<uint32_t> chain_of_;  // chain index per link
  std::vector<Chain> chains_;
  std::unordered_multimap<size_t, uint32_t> by_equal_;   // hash_equal of atom -> record
  std::unordered_multimap<size_t, uint32_t> by_equalp_;  // hash_equalp of atom -> record
  std::unordered_map<SymbolId, uint32_t> predicate_chain_;
  std::unordered_map<ChainKey, uint32_t, ChainKeyHash, ChainKeyEq> arg_chain_;
  struct Change {
    uint32_t record;
    bool added;
  };
  std::vector<Change> trail_;
};

}  // namespace sc::shop::engine
