#pragma once
// The meta-value shared by the schedulers: "first BeforeOrMeets second". Candidate pairs are
// ranked by the slack the ordering leaves, latest start of the second minus earliest end of
// the first, largest first (the least constraining ordering first, after Cesta et al.).
// Orderings that put an unfinished task (it or a descendant not yet planned) before a
// finished one come after all others: an unfinished task's earliest end counts only what is
// planned of it, so slack alone prefers to put a goal just expanded before the goals already
// planned, into the robot's past, where it rarely fits (race-g4-s3: 35 954 meta-values, 584
// with this order).
#include "chimp/search/meta_constraint.hpp"

namespace sc::chimp::meta {

class PrecedenceResolver : public search::Resolver {
 public:
  PrecedenceResolver(network::FluentId first, network::FluentId second) : first_(first), second_(second) {}
  bool apply(network::Network& net) const override;
  [[nodiscard]] std::string describe(const network::Network& net) const override;
  [[nodiscard]] std::optional<std::vector<int32_t>> key() const override {
    return std::vector<int32_t>{2, first_, second_};
  }
  [[nodiscard]] network::FluentId first() const { return first_; }
  [[nodiscard]] network::FluentId second() const { return second_; }

 private:
  network::FluentId first_;
  network::FluentId second_;
};

struct OrderedPair {
  network::FluentId first;
  network::FluentId second;
};

// Both orderings of every pair, ranked by slack (stable: generation order breaks ties).
// Orderings whose first fluent is a state fluent nobody closes are left out when
// `skip_open_first` is set: such a fluent lasts to the horizon and cannot precede anything.
search::Resolvers rank_precedences(const network::Network& net, std::span<const OrderedPair> pairs,
                                   bool skip_open_first);

// True for a state fluent that no action closes.
[[nodiscard]] bool is_open_state(const network::Network& net, network::FluentId f);

}  // namespace sc::chimp::meta
