#pragma once
// SHOP3's translation of PDDL-flavoured domain elements (shop3/pddl/pddl.lisp): typed lists,
// :action -> operator with a PDDL effect, :pddl-method -> one-branch method, and the rewriting
// of PDDL quantifiers (forall (?x - t) body) into SHOP's (forall (?x) (t ?x) body).
#include <set>
#include <vector>

#include "shop/loader/forms.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::loader {

struct TypedName {
  Value name;
  Value type;  // OBJECT when the list ends without "- type"
  SourceLoc loc;
};
std::vector<TypedName> parse_typed_list(const std::vector<Elem>& items);

struct PddlContext {
  bool typing = false;
  bool quantifiers = false;
  bool conditional = false;
  const std::set<lisp::SymbolId>* types = nullptr;  // declared types (with OBJECT)
};

Operator translate_action(const Elem& name, const KeyArgs& keys, const PddlContext& ctx, SourceLoc loc);
Method translate_pddl_method(const std::vector<Elem>& el, const PddlContext& ctx, SourceLoc loc);

}  // namespace sc::shop::loader
