#pragma once
// SHOP3's theorem prover over the compiled goals, reproducing the two answer orders of
// docs/shop3-semantics.md §4.2: with just1 the first solution in DFS order; without it the
// all-solutions list, which equals a traversal (candidates back to front, later axioms
// first, sub-query answers reversed) with duplicate answer tuples dropped keeping the
// first. Sub-queries (and, or, imply, setof, forall bounds) are materialised exactly as
// find-satisfiers returns them.
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "shop/engine/bindings.hpp"
#include "shop/engine/compiled.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"
#include "shop/engine/state.hpp"
#include "support/limits.hpp"

namespace sc::shop::engine {

// Answer tuples in find-satisfiers order, duplicates (by `equal`) merged keeping the first.
// Small sets (most preconditions have one or a few answers) are deduplicated by a linear
// scan; larger ones through an open-addressing index built when the set grows past that.
class AnswerSet {
 public:
  explicit AnswerSet(uint32_t width = 0) : width_(width) {}
  void reset(uint32_t width) {
    width_ = width;
    values_.clear();
    hashes_.clear();
    table_.clear();
    count_ = 0;
  }
  void add(const Value* tuple);
  [[nodiscard]] uint32_t size() const { return count_; }
  [[nodiscard]] uint32_t width() const { return width_; }
  // data(), not values_[...]: answers of a query without variables have width 0 (PDDL when).
  [[nodiscard]] const Value* operator[](uint32_t i) const { return values_.data() + size_t{i} * width_; }
  void reorder(const std::vector<uint32_t>& order);

 private:
  static constexpr uint32_t kLinear = 8;  // up to this many answers: no index
  [[nodiscard]] bool same_tuple(uint32_t i, const Value* tuple) const;
  void index_all();
  void index_one(uint32_t i);
  uint32_t width_;
  uint32_t count_ = 0;
  std::vector<Value> values_;
  std::vector<size_t> hashes_;   // per answer, once indexed
  std::vector<uint32_t> table_;  // answer + 1 per bucket (0: empty), power-of-two size
};

// AnswerSets reused in stack order, so that their buffers keep their capacity: a query
// leases one for as long as it needs its answers.
class AnswerPool {
 public:
  class Lease {
   public:
    explicit Lease(AnswerPool& pool) : pool_(pool), set_(pool.take()) {}
    ~Lease() { release(); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    AnswerSet& operator*() const { return *set_; }
    // Gives the set back early; it must be the newest lease still held (nothing leased
    // since is held), and the set is not read again. The search does so once a method's
    // last answer is applied, so that a recursion of single answers holds one set, not one
    // per level.
    void release() {
      if (set_ == nullptr) return;
      --pool_.top_;
      set_ = nullptr;
    }

   private:
    AnswerPool& pool_;
    AnswerSet* set_;
  };

 private:
  AnswerSet* take() {
    if (top_ == sets_.size()) sets_.push_back(std::make_unique<AnswerSet>());
    AnswerSet* s = sets_[top_++].get();
    s->reset(0);
    return s;
  }
  std::vector<std::unique_ptr<AnswerSet>> sets_;
  size_t top_ = 0;
};

// Term helpers shared with the search (heads, effects, tasks).
class Terms {
 public:
  // `terms`: the domain's terms continued by the search's (SearchArrays::terms); every Term
  // passed in must be one of them.
  Terms(const Overlay<Term>& terms, Bindings& b) : terms_(terms), b_(b) {
    b_.materialize_structure = [this](uint32_t term, uint32_t base) { return materialize(terms_[term], base); };
  }
  // Unifies a pattern in frame `base` with a datum (task variables in the datum unify as
  // variables). Records bindings on the trail; the caller undoes on failure.
  bool unify(const Term& t, uint32_t base, Value v);
  bool unify(const Term& a, uint32_t base_a, const Term& b, uint32_t base_b);
  // The datum a term denotes now; unbound variables become their symbols.
  Value materialize(const Term& t, uint32_t base) const;
  Value value_of(Value datum) const;  // resolves task variables in a datum
  [[nodiscard]] bool ground(const Term& t, uint32_t base) const;
  [[nodiscard]] const Term& term(uint32_t i) const { return terms_[i]; }

