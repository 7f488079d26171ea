#include "lisp/value.hpp"

namespace sc::lisp {

size_t HashTable::hash(Value key) const {
  switch (test) {
    case Test::Eq: return std::hash<uint64_t>{}(key.bits());
    case Test::Eql: return key.is_number() ? hash_equal(key) : std::hash<uint64_t>{}(key.bits());
    case Test::Equal: return hash_equal(key);
    case Test::Equalp: return hash_equalp(key);
  }
  return 0;
}

bool HashTable::same_key(Value a, Value b) const {
  switch (test) {
    case Test::Eq: return a == b;
    case Test::Eql: return eql(a, b);
    case Test::Equal: return equal(a, b);
    case Test::Equalp: return equalp(a, b);
  }
  return false;
}

const Value* HashTable::find(Value key) const {
  auto [first, last] = index.equal_range(hash(key));
  for (auto it = first; it != last; ++it)
    if (same_key(entries[it->second].key, key)) return &entries[it->second].value;
  return nullptr;
}

void HashTable::put(Value key, Value value) {
  size_t h = hash(key);
  auto [first, last] = index.equal_range(h);
  for (auto it = first; it != last; ++it) {
    if (same_key(entries[it->second].key, key)) {
      entries[it->second].value = value;
      return;
    }
  }
  index.emplace(h, static_cast<uint32_t>(entries.size()));
  entries.push_back({key, value, true});
  ++count;
}

bool HashTable::remove(Value key) {
  auto [first, last] = index.equal_range(hash(key));
  for (auto it = first; it != last; ++it) {
    if (same_key(entries[it->second].key, key)) {
      entries[it->second].live = false;
      index.erase(it);
      --count;
      return true;
    }
  }
  return false;
}

void HashTable::clear() {
  entries.clear();
  index.clear();
  count = 0;
}

}  // namespace sc::lisp
