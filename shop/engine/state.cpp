#include "shop/engine/state.hpp"

#include <algorithm>
#include <cstring>

#include "shop/engine/bindings.hpp"

namespace sc::shop::engine {

namespace {

// An atom's share of a state fingerprint: its hash spread over all 64 bits (splitmix64's
// finaliser), so that a sum of shares rarely collides.
uint64_t atom_share(size_t hash) {
  uint64_t x = hash + 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Its share of fingerprint(): 0 for an internal (%name) predicate.
uint64_t fingerprint_part(SymbolId predicate, size_t hash) {
  const std::string& name = lisp::SymbolTable::global().name(predicate);
  if (!name.empty() && name[0] == '%') return 0;
  return atom_share(hash);
}

size_t mix(size_t seed, size_t h) { return seed ^ (h + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2)); }

// A hash consistent with equalp. Numbers are equalp when their values are equal as long
// doubles (lisp::equalp): hash that value, rounded to a double, by its bits (cheaper than
// lisp::hash_equalp's std::hash<long double>). Symbols hash by identity.
size_t hash_equalp_arg(Value v) {
  long double x;
  if (v.is_symbol()) return std::hash<uint64_t>{}(v.bits());
  if (v.is_fixnum()) x = static_cast<long double>(v.as_fixnum());
  else if (v.is_single()) x = v.as_single();
  else if (v.is_kind(lisp::Kind::Double)) x = lisp::as_double(v);
  else if (v.is_kind(lisp::Kind::Ratio)) x = static_cast<long double>(lisp::as_ratio(v).num) / static_cast<long double>(lisp::as_ratio(v).den);
  else if (v.is_kind(lisp::Kind::Bignum)) x = static_cast<long double>(lisp::integer_value(v));
  else return lisp::hash_equalp(v);
  auto d = static_cast<double>(x);
  if (d == 0) d = 0;  // -0.0 is equalp to 0
  uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  return std::hash<uint64_t>{}(bits ^ 0x5bd1e995u);
}

// By equalp, so that equal atoms (which are also equalp) hash alike too.
size_t hash_atom(SymbolId predicate, const Value* args, uint32_t arity) {
  size_t h = std::hash<uint32_t>{}(predicate);
  for (uint32_t i = 0; i < arity; ++i) h = mix(h, hash_equalp_arg(args[i]));
  return h;
}

bool same_args(const Value* a, const Value* b, uint32_t arity, bool by_equalp) {
  for (uint32_t i = 0; i < arity; ++i) {
    if (!(by_equalp ? lisp::equalp(a[i], b[i]) : same_datum(a[i], b[i]))) return false;
  }
  return true;
}

size_t chain_hash(SymbolId predicate, uint32_t position, Value value) {
  size_t h = mix(std::hash<uint32_t>{}(predicate), position);
  return position == kNone ? h : mix(h, lisp::hash_equal(value));
}

}  // namespace

void WorldState::clear() {
  // Records and chains stay interned (an atom seen by an earlier plan is linked again
  // without being hashed into new chains); only their membership is emptied.
  for (AtomRecord& r : records_) r.present = false;
  fingerprint_ = 0;
  full_fingerprint_ = 0;
  for (Chain& c : chains_) {
    c.head = c.tail = kNone;
    c.size = 0;
  }
  trail_.clear();
}

uint32_t WorldState::find_record(SymbolId predicate, const Value* args, uint32_t arity, size_t hash) const {
  return record_table_.find(hash, [&](uint32_t id) {
    const AtomRecord& r = records_[id];
    return r.hash == hash && r.predicate == predicate && r.arity == arity &&
           same_args(args_.data() + r.args_begin, args, arity, false);
  });
}

uint32_t WorldState::find_chain(SymbolId predicate, uint32_t position, Value value, size_t hash) const {
  return chain_table_.find(hash, [&](uint32_t id) {
    const Chain& c = chains_[id];
    return c.hash == hash && c.predicate == predicate && c.position == position &&
           (position == kNone || same_datum(c.value, value));
  });
}

uint32_t WorldState::chain_index(SymbolId predicate, uint32_t position, Value value) {
  size_t h = chain_hash(predicate, position, value);
  uint32_t found = find_chain(predicate, position, value, h);
  if (found != kNone) return found;
  auto id = static_cast<uint32_t>(chains_.size());
  chains_.push_back(Chain{kNone, kNone, 0, position == kNone ? 0 : position + 1, predicate, position, value, h});
  chain_table_.add(id, h, [this](uint32_t c) { return chains_[c].hash; });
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
  fingerprint_ += r.fingerprint_part;
  full_fingerprint_ += r.share;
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
  fingerprint_ -= r.fingerprint_part;
  full_fingerprint_ -= r.share;
}

bool WorldState::insert(SymbolId predicate, const Value* args, uint32_t arity) {
  // pushnew :test equalp -- an equalp atom already present blocks the insertion; an equal
  // record that is absent is linked again.
  const size_t h = hash_atom(predicate, args, arity);
  uint32_t absent_equal = kNone;
  const uint32_t blocking = record_table_.find(h, [&](uint32_t id) {
    const AtomRecord& r = records_[id];
    if (r.hash != h || r.predicate != predicate || r.arity != arity) return false;
    const Value* have = args_.data() + r.args_begin;
    if (r.present) return same_args(have, args, arity, true);
    if (absent_equal == kNone && same_args(have, args, arity, false)) absent_equal = id;
    return false;
  });
  if (blocking != kNone) return false;
  uint32_t id = absent_equal;
  if (id == kNone) {
    id = static_cast<uint32_t>(records_.size());
    AtomRecord r{predicate, static_cast<uint32_t>(args_.size()), arity, false,
                 static_cast<uint32_t>(links_.size()), static_cast<uint32_t>(chain_of_.size()), h};
    args_.insert(args_.end(), args, args + arity);
    chain_of_.push_back(chain_index(predicate, kNone, Value()));
    for (uint32_t i = 0; i < arity; ++i) chain_of_.push_back(chain_index(predicate, i, args[i]));
    links_.resize(links_.size() + 2 * (arity + 1), kNone);
    r.fingerprint_part = fingerprint_part(predicate, h);
    r.share = atom_share(h);
    records_.push_back(r);
    record_table_.add(id, h, [this](uint32_t rec) { return records_[rec].hash; });
  }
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
  uint32_t id = find_record(predicate, args, arity, hash_atom(predicate, args, arity));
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
  uint32_t c = find_chain(predicate, kNone, Value(), chain_hash(predicate, kNone, Value()));
  return c == kNone ? nullptr : &chains_[c];
}

const Chain* WorldState::best_chain(SymbolId predicate, uint32_t arity, const Value* values,
                                    const bool* bound) const {
  const Chain* best = predicate_chain(predicate);
  if (best == nullptr) return nullptr;
  for (uint32_t i = 0; i < arity && best->size > 4; ++i) {
    if (!bound[i]) continue;
    uint32_t id = find_chain(predicate, i, values[i], chain_hash(predicate, i, values[i]));
    if (id == kNone) return nullptr;
    const Chain* c = &chains_[id];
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
    if (rec.datum.is_nil()) {
      Value list = lisp::NIL;
      for (uint32_t i = rec.arity; i-- > 0;) list = lisp::Heap::global().cons(args(r)[i], list);
      rec.datum = lisp::Heap::global().cons(Value::symbol(predicate), list);
    }
    out.push_back(rec.datum);
  }
  return out;
}

std::vector<SymbolId> WorldState::predicates() const {
  std::vector<SymbolId> out;
  for (const Chain& c : chains_) {
    if (c.position == kNone && c.size > 0) out.push_back(c.predicate);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace sc::shop::engine
