// The library API's plan calls: execution models, the resource-only post-pass, reading and
// writing plans.
#include "api/boundary.hpp"
#include "api/execution_model_impl.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/json_writer.hpp"
#include "plan/plan_file.hpp"
#include "plan/plan_text.hpp"
#include "plan/postpass.hpp"
#include "support/output_file.hpp"

#include <unistd.h>

#include <fstream>

namespace shopchimp {

using sc::api::at_boundary;

ExecutionModel::ExecutionModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ExecutionModel::~ExecutionModel() = default;
ExecutionModel::ExecutionModel(ExecutionModel&&) noexcept = default;
ExecutionModel& ExecutionModel::operator=(ExecutionModel&&) noexcept = default;

ExecutionModel ExecutionModel::load_file(const std::string& path) {
  return at_boundary([&] { return ExecutionModel(std::make_unique<Impl>(Impl{sc::plan::ExecutionModel::load(path)})); });
}

ExecutionModel ExecutionModel::parse(const std::string& name, const std::string& text) {
  return at_boundary([&] {
    const uint32_t file = sc::SourceManager::global().add(name, text);
    return ExecutionModel(std::make_unique<Impl>(Impl{sc::plan::ExecutionModel::parse(file)}));
  });
}

const std::string& ExecutionModel::time_unit() const { return impl_->model.time_unit(); }

Postpass parallelize(const Plan& serial, const ExecutionModel& model) {
  return at_boundary([&] {
    sc::plan::PostpassResult r = sc::plan::parallelize(serial, model.impl().model);
    return Postpass{std::move(r.plan), r.serial_makespan, r.makespan};
  });
}

Plan read_plan_file(const std::string& path, size_t which) {
  return at_boundary([&] { return sc::plan::load_plan_file(path, which); });
}

Plan read_plan_text(const std::string& name, const std::string& text, size_t which) {
  return at_boundary([&] { return sc::plan::read_plan_source(sc::SourceManager::global().add(name, text), which); });
}

std::string plan_to_json(const Plan& plan) {
  return at_boundary([&] { return sc::plan::plan_json(plan); });
}

std::string plan_to_ipc(const Plan& plan) {
  return at_boundary([&] { return sc::plan::ipc_plan(plan); });
}

std::string plan_to_text(const Plan& plan) {
  std::string out;
  for (const Action& a : plan.actions) out += sc::plan::action_text(a) + "\n";
  return out;
}

void write_text_file(const std::string& path, const std::string& text) {
  at_boundary([&] { sc::write_file(path, text); });
}

long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

}  // namespace shopchimp
