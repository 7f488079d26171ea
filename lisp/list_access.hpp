#pragma once
// Reading the parts of a form: its head symbol and its n-th element. Shared by the SHOP
// compiler and the PDDL effect splitter, which read the same Lisp forms.
#include <cstddef>
#include <string_view>

#include "lisp/value.hpp"

namespace sc::lisp {

// True when `v` is the symbol `name` (as the reader interns it: upper case).
inline bool is_symbol_named(Value v, std::string_view name) { return v.is_symbol() && symbol_name(v) == name; }

// The n-th element (0-based) of a list; NIL past its end or where the list is improper.
inline Value nth_or_nil(Value list, size_t n) {
  for (size_t i = 0; i < n && list.is_cons(); ++i) list = cdr(list);
  return list.is_cons() ? car(list) : NIL;
}

}  // namespace sc::lisp
