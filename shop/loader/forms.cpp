#include "shop/loader/forms.hpp"

#include <algorithm>

namespace sc::shop::loader {

std::vector<Elem> elements(Value list, SourceLoc where, std::string_view what) {
  std::vector<Elem> out;
  Value cell = list;
  while (cell.is_cons()) {
    const auto& c = lisp::as_cons(cell);
    out.push_back({c.car, c.car_loc.known() ? c.car_loc : where});
    cell = c.cdr;
  }
  if (!cell.is_nil()) fail(where, fmt::format("expected a proper list for {} but found the dotted list {}", what, lisp::brief(list)));
  return out;
}

SourceLoc loc_or(Value form, SourceLoc fallback) {
  SourceLoc l = lisp::loc_of(form);
  return l.known() ? l : fallback;
}

bool is_symbol_named(Value v, std::string_view name) { return v.is_symbol() && lisp::symbol_name(v) == name; }
bool is_keyword(Value v) { return v.is_symbol() && !v.is_nil() && lisp::symbol_info(v).keyword; }
bool is_variable(Value v) { return v.is_symbol() && !v.is_nil() && lisp::symbol_info(v).variable; }

const Elem* KeyArgs::find(std::string_view key) const {
  for (const auto& [k, e] : items)
    if (k == key) return &e;
  return nullptr;
}

KeyArgs keyword_args(const std::vector<Elem>& elems, size_t start, SourceLoc where, std::string_view what) {
  KeyArgs out;
  for (size_t i = start; i < elems.size(); i += 2) {
    if (!is_keyword(elems[i].value))
      fail(elems[i].loc, fmt::format("expected a keyword argument in {} but found {}", what, lisp::brief(elems[i].value)));
    if (i + 1 >= elems.size())
      fail(elems[i].loc, fmt::format("keyword {} in {} has no value", lisp::symbol_name(elems[i].value), what));
    out.items.emplace_back(lisp::symbol_name(elems[i].value), elems[i + 1]);
  }
  (void)where;
  return out;
}

void collect_variables(Value tree, std::vector<lisp::SymbolId>& out) {
  if (is_variable(tree)) {
    if (std::find(out.begin(), out.end(), tree.as_symbol()) == out.end()) out.push_back(tree.as_symbol());
    return;
  }
  while (tree.is_cons()) {
    collect_variables(lisp::car(tree), out);
    tree = lisp::cdr(tree);
    if (is_variable(tree)) collect_variables(tree, out);
  }
}

}  // namespace sc::shop::loader
