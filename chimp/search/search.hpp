#pragma once
// Meta-CSP backtracking (thesis Alg. 4.1 with its correction: when a recursive call fails,
// the remaining meta-values are still tried). Each step asks the meta-constraints, in their
// configured order, for a conflict; the first one found is branched on. A branch is undone
// by rolling the network back to the checkpoint taken before the resolver was applied.
//
// Refutation memo (nogoods of single meta-values): a meta-value that the network rejects at
// a node (apply() fails or propagation finds the network inconsistent) is rejected at every
// node below it too, so it is not tried again there. That holds because
//   - a node below holds every fluent and constraint of the node above (the search only
//     adds; rollbacks below never go back past the node's own checkpoint),
//   - a resolver with a key posts the same constraints whatever the network (key() contract),
//   - both propagations are monotone: the STN is exact, and the symbolic network's fixpoint
//     (arc consistency for =, value removal for !=) only loses values when constraints are
//     added, so a domain wiped out above is wiped out below.
// When a resolver is rejected, its parts (Resolver::part_count: for an HTN expansion, the task
// with one precondition fluent at a time) are tried alone; a rejected part is remembered as
// well, and rejects below every resolver that has it: a method whose task cannot lie within
// one robot position is not retried with each new combination of arm postures.
// Only meta-values that would have failed at once are skipped, so the tree of consistent
// nodes, its order and the first plan found are the same as without the memo; what drops is
// the meta-values tried (and their propagations). The memo entries of a node are forgotten
// when it returns. This is what the CHIMP search repeats most without guess-ordering: a task
// that waits for a supporter offers its refuted meta-values again at every node below.
//
// Conflict-directed backjumping (Prosser's CBJ carried over to meta-values). Decision L is
// the meta-value applied at depth L-1 of the current path (level 0: the problem). A node
// whose meta-values all fail returns its conflict set: the decisions its failure depends on,
//   - for a value propagation rejects, or the memo skips: the decisions that posted the
//     constraints of the STN's negative cycle (Network::failure; a symbolic failure or an
//     unexplained one: every decision above). Explaining costs a search of the STN, so it is
//     done only when the node fails: its rejected values are applied once more, with
//     explanations on (most rejections happen at nodes that go on to succeed),
//   - for a value whose subtree failed: the child's set,
//   - the decisions that created the value's subjects (Resolver::subjects), and for a
//     meta-variable without values every decision above,
// each without the node's own decision. When a child's set does not hold the decision that
// led to it, the other values of the node cannot change that failure as far as the sets
// tell, and the node returns at once with the child's set: the search jumps back to the
// deepest decision in the set, skipping the choice points in between.
// The sets are exact about the network (the STN names the constraints), but not about the
// meta-variables: which conflict a node reports and which values it offers depend on the
// whole network (fluents active in a task's window, tasks created by other values), and an
// alternative at a skipped choice point could have offered a value that succeeds. So a jump
// is a heuristic step, and completeness is kept by the search, not the sets: when a search
// that jumped at least once finds no plan, it is run again without jumping (its first plan,
// or its "no plan", is the answer). A plan is always a plan (jumps only leave subtrees out),
// and "no plan" is only ever said by a search that left nothing out.
//
// Restarts (`restart_unit` > 0; the planner's default is on). Without guess-ordering the time a search takes is
// heavy-tailed: on race-g3-s2 the configured order spends more than 10 s in one subtree, while
// the same search with equally ranked values taken in another order plans in 150 meta-values.
// So a run is given a budget of failed nodes (nodes whose values all fail), restart_unit times
// the Luby sequence 1 1 2 1 1 2 4 1 1 2 ... (the first run `first_run_budget` if that is more,
// so that a long configured search is not cut: docs/evaluation/chimp-search-speed.md measures
// the first runs of the oracle and the campaigns); a run that exceeds it is abandoned, the network
// is rolled back to where the search began, and the next run starts from the root with the
// meta-constraints told to break ties by a seed (MetaConstraint::restart; run 0 keeps the
// configured order, so a problem the first run solves gets the plan it gets without restarts).
// The budgets grow without bound, so some run eventually has room for the whole tree:
// the search stays complete, and "no plan" is said only by a run that ended within its budget.
// What a run learned is not kept (the refutation memo is per path).
//
// Serial goal runs (with restarts, on unless `serial_runs` is false). Without guess-ordering
// every top-level task is ready at once, and what the runs above spend their budgets on is
// the interleaving of the goals: one goal's step waits for a robot position another goal may
// bring, or unifies with another goal's step, and every way of planning the other goals is
// tried below it. Tie-breaks do not change that. So every fourth run (runs 3, 7, 11, ...;
// the k-th of them with a budget of k units in place of Luby's) first orders the unplanned
// top-level tasks in planning order (MetaConstraint::restart's serial_run: the HTN
// meta-constraint posts ordering links between
// consecutive goals, creation order in the first such run, a seeded order in later ones, the
// problem's own orderings kept): each goal is then planned after the ones before it, and the
// forward check cuts a step that waits for a goal ordered later, as with guess-ordering. Such
// a run searches a restriction of the problem: its plan is a plan (ordering links only say
// which task is expanded first; they post no temporal constraint), but its "no plan" only
// says that this goal order has none, so the search goes on with the next run. The other
// runs are unrestricted, and their budgets still grow without bound, so completeness and
// the "no plan" proof are those of plain restarts.
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "chimp/search/meta_constraint.hpp"
#include "support/limits.hpp"

