#include "chimp/model/build_support.hpp"

#include <fmt/format.h>

#include "chimp/temporal/allen.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp::detail {

CheckedRelation check_relation(const syntax::Constraint& constraint) {
  Relation relation = relation_named(constraint.relation.text, constraint.relation.loc);
  const size_t wanted = is_unary(relation) ? 1 : 2;
  if (constraint.args.size() != wanted) {
    throw Error(fmt::format("{} relates {}: expected {} but found {} argument(s)",
                            constraint.relation.text,
                            wanted == 1 ? "one interval" : "two intervals",
                            wanted == 1 ? "(a)" : "(a,b)", constraint.args.size()),
                constraint.args.front().loc);
  }
  CheckedRelation checked{relation, {}};
  for (const auto& pair : constraint.bounds) {
    checked.bounds.push_back(Bounds{pair.lo.infinite ? kInf : pair.lo.value,
                                    pair.hi.infinite ? kInf : pair.hi.value});
  }
  SourceLoc bounds_loc = constraint.bounds.empty() ? constraint.relation.loc
                                                   : constraint.bounds.front().loc;
  (void)make_relation(relation, checked.bounds, bounds_loc);
  return checked;
}

std::string spelled(const syntax::Term& term) {
  switch (term.kind) {
    case syntax::Term::Kind::Variable: return "?" + term.text;
    case syntax::Term::Kind::Constant: return term.text;
    case syntax::Term::Kind::Integer: return std::to_string(term.value);
  }
  return term.text;
}

}  // namespace sc::chimp::detail
