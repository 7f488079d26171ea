#include "fuzz/fresh_interpreter.hpp"

#include "lisp/value.hpp"

namespace sc::fuzz {

std::unique_ptr<lisp::Interpreter> fresh_interpreter() {
  static lisp::Heap heap;
  static const std::unique_ptr<const lisp::Interpreter> prototype = [] {
    const lisp::HeapScope scope(heap);
    return std::make_unique<const lisp::Interpreter>();
  }();
  return prototype->fork();
}

}  // namespace sc::fuzz
