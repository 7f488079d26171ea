// What a fuzz input leaves behind: files registered in a SourceScope are forgotten when it
// ends (earlier ones stay), and Lisp data consed in an InputScope lives in its own heap.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "fuzz/fresh_interpreter.hpp"
#include "fuzz/input_scope.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "lisp/value.hpp"
#include "support/source.hpp"

namespace {

TEST(SourceScope, ForgetsTheFilesRegisteredInsideAndKeepsTheOthers) {
  sc::SourceManager sources;
  const uint32_t kept = sources.add("kept.lisp", "(a)\n(b)\n");
  uint32_t inside = 0;
  {
    const sc::SourceScope scope(sources);
    inside = sources.add("input-1", "x\ny\n");
    (void)sources.add("input-2", "z");
    EXPECT_EQ(sources.size(), kept + 3);
    EXPECT_EQ(sources.describe(sources.locate(inside, 2)), "input-1:2:1");
  }
  EXPECT_EQ(sources.size(), kept + 1);
  EXPECT_EQ(sources.file(kept).text, "(a)\n(b)\n");
  EXPECT_EQ(sources.describe(sources.locate(kept, 4)), "kept.lisp:2:1");
  // The next file gets the id the scope gave back, with its own text and lines.
  EXPECT_EQ(sources.add("input-3", "\n\nw"), inside);
  EXPECT_EQ(sources.describe(sources.locate(inside, 2)), "input-3:3:1");
}

TEST(SourceScope, NestedScopesEndInnermostFirst) {
  sc::SourceManager sources;
  {
    const sc::SourceScope outer(sources);
    (void)sources.add("outer", "o");
    {
      const sc::SourceScope inner(sources);
      (void)sources.add("inner", "i");
      EXPECT_EQ(sources.size(), 3U);
    }
    EXPECT_EQ(sources.size(), 2U);
    EXPECT_EQ(sources.file(1).path, "outer");
  }
  EXPECT_EQ(sources.size(), 1U);  // id 0, "no file", always stays
  EXPECT_EQ(sources.describe(sc::SourceLoc{1, 1, 1}), "");
}

TEST(InputScope, ConsesInAHeapOfItsOwnAndForgetsItsFiles) {
  using namespace sc::lisp;
  Heap& outside = Heap::global();
  const size_t outside_bytes = outside.bytes_allocated();
  const uint32_t files = sc::SourceManager::global().size();
  {
    const sc::fuzz::InputScope scope;
    EXPECT_NE(&Heap::global(), &outside);
    const Value cell = Heap::global().cons(sym("A"), NIL);
    EXPECT_EQ(car(cell), sym("A"));
    (void)sc::SourceManager::global().add("fuzz input", "(a)");
  }
  EXPECT_EQ(&Heap::global(), &outside);
  EXPECT_EQ(outside.bytes_allocated(), outside_bytes);
  EXPECT_EQ(sc::SourceManager::global().size(), files);
}

}  // namespace

namespace {

// Every fuzz input gets a fresh interpreter: the built-ins and constants of a new one, none
// of what an earlier input defined or set, and no data in the input's heap after it ends.
TEST(FreshInterpreter, HasTheBuiltInsAndNothingAnEarlierInputDefined) {
  using namespace sc::lisp;
  auto eval = [](Interpreter& in, const char* text) {
    return print(in.eval(sc::parsers::read_lisp_string("fresh.lisp", text).at(0).value));
  };
  {
    const sc::fuzz::InputScope scope;
    const std::unique_ptr<Interpreter> first = sc::fuzz::fresh_interpreter();
    EXPECT_EQ(eval(*first, "(defun fresh-test-f () 41)"), "FRESH-TEST-F");
    EXPECT_EQ(eval(*first, "(defparameter *fresh-test-v* (list 1 2))"), "*FRESH-TEST-V*");
    EXPECT_EQ(eval(*first, "(1+ (fresh-test-f))"), "42");
  }
  const sc::fuzz::InputScope scope;
  const std::unique_ptr<Interpreter> second = sc::fuzz::fresh_interpreter();
  EXPECT_FALSE(second->fboundp(intern("FRESH-TEST-F")));
  EXPECT_FALSE(second->global(intern("*FRESH-TEST-V*")).has_value());
  EXPECT_EQ(eval(*second, "(list (mapcar #'1+ '(1 2)) (floor pi) most-positive-fixnum)"), "((2 3) 3 4611686018427387903)");
}

}  // namespace
