#pragma once
// A fresh Lisp interpreter for one fuzz input, made as a fork of a process-wide one that
// was constructed once and never evaluates anything: the same function cells, constants
// and declarations a new Interpreter has, without registering several hundred built-ins
// for every input (about a third of what a small input cost). The prototype's constants
// live in a heap of its own, so no input's heap holds them.
#include <memory>

#include "lisp/interpreter.hpp"

namespace sc::fuzz {

std::unique_ptr<lisp::Interpreter> fresh_interpreter();

}  // namespace sc::fuzz
