// The symbol table's segments (lisp/value.hpp): ids on both sides of every segment boundary
// name what was interned, entries do not move as the table grows, and the table's own
// destructor destroys exactly the entries it constructed (AddressSanitizer's build checks that).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lisp/value.hpp"

namespace sc::lisp {
namespace {

TEST(SymbolTable, IdsAcrossSegmentBoundariesNameWhatWasInterned) {
  SymbolTable table;  // a table of its own, not the process-wide one
  const size_t fixed = table.size();  // NIL, T, QUOTE, ...
  EXPECT_EQ(table.name(S::NIL), "NIL");
  EXPECT_EQ(table.name(S::UNQUOTE_SPLICING), "UNQUOTE-SPLICING");
  // Segments hold 256, 512, 1024, ... entries: 5000 symbols span five boundaries.
  std::vector<SymbolId> ids;
  std::vector<const SymbolInfo*> where;
  for (int i = 0; i < 5000; ++i) {
    const std::string name = (i % 3 == 0 ? "?V" : i % 3 == 1 ? "!OP" : "NAME") + std::to_string(i);
    ids.push_back(table.intern(name));
    where.push_back(&table.info(ids.back()));
  }
  ASSERT_EQ(table.size(), fixed + 5000);
  for (int i = 0; i < 5000; ++i) {
    const std::string name = (i % 3 == 0 ? "?V" : i % 3 == 1 ? "!OP" : "NAME") + std::to_string(i);
    ASSERT_EQ(ids[static_cast<size_t>(i)], fixed + static_cast<size_t>(i)) << name;
    const SymbolInfo& info = table.info(ids[static_cast<size_t>(i)]);
    ASSERT_EQ(&info, where[static_cast<size_t>(i)]) << name << " moved";
    ASSERT_EQ(info.name, name);
    ASSERT_EQ(info.variable, i % 3 == 0) << name;
    ASSERT_EQ(info.primitive, i % 3 == 1) << name;
    ASSERT_EQ(table.intern(name), ids[static_cast<size_t>(i)]) << name;
    ASSERT_EQ(table.find(name), ids[static_cast<size_t>(i)]) << name;
  }
  const SymbolId g = table.gensym("?G");
  EXPECT_EQ(g, fixed + 5000);
  EXPECT_TRUE(table.info(g).uninterned);
  EXPECT_TRUE(table.info(g).variable);
  EXPECT_EQ(table.find(table.name(g)), ~0u);
}

}  // namespace
}  // namespace sc::lisp