namespace sc::chimp::search {

struct SearchStats {
  uint64_t meta_variables = 0;  // conflicts branched on
  uint64_t meta_values = 0;     // resolvers tried
  uint64_t dead_ends = 0;       // conflicts without any resolver
  uint64_t inconsistent = 0;    // resolvers rejected by propagation
  uint64_t backtracks = 0;      // resolvers retracted after a failed subtree
  uint64_t refuted_skipped = 0;  // resolvers not tried: rejected already at an ancestor
  uint64_t refutations_learned = 0;  // keys of rejected resolvers and parts remembered
  uint64_t backjumps = 0;         // nodes left with values untried: the child's conflict set skipped them
  uint64_t values_jumped = 0;     // values those nodes did not try
  uint64_t complete_reruns = 0;   // searches that jumped, found nothing and were run again without jumping
  uint64_t restarts = 0;          // runs abandoned over their budget of failed nodes (or serial runs exhausted)
  uint64_t serial_runs = 0;       // restart runs that planned the goals one after another
  uint64_t serial_runs_exhausted = 0;  // of those, runs whose goal order had no plan within the budget
  uint64_t failed_nodes = 0;      // nodes whose values all failed, over all runs
  uint64_t first_run_failed_nodes = 0;  // of those, the first run's (without restarts: all)
  std::vector<uint64_t> conflicts_per_constraint;  // parallel to the meta-constraint list
};

class MetaSearch {
 public:
  // `remember_refutations`: the refutation memo above (off only to measure what it saves).
  // `backjump`: conflict-directed backjumping above (off to compare).
  // `restart_unit`: restarts above, the first run's budget of failed nodes (0: no restarts).
  // `serial_runs`: with restarts, every fourth run (the 4th, 8th, ...) plans the top-level
  // tasks one after another (serial goal runs above).
  // `first_run_budget`: with restarts, the first run's budget of failed nodes if larger than
  // `restart_unit` (0: `restart_unit`, Luby's first term).
  MetaSearch(std::vector<std::unique_ptr<MetaConstraint>> constraints, SearchLimits limits,
             bool remember_refutations = true, bool backjump = false, uint64_t restart_unit = 0,
             bool serial_runs = true, uint64_t first_run_budget = 0);
  // Searches from the network's current state. On success the network holds the solution
  // (no rollback), so it can be extended and solved again (online task insertion).
  // Throws LimitReached when a limit is hit.
  bool solve(network::Network& net);
  [[nodiscard]] const SearchStats& stats() const { return stats_; }
  // Writes one line per meta-value tried (search depth, meta-constraint, rank, what it does).
  void trace_to(std::FILE* out) { trace_ = out; }
  [[nodiscard]] const std::vector<std::unique_ptr<MetaConstraint>>& constraints() const { return constraints_; }
  [[nodiscard]] const LimitGuard& guard() const { return guard_; }

 private:
  // Decision levels, ascending, without 0 (the problem).
  using Levels = std::vector<uint32_t>;
  // One run from the network's state: backtracking, and with backjumps the complete rerun.
  bool solve_once(network::Network& net);
  // On failure `conflict` gets the node's conflict set (when backjumping).
  bool backtrack(network::Network& net, Levels& conflict);
  // Counts a failed node against the run's budget; throws when a restart is due.
  void count_failure();
  // True if the resolver was rejected at a node on the current path; `key` gets its key.
  bool refuted_above(const Resolver& resolver, std::optional<std::vector<int32_t>>& key) const;
  // Remembers the rejected resolver and those of its parts the network rejects too, adding
  // their keys to `learned` (the node's, forgotten when it returns).
  void learn_refutation(network::Network& net, const Resolver& resolver, std::vector<int32_t> key,
                        std::vector<std::vector<int32_t>>& learned);
  // Applies a resolver the network rejects at this node once more, with explanations on, and
  // returns the decisions behind the rejection.
  Levels explain_rejection(network::Network& net, const Resolver& resolver);
  // The decisions behind the network's failure at the value being tried (level depth_ + 1,
  // left out).
  [[nodiscard]] Levels rejection_levels(const network::Network& net) const;
  // Adds the levels that created the resolver's subjects to `into`.
  void add_subject_levels(const Resolver& resolver, Levels& into) const;
  static void merge(Levels& into, const Levels& more);

  std::vector<std::unique_ptr<MetaConstraint>> constraints_;
  LimitGuard guard_;
  SearchStats stats_;
  bool remember_refutations_;
  bool backjump_;
  uint64_t restart_unit_;
  bool serial_runs_;  // every fourth restart run plans the goals serially
  uint64_t first_run_budget_;  // failed nodes the first run may have (at least restart_unit_)
  uint64_t run_budget_ = 0;    // failed nodes the current run may have (0: unlimited)
  uint64_t run_failures_ = 0;
  uint64_t run_ = 0;           // the current run (0: the first)
  // Keys of the resolvers rejected at the nodes on the current path, with how many of those
  // nodes rejected each.
  std::map<std::vector<int32_t>, uint32_t> refuted_;
  // Per decision on the path (index = level - 1): the STN's constraint count and the
  // network's fluent count before it, mapping constraints and fluents to their decisions.
  std::vector<size_t> constraint_marks_;
  std::vector<size_t> fluent_marks_;
  size_t depth_ = 0;
  std::FILE* trace_ = nullptr;
};

}  // namespace sc::chimp::search
