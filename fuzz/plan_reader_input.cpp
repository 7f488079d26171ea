#include <string>
#include <vector>

#include "fuzz/input_scope.hpp"
#include "fuzz/inputs.hpp"
#include "fuzz/plan_checks.hpp"
#include "plan/ipc_reader.hpp"
#include "plan/json_reader.hpp"
#include "plan/plan_file.hpp"
#include "plan/plan_reader.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

namespace {

template <typename Read>
void read_one(const char* reader, Read read, std::vector<std::string>& read_back) {
  try {
    expect_consistent_plan(read(), reader, &read_back);
  } catch (const Error&) {
  }
}

}  // namespace

void plan_reader_input(std::string_view text) {
  const InputScope scope;
  const uint32_t file = SourceManager::global().add("fuzz.plan", std::string(text));
  std::vector<std::string> read_back;
  // The CLI's entry detects the format from the content; each reader also gets every input,
  // so that the fuzzer need not first find the detection's cue. Plan 2 reaches the readers
  // of files with several plans.
  read_one("read_plan_source", [&] { return plan::read_plan_source(file); }, read_back);
  read_one("read_shop_plan", [&] { return plan::read_shop_plan(file); }, read_back);
  read_one("read_shop_plan(2)", [&] { return plan::read_shop_plan(file, 2); }, read_back);
  read_one("read_json_plan", [&] { return plan::read_json_plan(file); }, read_back);
  read_one("read_json_plan(2)", [&] { return plan::read_json_plan(file, 2); }, read_back);
  read_one("read_ipc_plan", [&] { return plan::read_ipc_plan(file); }, read_back);
}

}  // namespace sc::fuzz
