#pragma once
// SHOP's Lisp tests, (eval form) and (call fn args...), computed at translation time.
//
// CHIMP cannot run Lisp, but a test that only applies side-effect-free built-ins to its
// variables and constants has a value that depends on those variables alone. Where each of
// them can take only finitely many constants (ArgumentValues), the translation evaluates the
// test for every candidate with the project's own Lisp evaluator, exactly as SHOP would
// (substitute, then evaluate), and keeps the candidates that pass as a Values restriction.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "lisp/value.hpp"
#include "shop/model/domain.hpp"

namespace sc::lisp {
class Interpreter;
}

namespace sc::translators {

class LispTests {
 public:
  // Reads the constants of the domain and the problem, so that a CHIMP spelling
  // (term_text) can be turned back into the Lisp value it stands for.
  LispTests(const shop::Domain& domain, const shop::Problem& problem);
  ~LispTests();
  LispTests(const LispTests&) = delete;
  LispTests& operator=(const LispTests&) = delete;

  // Whether `goal` is (eval form) or (call fn args...) that calls only built-ins without
  // side effects and reads no global variable: its value then follows from its variables'.
  [[nodiscard]] static bool is_pure(lisp::Value goal);
  // (eval (eq 'a 'b)) and (eval (not (eq 'a 'b))), also with eql / equal, of quoted
  // variables or constants: the two terms, and whether the test is their difference. SHOP
  // compares the values themselves there, so it is the translation's equality.
  struct Equality {
    lisp::Value left, right;
    bool differ = false;
  };
  [[nodiscard]] static std::optional<Equality> equality(lisp::Value goal);
  // The goal's value with each variable replaced by the constant `values` names (by CHIMP
  // spelling; variables without an entry stay as SHOP leaves them). nullopt when a constant
  // stands for no single Lisp value or the evaluation signals an error: SHOP would stop
  // there with that error, which CHIMP cannot say.
  [[nodiscard]] std::optional<bool> holds(lisp::Value goal, const std::map<std::string, std::string>& values);

 private:
  void collect_constants(lisp::Value form);

  // CHIMP spelling -> the one Lisp constant with that spelling (NIL: several share it).
  std::map<std::string, lisp::Value> constants_;
  std::unique_ptr<lisp::Interpreter> interpreter_;  // made on first use
};

}  // namespace sc::translators