 private:
  bool unify_cell(uint32_t cell, Value v);
  [[nodiscard]] uint32_t term_index(const Term& t) const { return terms_.index_of(&t); }
  const Overlay<Term>& terms_;
  Bindings& b_;
};

class Prover {
 public:
  // Reads the domain's goals and axioms, and terms and forms from the search's `arrays`
  // (holds() appends its temporary terms there).
  Prover(const CompiledDomain& d, SearchArrays& arrays, WorldState& state, Bindings& b, Evaluator& ev)
      : d_(d), arrays_(arrays), state_(state), b_(b), ev_(ev), terms_(arrays.terms, b) {}

  // find-satisfiers of a schema precondition whose frame starts at `base`: answers are
  // whole frames of `nslots` values. just1 gives at most one (the DFS-first).
  void find_satisfiers(const Precondition& pre, uint32_t base, uint32_t nslots, bool just1, AnswerSet& out);
  // find-satisfiers of a goal sequence with answers over `slots` (relative to base).
  void find_all(uint32_t seq, uint32_t base, const std::vector<uint32_t>& slots, AnswerSet& out);
  // Does a ground atom hold (state, then axioms)? (protections)
  bool holds(Value atom);
  // Binds the cells of `slots` (relative to base) from a tuple (unbound entries left).
  void apply(const Value* tuple, uint32_t base, const uint32_t* slots, uint32_t n);
  void apply_frame(const Value* tuple, uint32_t base, uint32_t n);

  // For messages: the first goal of a precondition (inside a top-level `and`) at which the
  // conjunction of it and the goals before it has no solution; nullptr if there is none.
  const Goal* first_failing_goal(const Precondition& pre, uint32_t base);

  Value run_form(uint32_t handle, uint32_t base, SourceLoc loc);
  // The :sort-by step of find_satisfiers: orders `out` by the key and predicate.
  void sort_answers(const Precondition& pre, uint32_t base, uint32_t nslots, AnswerSet& out);
  Terms& terms() { return terms_; }
  AnswerPool& answer_pool() { return pool_; }
  [[nodiscard]] const Terms& terms() const { return terms_; }
  [[nodiscard]] uint64_t inferences() const { return inferences_; }
  void reset() { inferences_ = 0; }
  // The search's limits, checked every few thousand state atoms tried: one precondition can
  // join long lists without the search making a node.
  void set_guard(const LimitGuard* guard) { guard_ = guard; }
  // While set, every state lookup (pattern with its bound arguments) is appended to `reads`.
  void set_trace(std::vector<AtomPattern>* reads) { trace_ = reads; }

 private:
  struct Cont {
    const uint32_t* goals;
    uint32_t n;
    uint32_t base;
    const Cont* next;
    bool* cut;  // a cut marker: reached -> the axiom body committed
  };
  struct Scope {
    uint32_t base;
    const uint32_t* slots;  // nullptr: the whole frame
    uint32_t width;
    AnswerSet* answers;  // nullptr: only success matters
  };

  bool solve(const Cont* k, Scope& sc, bool just1);
  bool solve_atom(const Goal& g, uint32_t base, const Cont& rest, Scope& sc, bool just1);
  bool solve_axioms(const Goal& g, uint32_t base, const Cont& rest, Scope& sc, bool just1);
  bool continue_with(const AnswerSet& u, uint32_t base, const uint32_t* slots, const Cont& rest,
                     Scope& sc, bool just1);
  void emit(Scope& sc);
  void collect(uint32_t seq, uint32_t base, const uint32_t* slots, uint32_t width, AnswerSet& out, bool just1);

  const CompiledDomain& d_;
  SearchArrays& arrays_;
  WorldState& state_;
  Bindings& b_;
  Evaluator& ev_;
  Terms terms_;
  uint64_t inferences_ = 0;
  const LimitGuard* guard_ = nullptr;
  std::vector<AtomPattern>* trace_ = nullptr;
  void trace_lookup(SymbolId predicate, const Value* values, const bool* bound, uint32_t arity);
  uint32_t records_tried_ = 0;  // for the periodic limit check
  std::vector<Value> scratch_;
  std::vector<Value> tuple_;  // emit's answer tuple
  AnswerPool pool_;
};

}  // namespace sc::shop::engine
