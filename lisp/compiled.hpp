#pragma once
// Internal: the compiled representation of Lisp code. A form becomes a tree of Nodes whose
// variables are resolved at compile time to frame slots (lexical variables of the running
// lambda), boxes captured by a closure, SHOP binding slots, or global cells; calls hold the
// callee's symbol id (function cells are a table indexed by id, so redefinition works).
// Variables captured by a closure live in boxes (a cons whose car holds the value) so that
// closures share and mutate them; all other variables are plain frame slots.
#include <deque>
#include <memory>
#include <vector>

#include "lisp/interpreter.hpp"

namespace sc::lisp {

using State = Interpreter::State;

// One activation of compiled code.
struct Ctx {
  Value* frame = nullptr;              // lexical slots of the running lambda / top-level code
  const Function* closure = nullptr;   // the running closure (its captured boxes)
  const Value* shop = nullptr;         // SHOP binding slots (top-level code of a CompiledForm)
};

// Splits a value for Node::eval_integer: an integer into `out` (true), else into `other`.
inline bool split_integer(Value v, int128& out, Value& other) {
  if (v.is_fixnum()) {
    out = v.as_fixnum();
    return true;
  }
  other = v;
  if (!is_integer(v)) return false;
  out = integer_value(v);
  return true;
}

struct Node {
  explicit Node(SourceLoc l) : loc(l) {}
  virtual ~Node() = default;
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;
  virtual Value eval(State& st, Ctx& cx) const = 0;
  // The value as an exact integer, unboxed: true with `out` set when it is an integer, false
  // with `other` set to the value otherwise. Integer arithmetic overrides it, so that a sum
  // beyond the fixnum range that only feeds a comparison or another sum (the shortest-path
  // helpers add MOST-POSITIVE-FIXNUM "infinities") is never allocated as a bignum.
  virtual bool eval_integer(State& st, Ctx& cx, int128& out, Value& other) const {
    return split_integer(eval(st, cx), out, other);
  }
  SourceLoc loc;
};
using NodePtr = std::unique_ptr<Node>;

// A lexical variable of one lambda (or of top-level code). `boxed` is decided while the
// enclosing lambda is compiled (an inner lambda captures it) and read at run time.
struct VarInfo {
  const void* owner = nullptr;  // the deque of the Lambda / Code that holds the frame slot
  SymbolId name = 0;
  uint32_t slot = 0;
  bool boxed = false;
};

// Where a closure's captured box comes from when the closure is created.
struct CaptureSource {
  enum class From : uint8_t { FrameVar, ParentCapture, ShopSlot };
  From from;
  const VarInfo* var = nullptr;  // FrameVar
  uint32_t index = 0;            // ParentCapture: capture index; ShopSlot: slot index
};

struct LambdaList {
  struct Optional {
    const VarInfo* var;
    NodePtr init;  // may be null (NIL)
    const VarInfo* supplied = nullptr;
  };
  struct Key {
    SymbolId keyword;
    const VarInfo* var;
    NodePtr init;
    const VarInfo* supplied = nullptr;
  };
  std::vector<const VarInfo*> required;
  std::vector<Optional> optional;
  const VarInfo* rest = nullptr;
  bool has_keys = false;
  bool allow_other_keys = false;
  std::vector<Key> keys;
  std::vector<std::pair<const VarInfo*, NodePtr>> aux;
};

struct Lambda {
  SymbolId name = 0;  // function name (for messages); LAMBDA for anonymous ones
  SourceLoc loc;
  LambdaList params;
  NodePtr body;
  uint32_t frame_size = 0;
  std::vector<CaptureSource> captures;
  std::deque<VarInfo> vars;  // storage for the VarInfos the nodes point to
};

// The payload of a CompiledForm (and of each top-level eval).
struct Code {
  NodePtr root;
  uint32_t frame_size = 0;
  uint32_t slots_needed = 0;
  bool constant = false;
  Value constant_value;
  std::deque<VarInfo> vars;
};

// Non-local exit of RETURN-FROM / RETURN (rare in SHOP code; never on the prover's path).
struct BlockTag {
  SymbolId name;
};
struct ReturnFrom {
  const BlockTag* block;
  Value value;
};

}  // namespace sc::lisp
