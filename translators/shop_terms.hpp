#pragma once
// Small predicates and spellings over SHOP terms (Lisp values) that every translation
// step uses: what is a variable, what a form's head is, and how a SHOP symbol is spelled
// as a CHIMP name.
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "lisp/value.hpp"

namespace sc::translators {

bool is_variable(lisp::Value v);
// (NAME ...) with NAME a symbol spelled `name` (upper case, as the reader interns).
bool head_is(lisp::Value form, std::string_view name);
// The head symbol's name of a form, "" when the form has no symbol head.
std::string head_name(lisp::Value form);
// CHIMP names are [A-Za-z0-9!_][A-Za-z0-9!_-]*; other characters become '_'.
std::string chimp_name(std::string_view text);
// A constant or variable as CHIMP text: variables keep their '?', constants are printed
// as SHOP prints them (upper-case symbols, numbers, strings without quotes).
std::string term_text(lisp::Value v);
// The atom's head name as a CHIMP predicate name.
std::string predicate_text(lisp::Value atom);
// A copy of `form` with every variable v replaced by replace(v) (which may return v).
lisp::Value map_variables(lisp::Value form, const std::function<lisp::Value(lisp::Value)>& replace);
// A copy of `form` with variables replaced by `names` (by symbol name; others kept).
lisp::Value rename_variables(lisp::Value form, const std::map<std::string, lisp::Value>& names);
// The same keyed by CHIMP spelling (term_text), each replaced by the symbol of its value.
lisp::Value substitute(lisp::Value form, const std::map<std::string, std::string>& values);
// The variables of `form` by symbol name, each once, in order of first mention.
void collect_variables(lisp::Value form, std::vector<std::string>& out);

}  // namespace sc::translators
