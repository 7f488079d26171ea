#pragma once
// What one fuzz input may leave behind, released when the input ends: the source files it
// registered, the Lisp data it consed (a heap of its own, current on this thread) and its
// warnings (collected, not printed). Without it a campaign's resident set grows with every
// input (the process-wide SourceManager and Lisp heap keep everything). Declare it before
// anything that holds the input's data, so that it ends last.
#include "lisp/value.hpp"
#include "support/diagnostic.hpp"
#include "support/source.hpp"

namespace sc::fuzz {

class InputScope {
 public:
  InputScope() = default;
  InputScope(const InputScope&) = delete;
  InputScope& operator=(const InputScope&) = delete;

 private:
  // Most inputs cons little: start small, the heap doubles its blocks as needed.
  static constexpr size_t kFirstHeapBlock = size_t{16} << 10;
  SourceScope sources_;
  lisp::Heap heap_{kFirstHeapBlock};
  lisp::HeapScope heap_scope_{heap_};
  WarningCollector warnings_;
};

}  // namespace sc::fuzz
