#pragma once
// Pieces shared by build_domain and build_problem: turning parsed temporal constraints into
// relations with checked bounds, and small message helpers.
#include <string>
#include <vector>

#include "chimp/model/relation.hpp"
#include "parsers/chimp/chimp_syntax.hpp"

namespace sc::chimp::detail {

namespace syntax = sc::parsers::chimp;

// The relation named by `constraint`, its bound groups as written (validated against the
// relation's rules) and a check that it has as many arguments as the relation takes.
struct CheckedRelation {
  Relation relation;
  std::vector<Bounds> bounds;
};
[[nodiscard]] CheckedRelation check_relation(const syntax::Constraint& constraint);

// "?x" / "c" / "3" as written.
[[nodiscard]] std::string spelled(const syntax::Term& term);

}  // namespace sc::chimp::detail
