#pragma once
// What the library API and the SHOP-side subcommands share: loading SHOP files in order (the
// loader collects domains and problems, the Lisp helper definitions go to the interpreter)
// and choosing the problems to plan.
#include <set>
#include <string>
#include <vector>

#include "lisp/interpreter.hpp"
#include "shop/loader/loader.hpp"
#include "support/limits.hpp"

namespace sc::api {

struct ShopSession {
  lisp::Interpreter interpreter;
  shop::Loader loader{&interpreter};

  // Throws sc::Error with the location of the first bad datum. Top-level forms (and #.)
  // run under `limits` as a search does: a file holding (loop) ends with LimitReached.
  void load(const std::vector<std::string>& files, const SearchLimits& limits = {});
  // The same for text that does not come from a file; `name` is what diagnostics call it.
  void load_text(const std::string& name, const std::string& text, const SearchLimits& limits = {});
  // `name` read like a Lisp symbol; empty = every problem in definition order.
  [[nodiscard]] std::vector<const shop::Problem*> select(const std::string& name) const;
  // The domain for a problem, checked; `domain_name` (may be empty) overrides as :domain does.
  [[nodiscard]] const shop::Domain& domain_for(const shop::Problem& problem, const std::string& domain_name) const;

 private:
  mutable std::set<lisp::SymbolId> checked_domains_;  // each domain's warnings are printed once
};

}  // namespace sc::api
