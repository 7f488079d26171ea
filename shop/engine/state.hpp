#pragma once
// The world state, reproducing SHOP3's :mixed state ORDER exactly: per predicate a list of
// ground atoms with insertion at the FRONT, deletion keeping the order of the rest, undo of
// a delete re-inserting at the front, and equalp-dedup on insert (docs/shop3-semantics.md §5).
// Atoms are interned records; every record sits on intrusive doubly linked chains (one per
// predicate, one per (predicate, argument position, value)) so that candidates for a goal
// are enumerated front-to-back (DFS) or back-to-front (ALL) in list order from the
// shortest chain. Changes go to an undo trail, never a state copy. Records and chains are
// found through open-addressing tables of their hashes (insert-only; clear() empties the
// state but keeps the interned atoms and chains for the next problem).
#include <algorithm>
#include <bit>
#include <cstdint>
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
  // Its key: the predicate, and for an argument chain the position and the value there.
  SymbolId predicate = 0;
  uint32_t position = kNone;  // kNone: the predicate chain
  Value value;
  size_t hash = 0;
};

struct AtomRecord {
  SymbolId predicate;
  uint32_t args_begin;  // into WorldState::args_
  uint32_t arity;
  bool present = false;
  // links[0] on the predicate chain, links[1 + i] on argument i's chain
  uint32_t links_begin;  // into WorldState::links_ (pairs prev/next)
  uint32_t chains_begin;  // into WorldState::chain_of_ (chain index per link)
  size_t hash;            // hash_equalp of the atom (equal atoms are equalp: one table serves both tests)
  // The atom as a Lisp list for query-current-state, made on the first query and kept with
  // the record (records outlive backtracking and plans). Helpers share it as they share
  // SHOP3's state lists.
  mutable Value datum = lisp::NIL;
  uint64_t fingerprint_part = 0;  // its share of WorldState::fingerprint() (0: not counted)
  uint64_t share = 0;             // its share of WorldState::full_fingerprint()
};

// Open addressing over ids whose hashes the owner keeps: each bucket holds id + 1 (0 empty).
class IdTable {
 public:
  void clear() {
    std::fill(buckets_.begin(), buckets_.end(), 0u);
    count_ = 0;
  }
  // Calls visit(id) for each id stored under hash h (and others colliding with it) until it
  // returns true; returns that id or kNone.
  template <class Visit>
  [[nodiscard]] uint32_t find(size_t h, Visit&& visit) const {
    if (buckets_.empty()) return kNone;
    const size_t mask = buckets_.size() - 1;
    for (size_t b = bucket(h); buckets_[b] != 0; b = (b + 1) & mask) {
      if (visit(buckets_[b] - 1)) return buckets_[b] - 1;
    }
    return kNone;
  }
  template <class HashOf>
  void add(uint32_t id, size_t h, HashOf&& hash_of) {
    if ((size_t{count_} + 1) * 2 > buckets_.size()) grow(hash_of);
    place(id, h);
    ++count_;
  }

 private:
  // Fibonacci hashing: the top bits of h * 2^64/phi, so that hashes that differ only in
  // their high bits (symbol ids are small shifted integers) still spread.
  [[nodiscard]] size_t bucket(size_t h) const { return static_cast<size_t>((h * 0x9e3779b97f4a7c15ULL) >> shift_); }
  void place(uint32_t id, size_t h) {
    const size_t mask = buckets_.size() - 1;
    size_t b = bucket(h);
    while (buckets_[b] != 0) b = (b + 1) & mask;
    buckets_[b] = id + 1;
  }
  template <class HashOf>
  void grow(HashOf&& hash_of) {
    std::vector<uint32_t> old = std::move(buckets_);
    buckets_.assign(std::max<size_t>(64, old.size() * 2), 0u);
    shift_ = 64 - static_cast<unsigned>(std::countr_zero(buckets_.size()));
    for (uint32_t e : old) {
      if (e != 0) place(e - 1, hash_of(e - 1));
    }
  }
  std::vector<uint32_t> buckets_;  // power-of-two size
  unsigned shift_ = 64;
  uint32_t count_ = 0;
};

class WorldState {
 public:
  // The empty state. The atom and chain tables are kept for the next problem.
  void clear();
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
  // data(), not args_[...]: arity-0 atoms may leave args_ empty.
  [[nodiscard]] const Value* args(uint32_t r) const { return args_.data() + records_[r].args_begin; }

  // A hash of the present atoms, kept up to date as atoms come and go (so reading it costs
  // nothing): the sum of a mix of each atom's hash. Atoms of internal predicates (%name:
  // the HDDL front end's types and path marks) are not counted, so marking a task instance
  // on the path leaves it unchanged. Equal states have equal fingerprints.
  [[nodiscard]] uint64_t fingerprint() const { return fingerprint_; }
  // The same over every atom, internal ones included (the verifier's memo of failed
  // situations, where a path mark can decide what applies).
  [[nodiscard]] uint64_t full_fingerprint() const { return full_fingerprint_; }

  // Undo trail.
  [[nodiscard]] size_t mark() const { return trail_.size(); }
  void undo_to(size_t mark);

  // Every present atom of a predicate in list order (front first), as Lisp lists.
  [[nodiscard]] std::vector<Value> atoms_of(SymbolId predicate) const;
  [[nodiscard]] std::vector<SymbolId> predicates() const;

 private:
  uint32_t find_record(SymbolId predicate, const Value* args, uint32_t arity, size_t hash) const;
  uint32_t find_chain(SymbolId predicate, uint32_t position, Value value, size_t hash) const;
  uint32_t chain_index(SymbolId predicate, uint32_t position, Value value);
  void link_front(uint32_t r);
  void unlink(uint32_t r);

  std::vector<AtomRecord> records_;
  std::vector<Value> args_;
  std::vector<uint32_t> links_;     // prev,next per link
  std::vector<uint32_t> chain_of_;  // chain index per link
  std::vector<Chain> chains_;
  IdTable record_table_;  // records by AtomRecord::hash
  IdTable chain_table_;   // chains by Chain::hash
  struct Change {
    uint32_t record;
    bool added;
  };
  std::vector<Change> trail_;
  uint64_t fingerprint_ = 0;
  uint64_t full_fingerprint_ = 0;
};

}  // namespace sc::shop::engine
