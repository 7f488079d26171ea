#include "chimp/symbolic/symbolic_network.hpp"

#include <bit>
#include <stdexcept>

namespace sc::chimp {

namespace {
constexpr size_t kBits = 64;
}

SymbolicNetwork::SymbolicNetwork(size_t universe)
    : universe_(universe), width_((universe + kBits - 1) / kBits) {
  if (universe == 0) throw std::invalid_argument("symbolic network needs at least one symbol");
}

VarId SymbolicNetwork::add_variable() {
  const auto x = static_cast<VarId>(variables_++);
  domains_.resize(variables_ * width_, ~Word{0});
  if (const size_t tail = universe_ % kBits; tail != 0) {
    words(x)[width_ - 1] = (Word{1} << tail) - 1;
  }
  incident_.emplace_back();
  queued_.push_back(0);
  return x;
}

std::optional<VarId> SymbolicNetwork::add_variable(std::span<const SymbolId> values) {
  if (values.empty()) return std::nullopt;
  const std::vector<Word> mask = mask_of(values);
  const VarId x = add_variable();
  std::copy(mask.begin(), mask.end(), words(x));
  return x;
}

void SymbolicNetwork::check_variable(VarId x) const {
  if (x >= variables_) throw std::out_of_range("symbolic variable does not exist");
}

std::vector<SymbolicNetwork::Word> SymbolicNetwork::mask_of(
    std::span<const SymbolId> values) const {
  std::vector<Word> mask(width_, 0);
  for (const SymbolId v : values) {
    if (v >= universe_) throw std::out_of_range("symbol id outside the network's universe");
    mask[v / kBits] |= Word{1} << (v % kBits);
  }
  return mask;
}

bool SymbolicNetwork::intersect(VarId x, const Word* mask) {
  Word* w = words(x);
  bool changed = false;
  bool empty = true;
  for (size_t i = 0; i < width_; ++i) {
    const Word next = w[i] & mask[i];
    if (next != w[i]) {
      trail_.push_back({size_t{x} * width_ + i, w[i]});
      ++stats_.word_updates;
      w[i] = next;
      changed = true;
    }
    empty = empty && next == 0;
  }
  if (empty) return false;
  if (changed && !queued_[x]) {
    queued_[x] = 1;
    queue_.push_back(x);
  }
  return true;
}

bool SymbolicNetwork::remove_value(VarId x, SymbolId value) {
  Word* w = words(x);
  const size_t i = value / kBits;
  const Word bit = Word{1} << (value % kBits);
  if ((w[i] & bit) == 0) return true;
  trail_.push_back({size_t{x} * width_ + i, w[i]});
  ++stats_.word_updates;
  w[i] &= ~bit;
  if (domain_size(x) == 0) return false;
  if (!queued_[x]) {
    queued_[x] = 1;
    queue_.push_back(x);
  }
  return true;
}

std::optional<SymbolId> SymbolicNetwork::single_value(VarId x) const {
  const Word* w = words(x);
  std::optional<SymbolId> found;
  for (size_t i = 0; i < width_; ++i) {
    if (w[i] == 0) continue;
    if (found || std::popcount(w[i]) != 1) return std::nullopt;
    found = static_cast<SymbolId>(i * kBits + static_cast<size_t>(std::countr_zero(w[i])));
  }
  return found;
}

bool SymbolicNetwork::revise(const Constraint& c) {
  ++stats_.revisions;
  if (c.kind == Kind::Equal) return intersect(c.y, words(c.x)) && intersect(c.x, words(c.y));
  if (const auto v = single_value(c.x); v && !remove_value(c.y, *v)) return false;
  if (const auto v = single_value(c.y); v && !remove_value(c.x, *v)) return false;
  return true;
}

bool SymbolicNetwork::propagate() {
  for (size_t head = 0; head < queue_.size(); ++head) {
    const VarId x = queue_[head];
    queued_[x] = 0;
    for (const Incidence& inc : incident_[x]) {
      if (!revise(constraints_[inc.constraint])) return false;
    }
  }
  return true;
}

bool SymbolicNetwork::finish(bool ok, const Checkpoint& before) {
  ok = ok && propagate();
  for (const VarId x : queue_) queued_[x] = 0;
  queue_.clear();
  if (!ok) {
    rollback(before);
    ++stats_.failures;
    return false;
  }
  ++stats_.constraints_added;
  return true;
}

void SymbolicNetwork::add_incidence(uint32_t constraint) {
  const Constraint& c = constraints_[constraint];
  incident_[c.x].push_back({constraint, c.y});
  incident_[c.y].push_back({constraint, c.x});
}

bool SymbolicNetwork::add_equal(VarId x, VarId y) { return add_binary(Kind::Equal, x, y); }

bool SymbolicNetwork::add_different(VarId x, VarId y) {
  return add_binary(Kind::Different, x, y);
}

bool SymbolicNetwork::add_binary(Kind kind, VarId x, VarId y) {
  check_variable(x);
  check_variable(y);
  const Checkpoint before = checkpoint();
  // x = x always holds and x != x never does; neither needs storing.
  if (x == y) return finish(kind == Kind::Equal, before);
  constraints_.push_back({kind, x, y});
  add_incidence(static_cast<uint32_t>(constraints_.size() - 1));
  return finish(revise(constraints_.back()), before);
}

bool SymbolicNetwork::restrict_to(VarId x, std::span<const SymbolId> values) {
  check_variable(x);
  const std::vector<Word> mask = mask_of(values);
  const Checkpoint before = checkpoint();
  return finish(intersect(x, mask.data()), before);
}

bool SymbolicNetwork::exclude(VarId x, std::span<const SymbolId> values) {
  check_variable(x);
  std::vector<Word> mask = mask_of(values);
  for (Word& w : mask) w = ~w;
  const Checkpoint before = checkpoint();
  return finish(intersect(x, mask.data()), before);
}

bool SymbolicNetwork::contains(VarId x, SymbolId value) const {
  check_variable(x);
  if (value >= universe_) return false;
  return ((words(x)[value / kBits] >> (value % kBits)) & 1u) != 0;
}

size_t SymbolicNetwork::domain_size(VarId x) const {
  check_variable(x);
  size_t n = 0;
  for (size_t i = 0; i < width_; ++i) n += static_cast<size_t>(std::popcount(words(x)[i]));
  return n;
}

std::optional<SymbolId> SymbolicNetwork::value(VarId x) const {
  check_variable(x);
  return single_value(x);
}

std::vector<SymbolId> SymbolicNetwork::values(VarId x) const {
  check_variable(x);
  std::vector<SymbolId> result;
  const Word* w = words(x);
  for (size_t i = 0; i < width_; ++i) {
    for (Word bits = w[i]; bits != 0; bits &= bits - 1) {
      result.push_back(static_cast<SymbolId>(i * kBits + static_cast<size_t>(std::countr_zero(bits))));
    }
  }
  return result;
}

SymbolicNetwork::Checkpoint SymbolicNetwork::checkpoint() const {
  return {trail_.size(), constraints_.size(), variables_};
}

void SymbolicNetwork::rollback(const Checkpoint& cp) {
  if (cp.trail > trail_.size() || cp.constraints > constraints_.size() ||
      cp.variables > variables_) {
    throw std::logic_error("symbolic rollback to a checkpoint not in the current history");
  }
  ++stats_.rollbacks;
  while (trail_.size() > cp.trail) {
    domains_[trail_.back().word] = trail_.back().old_value;
    trail_.pop_back();
  }
  while (constraints_.size() > cp.constraints) {
    const Constraint& c = constraints_.back();
    incident_[c.x].pop_back();
    incident_[c.y].pop_back();
    constraints_.pop_back();
  }
  variables_ = cp.variables;
  domains_.resize(variables_ * width_);
  incident_.resize(variables_);
  queued_.resize(variables_);
}

}  // namespace sc::chimp
