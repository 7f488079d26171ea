#include "fuzz/plan_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <utility>

#include "fuzz/invariant.hpp"
#include "plan/check.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/json_reader.hpp"
#include "plan/json_writer.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

namespace {

// The JSON reader does not read the tree back, so the first write may hold more than the
// second; from the second on, writing and reading is a fixed point.
std::string json_read_back(const std::string& json, const char* reader) {
  try {
    return plan::plan_json(plan::read_json_plan(SourceManager::global().add("fuzz-read-back.json", json)));
  } catch (const Error& e) {
    throw InvariantBroken(fmt::format("the JSON written for a plan read by {} does not read back: {}\n{}", reader, e.what(), json));
  }
}

}  // namespace

void expect_consistent_plan(const plan::Plan& plan, const char* reader, std::vector<std::string>* read_back) {
  std::string json;
  try {
    json = plan::plan_json(plan);  // runs check_plan first
  } catch (const Error& e) {
    throw InvariantBroken(fmt::format("{} returned an inconsistent plan: {}", reader, e.what()));
  }
  if (read_back == nullptr || std::find(read_back->begin(), read_back->end(), json) == read_back->end()) {
    const std::string second = json_read_back(json, reader);
    const std::string third = json_read_back(second, reader);
    if (second != third) throw InvariantBroken(fmt::format("JSON of a plan read by {} changes when read back:\n{}\n{}", reader, second, third));
    if (read_back != nullptr) read_back->push_back(std::move(json));
  }
  try {
    (void)plan::ipc_plan(plan);
  } catch (const Error&) {
    // A plan without method names has no IPC form: refusing it is the writer's contract.
  }
}

}  // namespace sc::fuzz
