#include "shop/engine/protections.hpp"

namespace sc::shop::engine {

size_t Protections::find(lisp::Value atom) const {
  for (size_t i = 0; i < list_.size(); ++i) {
    if (lisp::equal(list_[i].atom, atom)) return i;
  }
  return list_.size();
}

void Protections::add(lisp::Value atom) {
  const size_t i = find(atom);
  if (i < list_.size()) {
    trail_.push_back({Change::Counted, static_cast<uint32_t>(i), list_[i]});
    ++list_[i].count;
    return;
  }
  list_.insert(list_.begin(), {atom, 1});
  trail_.push_back({Change::Inserted, 0, {}});
}

void Protections::remove(lisp::Value atom) {
  const size_t i = find(atom);
  if (i == list_.size()) return;
  const auto at = static_cast<std::ptrdiff_t>(i);
  if (list_[i].count == 1) {
    trail_.push_back({Change::Erased, static_cast<uint32_t>(i), list_[i]});
    list_.erase(list_.begin() + at);
  } else {
    trail_.push_back({Change::Counted, static_cast<uint32_t>(i), list_[i]});
    --list_[i].count;
  }
}

void Protections::undo_to(size_t mark) {
  while (trail_.size() > mark) {
    const Change c = trail_.back();
    trail_.pop_back();
    const auto at = static_cast<std::ptrdiff_t>(c.index);
    switch (c.kind) {
      case Change::Counted:
        list_[c.index] = c.old;
        break;
      case Change::Inserted:
        list_.erase(list_.begin());
        break;
      case Change::Erased:
        list_.insert(list_.begin() + at, c.old);
        break;
    }
  }
}

}  // namespace sc::shop::engine
