#pragma once
// A read-only array of the compiled domain continued by one search's own elements. Indices
// below the domain's size read the domain's element, the others the search's, so an index
// means the same thing whichever part holds it, and the domain is never written: any number
// of searches can read one domain, each with its own continuation.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace sc::shop::engine {

template <class T>
class Overlay {
 public:
  explicit Overlay(const std::vector<T>& base) : base_(&base) {}

  [[nodiscard]] const T& operator[](uint32_t i) const {
    const size_t n = base_->size();
    return i < n ? (*base_)[i] : own_[i - n];
  }
  [[nodiscard]] size_t size() const { return base_->size() + own_.size(); }

  void push_back(T t) { own_.push_back(std::move(t)); }
  template <class It>
  void append(It first, It last) {
    own_.insert(own_.end(), first, last);
  }
  // Element `i` of the search's part (the part grows to hold it); `i` is never a domain index.
  void set(uint32_t i, T t) {
    const size_t at = i - base_->size();
    if (own_.size() <= at) own_.resize(at + 1);
    own_[at] = std::move(t);
  }
  // Drops the search's elements from index `n` on (never the domain's), keeping the capacity.
  void truncate(size_t n) { own_.resize(n - base_->size()); }
  void clear_own() { own_.clear(); }
  // The search's part, for moving out once the domain itself has been compiled through it.
  std::vector<T> take_own() { return std::move(own_); }

  // The index of an element held by either part.
  [[nodiscard]] uint32_t index_of(const T* p) const {
    const T* b = base_->data();
    const bool in_base = !std::less<const T*>{}(p, b) && std::less<const T*>{}(p, b + base_->size());
    return static_cast<uint32_t>(in_base ? p - b : static_cast<std::ptrdiff_t>(base_->size()) + (p - own_.data()));
  }

 private:
  const std::vector<T>* base_;
  std::vector<T> own_;
};

}  // namespace sc::shop::engine
