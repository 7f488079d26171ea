#pragma once
// The state-variable timelines of a solved network (plan::StateTimeline): for every
// (StateVariable P i v...) of the domain and every declared value v, the state fluents
// P(...) whose argument i is v (initial state and action effects alike), in earliest-start
// order, each with the actions that opened and closed it. Membership is the scheduler's
// (chimp/meta/state_variable_scheduler.hpp): a position beyond a fluent's arity reads as
// the padding constant. Variables without any fluent are left out.
#include <vector>

#include "chimp/model/domain.hpp"
#include "chimp/network/network.hpp"
#include "plan/plan.hpp"

namespace sc::chimp::search {

// `action_of[f]` is the index in the exported plan of action fluent f, or -1.
[[nodiscard]] std::vector<plan::StateTimeline> export_timelines(const network::Network& net, const Domain& domain,
                                                                const std::vector<int>& action_of);

}  // namespace sc::chimp::search
