#pragma once
// Internal: compiles forms of the Lisp subset into Node trees (see compiled.hpp). One
// Compiler compiles one top-level form or CompiledForm; nested lambdas get nested scopes.
#include <functional>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "lisp/interpreter_state.hpp"

namespace sc::lisp {

// How a variable reference was resolved.
struct VarRef {
  enum class Kind : uint8_t { Local, Captured, Shop, CapturedShop, Global };
  Kind kind = Kind::Global;
  const VarInfo* var = nullptr;  // Local
  uint32_t index = 0;            // Captured / CapturedShop: capture index; Shop: slot
  SymbolId name = 0;
};

class Compiler {
 public:
  // `resolver` maps SHOP variables to slots (null outside SHOP expressions).
  Compiler(State& st, const SlotResolver* resolver, Code& top);

  NodePtr form(Value form, SourceLoc loc);
  // Implicit PROGN over a list of forms (declarations and, with `doc`, a docstring skipped).
  NodePtr body(Value forms, SourceLoc loc, bool skip_doc = false);
  std::vector<NodePtr> forms(Value list, SourceLoc loc);
  // Compiles a lambda; the returned node creates the closure at run time.
  NodePtr lambda(SymbolId name, Value lambda_list, Value body_forms, SourceLoc loc, bool named_block);
  // A datum under QUOTE: a constant, or a template that substitutes SHOP slots.
  NodePtr quoted(Value datum, SourceLoc loc);

  // ---- scopes (used by the special-form compilers)
  const VarInfo* new_var(SymbolId name);  // allocated in the current lambda's frame
  void bind_visible(SymbolId name, const VarInfo* var) { scope_->visible.emplace_back(name, var); }
  size_t visible_mark() const { return scope_->visible.size(); }
  void restore_visible(size_t mark) { scope_->visible.resize(mark); }
  VarRef resolve(SymbolId name);
  VarRef resolve_var(const VarInfo* var);  // a specific variable, possibly of an outer lambda
  NodePtr ref_node(const VarRef& r, SourceLoc loc);
  NodePtr set_node(const VarRef& r, NodePtr value, SourceLoc loc);
  const BlockTag* push_block(SymbolId name);
  void pop_block() { scope_->blocks.pop_back(); }
  const BlockTag* find_block(SymbolId name) const;
  void push_function(SymbolId name, const VarInfo* var) { scope_->functions.emplace_back(name, var); }
  void pop_functions(size_t n) { scope_->functions.resize(scope_->functions.size() - n); }
  [[nodiscard]] bool is_special(SymbolId id) const { return st_.is_special(id); }

  State& state() { return st_; }

  using SpecialCompiler = NodePtr (*)(Compiler&, Value form, SourceLoc loc);
  static const std::unordered_map<SymbolId, SpecialCompiler>& specials();

 private:
  struct Scope {
    Scope* parent = nullptr;
    std::deque<VarInfo>* vars = nullptr;
    uint32_t* frame_size = nullptr;
    std::vector<CaptureSource>* captures = nullptr;  // null for top-level code
    std::vector<std::pair<const void*, uint32_t>> capture_keys;
    std::vector<std::pair<SymbolId, const VarInfo*>> visible;
    std::vector<std::pair<SymbolId, const BlockTag*>> blocks;
    std::vector<std::pair<SymbolId, const VarInfo*>> functions;
  };
  uint32_t capture(Scope* s, const void* key, CaptureSource::From from, const VarInfo* var, uint32_t index);
  uint32_t capture_chain(Scope* owner, Scope* user, const void* key, CaptureSource source);
  NodePtr call(Value form, SourceLoc loc);
  NodePtr symbol(SymbolId id, SourceLoc loc);
  NodePtr function_ref(Value designator, SourceLoc loc);
  friend NodePtr compile_function_form(Compiler&, Value, SourceLoc);

  State& st_;
  const SlotResolver* resolver_;
  Code& top_;
  Scope top_scope_;
  Scope* scope_;
  std::vector<std::optional<uint32_t>> slot_cache_;  // resolver results by symbol id
  std::vector<bool> slot_cached_;
};

// Helpers for special-form compilers.
[[noreturn]] void syntax_error(Value form, const std::string& expected, SourceLoc loc);
NodePtr make_const(Value v, SourceLoc loc);
// The location of the i-th element of a list (falls back to `loc`).
SourceLoc elem_loc(Value list, size_t i, SourceLoc loc);
Value nth_elem(Value list, size_t i);

}  // namespace sc::lisp
