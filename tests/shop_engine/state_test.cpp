// The world state's Lisp view (query-current-state): SHOP3's list order, most recent first,
// through adds, deletes, undo and a new problem; one shared list per atom, as SHOP3's helpers
// get its state's own lists.
#include <gtest/gtest.h>

#include "lisp/printer.hpp"
#include "lisp/value.hpp"
#include "shop/engine/state.hpp"

namespace sc::shop::engine {
namespace {

using lisp::sym;

std::string printed(const std::vector<Value>& atoms) {
  std::string s;
  for (Value a : atoms) s += lisp::print(a) + " ";
  return s;
}

TEST(WorldStateView, ListsAtomsMostRecentFirstThroughChangesAndUndo) {
  WorldState state;
  const SymbolId at = lisp::intern("AT");
  const Value a[] = {sym("A")}, b[] = {sym("B")}, c[] = {sym("C")};
  state.insert(at, a, 1);
  state.insert(at, b, 1);
  EXPECT_EQ(printed(state.atoms_of(at)), "(AT B) (AT A) ");
  const size_t mark = state.mark();
  state.remove(at, b, 1);
  state.insert(at, c, 1);
  state.insert(at, b, 1);
  EXPECT_EQ(printed(state.atoms_of(at)), "(AT B) (AT C) (AT A) ");
  state.undo_to(mark);
  EXPECT_EQ(printed(state.atoms_of(at)), "(AT B) (AT A) ");
  state.clear();
  EXPECT_TRUE(state.atoms_of(at).empty());
  state.insert(at, c, 1);
  EXPECT_EQ(printed(state.atoms_of(at)), "(AT C) ");
}

TEST(WorldStateFingerprint, DependsOnTheAtomsOnlyAndLeavesInternalPredicatesOut) {
  WorldState state;
  const SymbolId at = lisp::intern("AT"), mark_pred = lisp::intern("%ON-PATH-GOTO");
  const Value a[] = {sym("A")}, b[] = {sym("B")};
  const uint64_t empty = state.fingerprint();
  state.insert(at, a, 1);
  const uint64_t just_a = state.fingerprint();
  EXPECT_NE(just_a, empty);
  state.insert(at, b, 1);
  const uint64_t a_and_b = state.fingerprint();
  EXPECT_NE(a_and_b, just_a);
  // A %name atom (a path mark) does not change it; undo restores it; the order of the
  // atoms does not matter (b then a is the same state as a then b).
  const size_t mark = state.mark();
  state.insert(mark_pred, a, 1);
  EXPECT_EQ(state.fingerprint(), a_and_b);
  state.remove(at, a, 1);
  EXPECT_NE(state.fingerprint(), a_and_b);
  state.undo_to(mark);
  EXPECT_EQ(state.fingerprint(), a_and_b);
  state.clear();
  EXPECT_EQ(state.fingerprint(), empty);
  state.insert(at, b, 1);
  state.insert(at, a, 1);
  EXPECT_EQ(state.fingerprint(), a_and_b);
  state.insert(at, a, 1);  // already present: no change
  EXPECT_EQ(state.fingerprint(), a_and_b);
}

TEST(WorldStateView, EachAtomIsOneListMadeOnce) {
  WorldState state;
  const SymbolId on = lisp::intern("ON");
  const Value xy[] = {sym("X"), sym("Y")};
  state.insert(on, xy, 2);
  const Value first = state.atoms_of(on).at(0);
  const size_t heap = lisp::Heap::global().bytes_allocated();
  state.remove(on, xy, 2);
  state.insert(on, xy, 2);
  EXPECT_EQ(state.atoms_of(on).at(0), first);  // eq: the same list
  EXPECT_EQ(lisp::Heap::global().bytes_allocated(), heap);
}

// An atom blocks the insertion of an EQUALP one (SHOP3's pushnew :test equalp): numbers
// that are = count as the same, beyond the fixnum range too.
TEST(WorldStateView, EqualpNumbersAreTheSameAtom) {
  WorldState state;
  const SymbolId at = lisp::intern("AT");
  const Value one[] = {Value::fixnum(1)}, one_float[] = {Value::single(1.0f)};
  const Value big[] = {lisp::make_integer(int64_t{1} << 62)};
  const Value big_double[] = {lisp::Heap::global().make_double(4611686018427387904.0)};
  const Value half[] = {Value::single(0.5f)}, half_ratio[] = {lisp::Heap::global().ratio(1, 2)};
  EXPECT_TRUE(state.insert(at, one, 1));
  EXPECT_FALSE(state.insert(at, one_float, 1));
  EXPECT_TRUE(state.insert(at, big, 1));
  EXPECT_FALSE(state.insert(at, big_double, 1));
  EXPECT_TRUE(state.insert(at, half, 1));
  EXPECT_FALSE(state.insert(at, half_ratio, 1));
  EXPECT_EQ(printed(state.atoms_of(at)), "(AT 0.5) (AT 4611686018427387904) (AT 1) ");
}

}  // namespace
}  // namespace sc::shop::engine
