#pragma once
// Interchangeable precondition supports: HTN meta-values that differ only in which of two
// equivalent fluents supports one precondition lead to equivalent networks, so only the first
// of them is offered.
//
// Where it comes from: in the RACE domain, `assume_manipulation_pose`, `drive_robot`,
// `leave_manipulation_pose`, `!move_base_blind`, `!pick_up_object` and `!place_object` read
// `Connected(?plArea ?manArea ?preArea)` to relate a manipulation area to its
// pre-manipulation area, and each such pair serves two placing areas. The placing area is a
// variable nothing else in those schemas reads, so every expansion came in two copies, one
// per `Connected` fact, and a copy whose subtree failed was followed by the other copy's
// identical failing subtree (race-g8-s1, thesis configuration: two subtrees of 1 433
// meta-values each under one `assume_manipulation_pose`).
//
// Precondition k of a schema may have its supports merged when
//   1. its predicate is inert: no operator adds or deletes it, it is not a state variable and
//      no fluent resource usage names it (so no meta-constraint other than HTN looks at its
//      fluents, and they are never closed);
//   2. on the schema's own temporal network (defaults plus explicit relations, as the
//      expansion posts them) no constraint bounds the precondition's end from above relative
//      to another point: the expansion only pushes the end later.
// Two state fluents f, g of that predicate are interchangeable for k (at a node) when
//   3. their arguments are the same network variables at every position whose schema term is
//      not a variable local to the precondition (one that no other part of the schema
//      mentions: head, other preconditions, outputs, differences, integer constraints);
//   4. both starts are fixed at the same time, both ends have the same latest time and no
//      edge of the STN enters either end except from the origin.
// Why the two values are then equivalent: a fixed start acts like the origin, so constraints
// on it are bounds on the other points, the same for f and g; an end that only the origin
// bounds from above lies on no path between two other points except through the origin with
// the same weight, so the lower bounds an expansion puts on f's end bound the other points
// exactly as they would on g's end. The local variable binds nothing else. The networks
// below the two values are the same on every point and variable other than f's and g's ends
// (which differ only in earliest end, which no meta-constraint reads for such fluents: the
// HTN values test activity by earliest start and latest end), every later value offered in
// one is offered in the other, and by 2 (for every schema) that stays so below. Guess-ordering
// remembers the sets it guessed on, so the second subtree is a restriction of the first, never
// larger. So when the first value's subtree holds no plan, neither does the second's; when it
// does, the search never reaches the second. Dropping the second changes no first plan.
#include <optional>
#include <vector>

#include "chimp/meta/htn_schema.hpp"
#include "chimp/network/network.hpp"

namespace sc::chimp::meta {

class SupportSymmetry {
 public:
  SupportSymmetry(const CompiledDomain& domain, Time horizon);

  // Removes from `supports` (candidate fluents of precondition `k` of schema `schema`, in
  // creation order) every fluent interchangeable with an earlier one. Returns how many went.
  size_t merge(const network::Network& net, uint32_t schema, size_t k, std::vector<network::FluentId>& supports) const;

  // Precondition k of the schema qualifies (conditions 1 and 2), for tests and traces.
  [[nodiscard]] bool mergeable(uint32_t schema, size_t k) const {
    return schema < local_.size() && k < local_[schema].size() && local_[schema][k].qualifies;
  }

 private:
  struct Entry {
    bool qualifies = false;   // conditions 1 and 2
    std::vector<bool> local;  // per argument position: a variable local to the precondition
  };
  std::vector<std::vector<Entry>> local_;  // per schema, per precondition
};

}  // namespace sc::chimp::meta
