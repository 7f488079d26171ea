#include "shop/engine/state.hpp"

#include "shop/engine/bindings.hpp"

#include <algorithm>

namespace sc::shop::engine {

namespace {

size_t mix(size_t seed, size_t h) { return seed ^ (h + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2)); }

size_t hash_atom(SymbolId predicate, const Value* args, uint32_t arity, bool by_equalp) {
  size_t h = std::hash<uint32_t>{}(predicate);
  for (uint32_t i = 0; i < arity; ++i) h = mix(h, by_equalp ? lisp::hash_equalp(args[i]) : lisp::hash_equal(args[i]));
  return h;
}

bool same_args(const Value* a, const Value* b, uint32_t arity, bool by_equalp) {
  for (uint32_t i = 0; i < arity; ++i) {
    if (!(by_equalp ? lisp::equalp(a[i], b[i]) : same_datum(a[i], b[i]))) return false;
  }
  return true;
}

}  // namespace

size_t WorldState::ChainKeyHash::operator()(const ChainKey& k) const {
  return mix(mix(std::hash<uint32_t>{}(k.predicate), k.position), lisp::hash_equal(k.value));
}
bool WorldState::ChainKeyEq::operator()(const ChainKey& a, const ChainKey& b) const {
  return a.predicate == b.predicate && a.position == b.position && same_datum(a.value, b.value);
}

uint32_t WorldState::find_record(SymbolId predicate, const Value* args, uint32_t arity) const {
  auto [lo, hi] = by_equal_.equal_range(hash_atom(predicate, args, arity, false));
  for (auto it = lo; it != hi; ++it) {
    const AtomRecord& r = records_[it->second];
    if (r.predicate == predicate && r.arity == arity && same_args(&args_[r.args_begin], args, arity, false)) {
      return it->second;
    }
  }
  return kNone;
}

uint32_t WorldState::chain_index(SymbolId predicate, uint32_t position, Value value) {
  if (position == kNone) {
    auto [it, fresh] = predicate_chain_.try_emplace(predicate, static_cast<uint32_t>(chains_.size()));
    if (fresh) chains_.push_back(Chain{kNone, kNone, 0, 0});
    return it->second;
  }
  auto [it, fresh] = arg_chain_.try_emplace(ChainKey{predicate, position, value}, static_cast<uint32_t>(chains_.size()));
  if (fresh) chains_.push_back(Chain{kNone, kNone, 0, position + 1});
  return it->second;
}

uint32_t WorldState::intern_record(SymbolId predicate, const Value* args, uint32_t arity) {
  uint32_t found = find_record(predicate, args, arity);
  if (found != kNone) return found;
  auto id = static_cast<uint32_t>(records_.size());
  AtomRecord r{predicate, static_cast<uint32_t>(args_.size()), arity, false,
               static_cast<uint32_t>(links_.size()), static_cast<uint32_t>(chain_of_.size())};
  args_.insert(args_.end(), args, args + arity);
  chain_of_.push_back(chain_index(predicate, kNone, Value()));
  for (uint32_t i = 0; i < arity; ++i) chain_of_.push_back(chain_index(predicate, i, args[i]));
  links_.resize(links_.size() + 2 * (arity + 1), kNone);
  records_.push_back(r);
  by_equal_.emplace(hash_atom(predicate, args, arity, false), id);
  by_equalp_.emplace(hash_atom(predicate, args, arity, true), id);
  return id;
}

void WorldState::link_front(uint32_t id) {
  AtomRecord& r = records_[id];
  for (uint32_t k = 0; k <= r.arity; ++k) {
    Chain& c = chains_[chain_of_[r.chains_begin + k]];
    uint32_t* link = &links_[r.links_begin + 2 * k];
    link[0] = kNone;
    link[1] = c.head;
    if (c.head != kNone) links_[records_[c.head].links_begin + 2 * k + 0] = id;
    else c.tail = id;
    c.head = id;
    ++c.size;
  }
  r.present = true;
}

void WorldState::unlink(uint32_t id) {
  AtomRecord& r = records_[id];
  for (uint32_t k = 0; k <= r.arity; ++k) {
    Chain& c = chains_[chain_of_[r.chains_begin + k]];
    uint32_t prev = links_[r.links_begin + 2 * k];
    uint32_t next = links_[r.links_begin + 2 * k + 1];
    if (prev != kNone) links_[records_[prev].links_begin + 2 * k + 1] = next;
    else c.head = next;
    if (next != kNone) links_[records_[next].links_begin + 2 * k] = prev;
    else c.tail = prev;
    --c.size;
  }
  r.present = false;
}

bool WorldState::insert(SymbolId predicate, const Value* args, uint32_t arity) {
  // pushnew :test equalp -- an equalp atom already present blocks the insertion.
  auto [lo, hi] = by_equalp_.equal_range(hash_atom(predicate, args, arity, true));
  for (auto it = lo; it != hi; ++it) {
    const AtomRecord& r = records_[it->second];
    if (r.present && r.predicate == predicate && r.arity == arity &&
        same_args(&args_[r.args_begin], args, arity, true)) {
      return false;
    }
  }
  uint32_t id = intern_record(predicate, args, arity);
  link_front(id);
  trail_.push_back({id, true});
  return true;
}

bool WorldState::remove(SymbolId predicate, const Value* args, uint32_t arity) {
  uint32_t id = find_present(predicate, args, arity);
  if (id == kNone) return false;
  unlink(id);
  trail_.push_back({id, false});
  return true;
}

uint32_t WorldState::find_present(SymbolId predicate, const Value* args, uint32_t arity) const {
  uint32_t id = find_record(predicate, args, arity);
  return (id != kNone && records_[id].present) ? id : kNone;
}

void WorldState::undo_to(size_t mark) {
  while (trail_.size() > mark) {
    Change c = trail_.back();
    trail_.pop_back();
    if (c.added) unlink(c.record);
    else link_front(c.record);  // an undone delete comes back at the FRONT (SHOP3 retract)
  }
}

const Chain* WorldState::predicate_chain(SymbolId predicate) const {
  auto it = predicate_chain_.find(predicate);
  return it == predicate_chain_.end() ? nullptr : &chains_[it->second];
}

const Chain* WorldState::best_chain(SymbolId predicate, uint32_t arity, const Value* values,
                                    const bool* bound) const {
  const Chain* best = predicate_chain(predicate);
  if (best == nullptr) return nullptr;
  for (uint32_t i = 0; i < arity && best->size > 4; ++i) {
    if (!bound[i]) continue;
    auto it = arg_chain_.find(ChainKey{predicate, i, values[i]});
    if (it == arg_chain_.end()) return nullptr;
    const Chain* c = &chains_[it->second];
    if (c->size < best->size) best = c;
  }
  return best;
}

std::vector<Value> WorldState::atoms_of(SymbolId predicate) const {
  std::vector<Value> out;
  const Chain* c = predicate_chain(predicate);
  if (c == nullptr) return out;
  for (uint32_t r = c->head; r != kNone; r = next_in(c, r)) {
    const AtomRecord& rec = records_[r];
    std::vector<Value> items{Value::symbol(predicate)};
    items.insert(items.end(), args(r), args(r) + rec.arity);
    out.push_back(lisp::list_from(items));
  }
  return out;
}

std::vector<SymbolId> WorldState::predicates() const {
  std::vector<SymbolId> out;
  for (const auto& [p, chain] : predicate_chain_) {
    if (chains_[chain].size > 0) out.push_back(p);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sc::shop::engine
