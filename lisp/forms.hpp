#pragma once
// Internal: the special-form compilers, grouped by file, register themselves here.
#include <string>
#include <unordered_map>

#include "lisp/compiler.hpp"

namespace sc::lisp {

using SpecialTable = std::unordered_map<SymbolId, Compiler::SpecialCompiler>;

void register_binding_forms(SpecialTable& t);  // compiler_bindings.cpp: let, flet, labels, ...
void register_place_forms(SpecialTable& t);    // compiler_places.cpp: setf, incf, push, ...
void register_loop_forms(SpecialTable& t);     // compiler_loops.cpp: do, dolist, dotimes, loop
NodePtr compile_function_form(Compiler& c, Value form, SourceLoc loc);
NodePtr compile_quasiquote(Compiler& c, Value form, SourceLoc loc);
NodePtr compile_unsupported(Value form, const std::string& why, SourceLoc loc);

}  // namespace sc::lisp
