#pragma once
// A planner context: the symbol table, the source texts and a Lisp heap that belong together.
// Symbol ids and source locations mean something only in the context that made them, so a
// domain is loaded, compiled and planned inside one context; a program may hold any number.
// Dropping a context frees its names, texts and conses (a long-running program that loads a
// new domain for every task keeps nothing of it). Without a ContextScope a thread works in
// the process's default context (the CLI's), whose parts are SymbolTable::global(),
// SourceManager::global() and Heap::global() as they were before contexts.
#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::lisp {

class Context {
 public:
  // `first_heap_block`: the heap's first block (it doubles up to 2 MiB).
  explicit Context(size_t first_heap_block = size_t{64} << 10) : heap_(first_heap_block) {}
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  SymbolTable& symbols() { return symbols_; }
  SourceManager& sources() { return sources_; }
  // For one thread at a time: another thread working in the context brings its own heap.
  Heap& heap() { return heap_; }

 private:
  SymbolTable symbols_;
  SourceManager sources_;
  Heap heap_;  // declared last: destroyed first
};

// Makes `context` the calling thread's until the scope ends: its symbols, its sources, and its
// heap or `heap` (a second thread in the same context conses in a heap of its own). Scopes
// nest; the previous context is back when one ends.
class ContextScope {
 public:
  explicit ContextScope(Context& context) : ContextScope(context, context.heap()) {}
  ContextScope(Context& context, Heap& heap) : symbols_(context.symbols()), sources_(context.sources()), heap_(heap) {}
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  SymbolTableScope symbols_;
  SourceManagerScope sources_;
  HeapScope heap_;
};

}  // namespace sc::lisp
