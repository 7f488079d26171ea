#include <fmt/format.h>

#include <string>

#include "fuzz/input_scope.hpp"
#include "fuzz/inputs.hpp"
#include "fuzz/invariant.hpp"
#include "fuzz/plan_checks.hpp"
#include "plan/execution_model.hpp"
#include "plan/plan_reader.hpp"
#include "plan/postpass.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

void execution_model_input(std::string_view text) {
  const InputScope scope;
  const size_t split = text.find("\n%%\n");
  auto& sources = SourceManager::global();
  try {
    const plan::ExecutionModel model = plan::ExecutionModel::parse(sources.add("fuzz.model", std::string(text.substr(0, split))));
    if (split == std::string_view::npos) return;
    // As `shopchimp parallelize PLAN --model MODEL` does: a SHOP plan, grounded in the model,
    // scheduled serially and parallelised by its resources.
    const plan::Plan serial = plan::read_shop_plan(sources.add("fuzz.plan", std::string(text.substr(split + 4))));
    plan::Plan timed = serial;
    const int64_t serial_makespan = plan::schedule_serially(timed, model);
    expect_consistent_plan(timed, "schedule_serially");
    const plan::PostpassResult result = plan::parallelize(serial, model);
    expect_consistent_plan(result.plan, "parallelize");
    // Dropping precedences can only shorten the schedule of the same minimum durations.
    if (result.serial_makespan != serial_makespan || result.makespan > result.serial_makespan)
      throw InvariantBroken(fmt::format("serial makespan {} (schedule_serially {}), parallel {}", result.serial_makespan,
                                        serial_makespan, result.makespan));
  } catch (const Error&) {
  }
}

}  // namespace sc::fuzz
