#include "translators/shop_terms.hpp"

#include <algorithm>
#include <cctype>

#include "lisp/printer.hpp"

namespace sc::translators {

bool is_variable(lisp::Value v) { return v.is_symbol() && lisp::symbol_info(v).variable; }

bool head_is(lisp::Value form, std::string_view name) {
  return form.is_cons() && lisp::car(form).is_symbol() && lisp::symbol_name(lisp::car(form)) == name;
}

std::string head_name(lisp::Value form) {
  return form.is_cons() && lisp::car(form).is_symbol() ? lisp::symbol_name(lisp::car(form)) : std::string();
}

std::string chimp_name(std::string_view text) {
  std::string out;
  for (char c : text) {
    bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '!' || c == '_' || (c == '-' && !out.empty());
    out.push_back(ok ? c : '_');
  }
  return out.empty() ? "_" : out;
}

std::string term_text(lisp::Value v) {
  if (is_variable(v)) return "?" + chimp_name(lisp::symbol_name(v).substr(1));
  return chimp_name(v.is_symbol() ? lisp::symbol_name(v) : lisp::print(v, lisp::PrintStyle::Princ));
}

std::string predicate_text(lisp::Value atom) { return term_text(lisp::car(atom)); }

lisp::Value map_variables(lisp::Value form, const std::function<lisp::Value(lisp::Value)>& replace) {
  if (is_variable(form)) return replace(form);
  if (!form.is_cons()) return form;
  std::vector<lisp::Value> items;
  for (lisp::Value x : lisp::ListRange(form)) items.push_back(map_variables(x, replace));
  return lisp::list_from(items);
}

lisp::Value rename_variables(lisp::Value form, const std::map<std::string, lisp::Value>& names) {
  return map_variables(form, [&](lisp::Value v) {
    auto it = names.find(lisp::symbol_name(v));
    return it == names.end() ? v : it->second;
  });
}

lisp::Value substitute(lisp::Value form, const std::map<std::string, std::string>& values) {
  return map_variables(form, [&](lisp::Value v) {
    auto it = values.find(term_text(v));
    return it == values.end() ? v : lisp::sym(it->second);
  });
}

void collect_variables(lisp::Value form, std::vector<std::string>& out) {
  if (is_variable(form)) {
    if (std::find(out.begin(), out.end(), lisp::symbol_name(form)) == out.end()) out.push_back(lisp::symbol_name(form));
  } else if (form.is_cons()) {
    for (lisp::Value x : lisp::ListRange(form)) collect_variables(x, out);
  }
}

}  // namespace sc::translators
