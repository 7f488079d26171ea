#pragma once
// Reads a plan in any format shopchimp writes, recognised by its content: JSON
// (plan/json_reader.hpp, SHOP and CHIMP plans), the IPC 2020 HTN format
// (plan/ipc_reader.hpp, a line "==>"), else SHOP's text and Lisp layouts
// (plan/plan_reader.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "plan/plan.hpp"

namespace sc::plan {

enum class PlanFormat { Json, Ipc, Shop };

// Loads the file (sc::Error if it cannot be read) and reads plan `which` (from 1) of it.
Plan load_plan_file(const std::string& path, size_t which = 1, PlanFormat* format = nullptr);
// The same for a file registered in SourceManager::global() (text given by a library caller).
Plan read_plan_source(uint32_t file, size_t which = 1, PlanFormat* format = nullptr);

}  // namespace sc::plan
