#pragma once
// The IPC 2020 HTN plan format, as read by the competition's verifier (pandaPIparser -v):
//   ==>
//   <id> <primitive name> <args>          one line per action, in plan order
//   root <ids of the top-level tasks>
//   <id> <task name> <args> -> <method> <child ids>   one line per compound task
//   <==
// Actions are numbered 0..n-1 in plan order; compound tasks follow in depth-first order
// from the roots. Leading '!' of operator names are removed.
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

struct IpcOptions {
  // SHOP's internal "!!" operators are bookkeeping, not HDDL actions: leave them out of the
  // action list and of their parents' child lists.
  bool drop_internal_operators = true;
  // Lower-case every name (SHOP upper-cases symbols; HDDL domains are usually lower case).
  bool lowercase = false;
};

// Throws sc::Error for inconsistent plans and for compound tasks without a method name.
std::string ipc_plan(const Plan& plan, const IpcOptions& options = {});

}  // namespace sc::plan
