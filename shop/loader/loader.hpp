#pragma once
// Loads SHOP2/SHOP3 files in order, as Lisp's `load` would, and collects the domains and
// problems they define. Recognised top-level forms: defdomain (also inside functions the file
// defines and then calls: define-blocks-domain, logistics-domain, ...), defproblem,
// make-problem, make-problem-set, def-problem-set, #.(make-problem ...), eval-when / progn /
// let wrappers, defclass of domain classes; in-package, defpackage and find-plans calls are
// skipped (the oracle runs skipped them too).
// With an interpreter, every other form runs in it as it is loaded (defdomain, defproblem,
// make-problem, ... are registered in it as host specials / functions, so they also work
// inside functions the file defines and calls, and make-problem's arguments are evaluated).
// Without one, Lisp helper forms (defun, defparameter, setf ...) are only collected in order
// (helper_forms) and make-problem takes quoted arguments only.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parsers/lisp_reader.hpp"
#include "shop/model/domain.hpp"

namespace sc::lisp {
class Interpreter;
}

namespace sc::shop {

class Loader {
 public:
  // `interpreter` (may be null) must outlive the loader.
  explicit Loader(lisp::Interpreter* interpreter = nullptr);
  ~Loader();
  Loader(const Loader&) = delete;
  Loader& operator=(const Loader&) = delete;

  // Throws sc::Error with the location of the offending datum.
  void load_file(const std::string& path);
  void load_text(const std::string& name, const std::string& text);

  // Problems in definition order (a redefinition replaces the earlier one and moves it last).
  [[nodiscard]] const std::vector<Problem>& problems() const;
  [[nodiscard]] const Problem* find_problem(lisp::SymbolId name) const;
  [[nodiscard]] const Domain* find_domain(lisp::SymbolId name) const;
  // The domain SHOP3's find-plans uses: `explicit_domain` if given, else the problem's own
  // domain name, else the most recently defined domain. Throws when there is none.
  [[nodiscard]] const Domain& domain_for(const Problem& problem, lisp::SymbolId explicit_domain = 0) const;
  // Without an interpreter: the Lisp helper forms (defun, defparameter, ...) in load order.
  [[nodiscard]] const std::vector<parsers::LispForm>& helper_forms() const;

  // A name given on the command line read as the Lisp reader would read it (`foo` -> FOO).
  static lisp::SymbolId read_symbol(std::string_view text);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sc::shop
