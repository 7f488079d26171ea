#pragma once
// Internal: FORMAT's directive interpreter, shared by FORMAT and ERROR.
#include <span>
#include <string>

#include "lisp/interpreter_state.hpp"

namespace sc::lisp {

// Expands a FORMAT control string: ~A ~S ~D ~B ~O ~X ~F ~P ~% ~& ~~ ~{...~} ~^ and
// newline-skipping ~<newline>, with column parameters on ~A / ~S / ~D. Anything else is
// an sc::Error naming the directive.
std::string format_string(State& st, const std::string& control, std::span<const Value> args, SourceLoc loc);

}  // namespace sc::lisp
