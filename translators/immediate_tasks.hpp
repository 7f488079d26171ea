#pragma once
// SHOP2's (:immediate t) makes t the next step once it may be done: nothing else runs
// between the step before it (or its method's reduction) and t. In the default order a CHIMP
// plan follows each ordered task list, but where tasks run beside each other (an :unordered
// list of two or more tasks, also the problem's), CHIMP may place another task's steps
// between them. Those :immediate tasks are not kept, and are reported (docs/translation.md,
// "Order").
#include <vector>

#include "shop/model/domain.hpp"
#include "support/source.hpp"

namespace sc::translators {

struct ImmediateTask {
  lisp::Value task;  // (name args...)
  SourceLoc loc;
};

// The :immediate tasks of the methods whose task may run beside another task, and those of
// the problem's list that run beside another.
std::vector<ImmediateTask> interleaved_immediate_tasks(const shop::Domain& domain, const shop::Problem& problem);

}  // namespace sc::translators
