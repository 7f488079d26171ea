#include <gtest/gtest.h>

#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

using namespace sc;
using namespace sc::lisp;
using sc::parsers::read_lisp_string;

namespace {

std::string roundtrip(const std::string& text) {
  auto forms = read_lisp_string("test.lisp", text);
  std::string out;
  for (auto& f : forms) {
    if (!out.empty()) out += ' ';
    out += print(f.value);
  }
  return out;
}

std::string error_of(const std::string& text) {
  try {
    read_lisp_string("bad.lisp", text);
  } catch (const Error& e) {
    return e.render();
  }
  return "no error";
}

}  // namespace

TEST(LispReader, SymbolCaseRules) {
  EXPECT_EQ(roundtrip("pickUp"), "PICKUP");
  EXPECT_EQ(roundtrip("|lower|"), "|lower|");
  EXPECT_EQ(roundtrip("abc|De|f"), "|ABCDeF|");
  EXPECT_EQ(roundtrip("a\\b"), "|Ab|");
  EXPECT_EQ(roundtrip(":ordered"), ":ORDERED");
  EXPECT_EQ(roundtrip("shop2::*current-state* cl-user:foo"), "*CURRENT-STATE* FOO");
  EXPECT_EQ(roundtrip("?x !pick !!inop 1+ - ..."), "?X !PICK !!INOP 1+ - ...");
}

TEST(LispReader, Numbers) {
  EXPECT_EQ(roundtrip("42 -7 +3 10."), "42 -7 3 10");
  EXPECT_EQ(roundtrip("1/2 4/2 -6/4"), "1/2 2 -3/2");
  EXPECT_EQ(roundtrip("1.0 .5 1e3 2.5d0 1.5f0 1d7 0.001 1e-4 1.2345678e7"),
            "1.0 0.5 1000.0 2.5d0 1.5 1.0d7 0.001 1.0e-4 1.2345678e7");
  auto v = read_lisp_string("n.lisp", "3")[0].value;
  EXPECT_TRUE(v.is_fixnum());
  EXPECT_EQ(v.as_fixnum(), 3);
  EXPECT_TRUE(read_lisp_string("n.lisp", "0.3")[0].value.is_single());
  EXPECT_TRUE(read_lisp_string("n.lisp", "0.3d0")[0].value.is_kind(Kind::Double));
}

TEST(LispReader, ListsQuotesAndComments) {
  EXPECT_EQ(roundtrip("(a (b . c) ; comment\n #| block #| nested |# |# d)"), "(A (B . C) D)");
  EXPECT_EQ(roundtrip("'x #'f `(a ,b ,@c)"), "'X #'F (QUASIQUOTE (A (UNQUOTE B) (UNQUOTE-SPLICING C)))");
  EXPECT_EQ(roundtrip("\"Hi \\\"there\\\"\""), "\"Hi \\\"there\\\"\"");
  EXPECT_EQ(roundtrip("(#+ignore (skipped) kept #-ignore also #+sbcl yes)"), "(KEPT ALSO YES)");
  EXPECT_EQ(roundtrip("()"), "NIL");
}

TEST(LispReader, ElementLocations) {
  auto forms = read_lisp_string("loc.lisp", "\n  (defdomain\n     foo)");
  ASSERT_EQ(forms.size(), 1u);
  EXPECT_EQ(forms[0].loc.line, 2u);
  EXPECT_EQ(forms[0].loc.column, 3u);
  Value second = cdr(forms[0].value);
  EXPECT_EQ(loc_of(second).line, 3u);
  EXPECT_EQ(loc_of(second).column, 6u);
}

// The reader counts lines as it goes; every location must be the one the SourceManager
// gives for the element's offset, also after strings and block comments that span lines,
// CR LF line ends and an empty line.
TEST(LispReader, LocationsMatchTheSourceManagerAcrossMultiLineTokens) {
  const std::string text = "(a \"x\ny\" b)\r\n#| c\n|# (d\n\n  e) ;; f\n'g";
  auto forms = read_lisp_string("lines.lisp", text);
  ASSERT_EQ(forms.size(), 3u);
  const SourceManager& sources = SourceManager::global();
  const uint32_t file = forms[0].loc.file;
  auto expect_at = [&](SourceLoc loc, size_t offset, uint32_t line, uint32_t column) {
    const SourceLoc want = sources.locate(file, offset);
    EXPECT_EQ(loc.line, want.line) << "offset " << offset;
    EXPECT_EQ(loc.column, want.column) << "offset " << offset;
    EXPECT_EQ(loc.line, line) << "offset " << offset;
    EXPECT_EQ(loc.column, column) << "offset " << offset;
  };
  expect_at(forms[0].loc, 0, 1, 1);
  expect_at(loc_of(cdr(cdr(forms[0].value))), text.find(" b)") + 1, 2, 4);  // b, after the string's line end
  expect_at(forms[1].loc, text.find("(d"), 4, 4);
  expect_at(loc_of(cdr(forms[1].value)), text.find("e)"), 6, 3);
  expect_at(forms[2].loc, text.find("'g"), 7, 1);
}

TEST(LispReader, ErrorsNameFileLineColumn) {
  EXPECT_EQ(error_of("(a (b c)"), "bad.lisp:1:1: error: expected ')' to close this list but found end of file");
  EXPECT_EQ(error_of("a)\n"), "bad.lisp:1:2: error: expected the start of a form but found an unmatched ')'");
  EXPECT_EQ(error_of("\n \"abc"), "bad.lisp:2:2: error: expected '\"' to close this string but found end of file");
  EXPECT_EQ(error_of("#| open"), "bad.lisp:1:1: error: expected '|#' to close this block comment but found end of file");
  EXPECT_EQ(error_of("(x '"), "bad.lisp:1:4: error: expected a form after this prefix but found end of file");
  EXPECT_NE(error_of("#\\a").find("bad.lisp:1:1: error: unsupported reader syntax"), std::string::npos);
  EXPECT_NE(error_of("123456789012345678901234567890").find("bad.lisp:1:1: error: integer"), std::string::npos);
  EXPECT_EQ(error_of(std::string(20000, '(')), "bad.lisp:1:1002: error: nesting too deep (more than 1000 levels)");
}
