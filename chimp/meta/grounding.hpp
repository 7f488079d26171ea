#pragma once
// Grounding meta-constraint: an action whose argument still ranges over several values once
// every other meta-constraint is satisfied gets one value per resolver, in the domain's
// order. A usage filtered on an argument ((ResourceUsage ... (Param i c))) applies only once
// that argument is ground (Network::usage_applies), so a plan with open arguments has not
// been checked against such usages, and the SHOP2 verifier cannot replay an action whose
// arguments are sets. Grounding one argument lets the schedulers see the usages it switches
// on; a value they cannot place fails and the next is tried. It comes last in the default
// order, so a plan the other meta-constraints leave ground is unchanged (the original CHIMP
// prints open arguments as they are; `--meta-order` without `ground` does the same).
#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class GroundingMetaConstraint : public search::MetaConstraint {
 public:
  [[nodiscard]] std::string_view name() const override { return "Grounding"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;
};

}  // namespace sc::chimp::meta
