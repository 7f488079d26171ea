#include <gtest/gtest.h>

#include "lisp/printer.hpp"

using namespace sc::lisp;

// Expected strings are what SBCL 2.2 prints (docs/shop3-semantics.md §9).
TEST(LispPrinter, SingleFloatsLikeSbcl) {
  EXPECT_EQ(format_single(1.0f), "1.0");
  EXPECT_EQ(format_single(0.3f), "0.3");
  EXPECT_EQ(format_single(1.4142135f), "1.4142135");
  EXPECT_EQ(format_single(0.001f), "0.001");
  EXPECT_EQ(format_single(1.0e-4f), "1.0e-4");
  EXPECT_EQ(format_single(1.0e7f), "1.0e7");
  EXPECT_EQ(format_single(1.2345678e7f), "1.2345678e7");
  EXPECT_EQ(format_single(3.4242425f), "3.4242425");
  EXPECT_EQ(format_single(-2.5f), "-2.5");
  EXPECT_EQ(format_single(326.0f), "326.0");
}

// 2.58203125 is a single-float exactly halfway between the 8-digit strings 2.5820312 and
// 2.5820313; SBCL (seen in SHOP3 plans) prints the upper one, std::to_chars the even one.
TEST(LispPrinter, SingleFloatTiesPrintTheUpperDigitsLikeSbcl) {
  EXPECT_EQ(format_single(2.58203125f), "2.5820313");
  EXPECT_EQ(format_single(1.58203125f), "1.5820313");
  EXPECT_EQ(format_single(0.5f), "0.5");
  EXPECT_EQ(format_single(2.5820310f), "2.582031");
}

TEST(LispPrinter, DoubleFloatsLikeSbcl) {
  EXPECT_EQ(format_double(3.4), "3.4d0");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004d0");
  EXPECT_EQ(format_double(1.0e7), "1.0d7");
  EXPECT_EQ(format_double(3.5), "3.5d0");
  EXPECT_EQ(format_double(13.721884388779289), "13.721884388779289d0");
  EXPECT_EQ(format_double(11.0), "11.0d0");
}

TEST(LispPrinter, PrincVersusPrin1) {
  Value s = Heap::global().string("ab");
  EXPECT_EQ(print(s, PrintStyle::Princ), "ab");
  EXPECT_EQ(print(s, PrintStyle::Prin1), "\"ab\"");
  Value lower = sym("armUp");
  EXPECT_EQ(print(lower, PrintStyle::Princ), "armUp");
  EXPECT_EQ(print(lower, PrintStyle::Prin1), "|armUp|");
  EXPECT_EQ(print(list({sym("A"), make_integer(1), Heap::global().ratio(1, 2)})), "(A 1 1/2)");
}

// Messages quote values through brief(): whole up to kBriefLength characters, else cut with
// "..." to exactly that length, never in the middle of a UTF-8 character.
TEST(LispPrinter, BriefCutsLongValuesForMessages) {
  EXPECT_EQ(brief(list({sym("P"), sym("A")})), "(P A)");
  std::string exact(kBriefLength - 2, 'X');  // "XX...X" printed with its quotes
  EXPECT_EQ(brief(Heap::global().string(exact)), "\"" + exact + "\"");
  std::vector<Value> numbers;
  for (int i = 0; i < 100; ++i) numbers.push_back(make_integer(i));
  const std::string whole = print(list_from(numbers));
  const std::string cut = brief(list_from(numbers));
  EXPECT_EQ(cut.size(), kBriefLength);
  EXPECT_EQ(cut, whole.substr(0, kBriefLength - 3) + "...");
  // "é" is two bytes; after the quote and "a", byte 97 is the second byte of one, so the cut
  // moves back to byte 96.
  std::string accents = "a";
  for (int i = 0; i < 60; ++i) accents += "\xC3\xA9";
  EXPECT_EQ(brief(Heap::global().string(accents)), "\"" + accents.substr(0, 95) + "...");
}

// A gensym prints with "#:" even when an interned symbol has its name, and the interned one
// without. The printer reads this from the symbol's flag, not from the table's index (whose
// look-up took the table's lock at every printed symbol, docs/library.md).
TEST(LispPrinter, GensymsPrintUninternedAndInternedSymbolsDoNot) {
  SymbolTable& table = SymbolTable::global();
  const SymbolId made = table.gensym("PRINTER-TWIN-");
  const SymbolId interned = table.intern(table.name(made));
  ASSERT_NE(made, interned);
  EXPECT_EQ(print(Value::symbol(made)), "#:" + table.name(made));
  EXPECT_EQ(print(Value::symbol(interned)), table.name(made));
  EXPECT_TRUE(table.info(made).uninterned);
  EXPECT_FALSE(table.info(interned).uninterned);
  EXPECT_EQ(print(Value::symbol(made), PrintStyle::Princ), table.name(made));
}
