#include "chimp/model/domain.hpp"

#include <algorithm>

namespace sc::chimp {

const LocalFluent* Schema::element(ElementRef ref) const {
  switch (ref.kind) {
    case ElementRef::Kind::Task: return nullptr;
    case ElementRef::Kind::Precondition: return &preconditions.at(ref.index);
    case ElementRef::Kind::Effect: return &effects.at(ref.index);
    case ElementRef::Kind::Subtask: return &subtasks.at(ref.index);
  }
  return nullptr;
}

bool Schema::has_explicit_constraint(ElementRef ref) const {
  return std::any_of(temporal.begin(), temporal.end(), [&](const TemporalConstraint& c) {
    return c.from == ref || c.to == ref;
  });
}

bool Domain::is_declared_predicate(SymbolId id) const {
  return id < declared_.size() && declared_[id];
}

std::optional<ResourceId> Domain::find_resource(SymbolId resource_name) const {
  for (size_t i = 0; i < resources.size(); ++i)
    if (resources[i].name == resource_name) return static_cast<ResourceId>(i);
  return std::nullopt;
}

namespace {
const std::vector<uint32_t>& lookup(const std::vector<std::vector<uint32_t>>& table,
                                    SymbolId task) {
  static const std::vector<uint32_t> kNone;
  return task < table.size() ? table[task] : kNone;
}

std::vector<std::vector<uint32_t>> by_task(const std::vector<Schema>& schemas, size_t symbols) {
  std::vector<std::vector<uint32_t>> table(symbols);
  for (size_t i = 0; i < schemas.size(); ++i)
    table.at(schemas[i].name()).push_back(static_cast<uint32_t>(i));
  return table;
}
}  // namespace

const std::vector<uint32_t>& Domain::operators_for(SymbolId task) const {
  return lookup(operators_by_task_, task);
}

const std::vector<uint32_t>& Domain::methods_for(SymbolId task) const {
  return lookup(methods_by_task_, task);
}

void Domain::index() {
  declared_.assign(symbols->size(), false);
  for (SymbolId id : predicate_symbols) declared_[id] = true;
  operators_by_task_ = by_task(operators, symbols->size());
  methods_by_task_ = by_task(methods, symbols->size());
}

}  // namespace sc::chimp
