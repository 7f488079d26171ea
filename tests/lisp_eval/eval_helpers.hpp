#pragma once
// Test helpers: read Lisp source text and evaluate it form by form.
#include <string>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "support/diagnostic.hpp"

namespace sc::lisp::testing {

// Loads every top-level form of `source` and returns the last value as PRIN1 prints it.
inline std::string eval_text(Interpreter& in, const std::string& source, const std::string& name = "test.lisp") {
  Value last = NIL;
  for (const auto& f : parsers::read_lisp_string(name, source)) last = in.eval(f.value, f.loc);
  return print(last, PrintStyle::Prin1);
}

// The rendered error ("file:line:col: error: message") of evaluating `source`, or "".
inline std::string eval_error(Interpreter& in, const std::string& source, const std::string& name = "test.lisp") {
  try {
    eval_text(in, source, name);
  } catch (const Error& e) {
    return e.render();
  }
  return "";
}

// Evaluates `source` in a fresh interpreter.
inline std::string ev(const std::string& source) {
  Interpreter in;
  return eval_text(in, source);
}

inline Value read_one(const std::string& source) { return parsers::read_lisp_string("form.lisp", source).at(0).value; }

}  // namespace sc::lisp::testing
