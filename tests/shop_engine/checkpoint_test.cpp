// The pieces of the search checkpoint that are undone by a trail rather than by truncation:
// the protections list (newest first, counted) and the task-variable names of the bindings.
#include <gtest/gtest.h>

#include "lisp/value.hpp"
#include "shop/engine/bindings.hpp"
#include "shop/engine/protections.hpp"
#include "tests/shop_engine/test_support.hpp"

namespace sc::shop::testing {
namespace {

using engine::Bindings;
using engine::Protections;

Value atom(const char* name) { return lisp::list({lisp::sym("P"), lisp::sym(name)}); }

// "A:2 B:1" for the list front to back.
std::string listed(const Protections& p) {
  std::string s;
  for (const Protections::Entry& e : p.entries()) {
    if (!s.empty()) s += ' ';
    s += lisp::symbol_name(lisp::car(lisp::cdr(e.atom))) + ":" + std::to_string(e.count);
  }
  return s;
}

TEST(ProtectionsTrail, UndoRestoresOrderAndCounts) {
  Protections p;
  p.add(atom("A"));
  p.add(atom("B"));
  p.add(atom("A"));  // equal atom: counted, not listed twice
  EXPECT_EQ(listed(p), "B:1 A:2");
  const size_t mark = p.mark();
  p.remove(atom("A"));
  p.remove(atom("B"));  // count 1: the entry goes
  p.add(atom("C"));
  p.remove(atom("D"));  // not protected: nothing
  EXPECT_EQ(listed(p), "C:1 A:1");
  p.undo_to(mark);
  EXPECT_EQ(listed(p), "B:1 A:2");
  p.remove(atom("B"));  // a middle entry erased and brought back at its place
  p.add(atom("E"));
  p.undo_to(mark);
  EXPECT_EQ(listed(p), "B:1 A:2");
  p.undo_to(0);
  EXPECT_EQ(listed(p), "");
}

TEST(BindingsTrail, BacktrackingForgetsTaskVariables) {
  Bindings b;
  const uint32_t frame = b.push_frame(2);
  const SymbolId first = lisp::intern("?TASK-VAR-ONE");
  const SymbolId second = lisp::intern("?TASK-VAR-TWO");
  EXPECT_FALSE(b.has_task_vars());
  b.name_cell(first, frame);
  const size_t mark = b.mark();
  b.bind(frame, Value::fixnum(1));
  b.name_cell(second, frame + 1);
  EXPECT_EQ(b.cell_named(second), frame + 1);
  b.undo_to(mark);
  EXPECT_EQ(b.cell_named(second), ~0u);
  EXPECT_EQ(b.cell_named(first), frame);
  EXPECT_TRUE(engine::is_unbound(b.cell(frame).value));
  b.undo_to(0);
  EXPECT_FALSE(b.has_task_vars());
}

// A reduction that leaves ?pkg unbound names a task variable; the first branch fails after
// it, the second one must not see the first's name (both plans are found by backtracking).
TEST(BindingsTrail, TaskVariablesOfAFailedReductionDoNotLeak) {
  const char* text = R"(
(defdomain d (
  (:operator (!load ?p ?t) ((at ?p) (truck ?t)) ((at ?p)) ((in ?p ?t)))
  (:operator (!fail) ((never)) () ())
  (:method (deliver) ((truck ?t)) ((!load ?pkg ?t) (!fail)))
  (:method (deliver) ((truck ?t)) ((!load ?pkg ?t)))))
(defproblem p d ((at (box 1)) (truck t1)) ((deliver))))";
  EXPECT_EQ(plans(text), (std::vector<std::string>{"(!LOAD (BOX 1) T1)"}));
}

}  // namespace
}  // namespace sc::shop::testing
