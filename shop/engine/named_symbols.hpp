#pragma once
// The symbols a domain and a problem name. Plan verification reads a plan symbol outside
// them as a new object (docs/validate.md, "New objects").
#include <unordered_set>

#include "shop/model/domain.hpp"

namespace sc::shop {

using NamedSymbols = std::unordered_set<lisp::SymbolId>;

NamedSymbols named_symbols(const Domain& domain, const Problem& problem);

}  // namespace sc::shop
