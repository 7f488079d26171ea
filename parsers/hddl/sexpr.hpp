#pragma once
// The s-expression layer of HDDL files: atoms keep their spelling as written (HDDL names
// are case-insensitive, but plans are written back in the domain's own spelling) and every
// atom and list remembers where it was read. `;` starts a comment to the end of the line.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "support/source.hpp"

namespace sc::parsers::hddl {

struct Sexpr {
  bool is_list = false;
  std::string_view atom;       // the token as written (atoms only), in the file's text that
                               // SourceManager::global() keeps
  std::vector<Sexpr> items;    // list elements (lists only)
  SourceLoc loc;               // the atom's first character or the list's '('
  [[nodiscard]] bool is_atom() const { return !is_list; }
};

// Deepest list nesting accepted; HDDL files nest a dozen levels, and the limit keeps the
// recursive walks of later stages within the C++ stack.
constexpr size_t kMaxNesting = 1000;

// Every top-level s-expression of a loaded file (id from SourceManager::global()). Throws
// sc::Error at the offending character for an unbalanced ')' , an unclosed '(' (at that
// '('), nesting deeper than kMaxNesting and characters HDDL does not use (quotes, '#', '|').
std::vector<Sexpr> read_sexprs(uint32_t file);

// "foo", "(...)" or "end of file" for messages.
std::string describe(const Sexpr& s);

}  // namespace sc::parsers::hddl
