#pragma once
// Reads a plan in the IPC 2020 HTN format (see ipc_writer.hpp), e.g. the verified plans of
// the IPC oracle, into the plan model: actions in listed order, one tree node per compound
// task and per action (compound tasks numbered depth-first from the roots, so root tasks keep
// the order of the root line). Ids may be any distinct non-negative integers. Lines before
// "==>" and after "<==" are ignored (planners print statistics there).
#include <cstdint>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

// A file registered in SourceManager::global(); sc::Error at the offending token.
Plan read_ipc_plan(uint32_t file);
Plan load_ipc_plan(const std::string& path);

}  // namespace sc::plan
