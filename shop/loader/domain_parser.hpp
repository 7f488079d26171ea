#pragma once
// `defdomain` items -> shop::Domain, following SHOP3 4.3.1's parser (shop3/io/input.lisp and
// shop3/pddl/pddl.lisp): operator forms of SHOP1/SHOP2/SHOP3, methods with optional labels and
// named or unnamed branches, SHOP1/SHOP2 axioms, PDDL actions, methods and types for
// PDDL-flavoured domain classes, and :include.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "shop/loader/forms.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::loader {

// What a domain class (the :type option) enables, as SHOP3's mixins do.
struct DomainFeatures {
  bool pddl = false;         // simple-pddl-domain: :action, :pddl-method, :predicates, :requirements
  bool typing = false;       // pddl-typing-mixin: :types, typed parameters and quantifiers
  bool equality = false;     // equality-mixin: adds (:- (= ?x ?x) nil)
  bool quantifiers = false;  // quantified-preconditions-mixin
  bool conditional = false;  // conditional-effects-mixin
  bool static_preds = false; // static-predicates-mixin: :static
  bool pure_logic = false;   // pure-logic-domain-mixin: no if-then-else methods
};

// Classes known from SHOP3 plus those the loaded files define with defclass.
class DomainClasses {
 public:
  DomainClasses();
  void define(const std::string& name, const std::vector<std::string>& supers, SourceLoc loc);
  // Throws at `loc` for an unknown class.
  [[nodiscard]] DomainFeatures features(const std::string& name, SourceLoc loc) const;

 private:
  std::map<std::string, std::vector<std::string>> supers_;
  std::map<std::string, DomainFeatures> base_;
};

// Resolves (:include name [path]) to the items of the included domain.
using IncludeResolver = std::function<std::vector<Elem>(Value name, Value path, SourceLoc loc)>;

Domain parse_defdomain(Value form, SourceLoc loc, const DomainClasses& classes, const IncludeResolver& include);

}  // namespace sc::shop::loader
