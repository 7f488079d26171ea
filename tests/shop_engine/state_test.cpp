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

}  // namespace
}  // namespace sc::shop::engine
