#pragma once
// Guess-ordering meta-constraint (thesis §6.1.3): when at least two top-level tasks (no dc
// parent) are unplanned with all ordering predecessors planned, and this exact set has not
// been guessed on before, its meta-values are "task i is planned before all the others", for
// each i in creation order, then the empty value (no ordering) last. As in the original the
// record of sets already guessed on survives backtracking, so each set is guessed on once.
#include <set>

#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class GuessOrderingMetaConstraint : public search::MetaConstraint {
 public:
  [[nodiscard]] std::string_view name() const override { return "GuessOrdering"; }
  std::optional<search::Resolvers> conflict(network::Network& net) override;
  // A new run from the root guesses on every set again.
  void restart(uint64_t /*tie_seed*/, uint64_t /*serial_run*/) override { seen_.clear(); }

 private:
  std::set<std::vector<network::FluentId>> seen_;
};

}  // namespace sc::chimp::meta
