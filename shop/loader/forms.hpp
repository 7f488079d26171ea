#pragma once
// Small helpers for walking read Lisp forms with their source positions: list elements
// with the location each was read at, and errors that point at the offending datum.
#include <fmt/format.h>

#include <string>
#include <string_view>
#include <vector>

#include "lisp/printer.hpp"
#include "lisp/value.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::loader {

using lisp::Value;

struct Elem {
  Value value;
  SourceLoc loc;
};

// The elements of a proper list; `loc` of each element is where it was read (falls back to
// `where` for run-time conses). A dotted list is an error at `where`.
std::vector<Elem> elements(Value list, SourceLoc where, std::string_view what);

// Location of a form: the location recorded for its first element, else `fallback`.
SourceLoc loc_or(Value form, SourceLoc fallback);

[[noreturn]] inline void fail(SourceLoc loc, std::string message) { throw Error(std::move(message), loc); }

bool is_symbol_named(Value v, std::string_view name);
bool is_keyword(Value v);
bool is_variable(Value v);
inline Value first(Value v) { return lisp::car(v); }
inline Value second(Value v) { return lisp::car(lisp::cdr(v)); }
inline Value third(Value v) { return lisp::car(lisp::cdr(lisp::cdr(v))); }

// Keyword arguments (:key value ...) starting at `list`. Unknown keys are accepted; a key
// without value or a non-keyword in key position is an error.
struct KeyArgs {
  std::vector<std::pair<std::string, Elem>> items;
  [[nodiscard]] const Elem* find(std::string_view key) const;
};
KeyArgs keyword_args(const std::vector<Elem>& elems, size_t start, SourceLoc where, std::string_view what);

// Collects every variable symbol occurring in a tree (in first-occurrence order).
void collect_variables(Value tree, std::vector<lisp::SymbolId>& out);

}  // namespace sc::shop::loader
