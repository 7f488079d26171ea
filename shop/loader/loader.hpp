#pragma once
// Loads SHOP2/SHOP3 files in order, as Lisp's `load` would, and collects the domains and
// problems they define. Recognised top-level forms: defdomain (also inside functions the file
// defines and then calls: define-blocks-domain, logistics-domain, ...), defproblem,
// make-problem, make-problem-set, def-problem-set, #.(make-problem ...), eval-when / progn /
// let wrappers, defclass of domain classes; in-package, defpackage and find-plans calls are
// skipped (the oracle runs skipped them too). Lisp helper definitions (defun, defparameter,
// defvar, setf ...) are kept, in order, for the Lisp evaluator.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "parsers/lisp_reader.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop {

class Loader {
 public:
  Loader();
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
  // Lisp helper forms (defun, defparameter, ...) in load order, for the evaluator.
  [[nodiscard]] const std::vector<parsers::LispForm>& helper_forms() const;

  // A name given on the command line read as the Lisp reader would read it (`foo` -> FOO).
  static lisp::SymbolId read_symbol(std::string_view text);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sc::shop
