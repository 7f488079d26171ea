#pragma once
// A tiny s-expression reader for plan files only: lists, atoms, "strings" and |symbols|,
// ';' line comments and '#| ... |#' block comments. Atoms keep their spelling; the plan
// reader needs no symbol semantics. (The full SHOP Lisp reader lives in parsers/.)
#include <cstdint>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sc::plan {

struct Sexp {
  bool is_list = false;
  std::string atom;  // spelling of an atom, quotes and bars included
  std::vector<Sexp> items;
  SourceLoc loc;
};

// Every top-level datum of a file registered in SourceManager::global(). Throws sc::Error
// at the offending character for unbalanced parentheses, unterminated strings, etc.
std::vector<Sexp> read_sexps(uint32_t file);
// Canonical text: atoms as written, lists with single spaces.
std::string sexp_text(const Sexp& sexp);

}  // namespace sc::plan
