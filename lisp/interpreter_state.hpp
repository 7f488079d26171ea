#pragma once
// Internal: the interpreter's tables (function cells and global values, indexed by
// SymbolId), the value stack that holds frames and call arguments, and the calling
// convention shared by the compiler's nodes and the builtins.
#include <algorithm>
#include <iosfwd>
#include <functional>
#include <memory>
#include <new>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "lisp/compiled.hpp"
#include "support/diagnostic.hpp"

namespace sc::lisp {

// The marker of an unbound global (bits 0: a null object pointer, never a real value).
inline constexpr Value kUnbound = Value::from_bits(0);
inline constexpr uint16_t kVarArgs = 0xffff;

// A table indexed by symbol id, in pages of 256 entries made when an id of theirs is first
// written. Ids only grow in a process (a fuzz campaign interns about one new name an input,
// millions in all): a vector as long as the largest id made an interpreter that defines or
// sets one new name pay for every name interned before it (a fresh interpreter per input
// allocated and filled a function cell for each). Entries never move: a reference stays
// valid while the table lives, also when an evaluation in between makes new entries.
template <typename T>
class SymbolIndexed {
 public:
  explicit SymbolIndexed(T absent = T{}) : absent_(std::move(absent)) {}
  SymbolIndexed(const SymbolIndexed& other) : absent_(other.absent_) { copy_pages(other); }
  SymbolIndexed& operator=(const SymbolIndexed& other) {
    if (this != &other) {
      absent_ = other.absent_;
      pages_.clear();
      copy_pages(other);
    }
    return *this;
  }
  SymbolIndexed(SymbolIndexed&&) noexcept = default;
  SymbolIndexed& operator=(SymbolIndexed&&) noexcept = default;
  ~SymbolIndexed() = default;

  // The entry of `id`: null, or `absent`, when none was written.
  [[nodiscard]] const T* find(SymbolId id) const {
    const size_t page = id >> kPageBits;
    if (page >= pages_.size() || !pages_[page]) return nullptr;
    return &pages_[page][id & (kPage - 1)];
  }
  // The entry of `id`, made as `absent` when there is none.
  T& at(SymbolId id) {
    const size_t page = id >> kPageBits;
    if (page >= pages_.size()) pages_.resize(page + 1);
    std::unique_ptr<T[]>& p = pages_[page];
    if (!p) p = new_page();
    return p[id & (kPage - 1)];
  }
  // How many pages hold entries.
  [[nodiscard]] size_t pages_in_use() const {
    return static_cast<size_t>(std::count_if(pages_.begin(), pages_.end(), [](const auto& p) { return p != nullptr; }));
  }

 private:
  static constexpr unsigned kPageBits = 8;
  static constexpr size_t kPage = size_t{1} << kPageBits;
  std::unique_ptr<T[]> new_page() const {
    auto p = std::make_unique<T[]>(kPage);
    std::fill_n(p.get(), kPage, absent_);
    return p;
  }
  void copy_pages(const SymbolIndexed& other) {
    pages_.resize(other.pages_.size());
    for (size_t i = 0; i < pages_.size(); ++i) {
      if (!other.pages_[i]) continue;
      pages_[i] = std::make_unique<T[]>(kPage);
      std::copy_n(other.pages_[i].get(), kPage, pages_[i].get());
    }
  }
  std::vector<std::unique_ptr<T[]>> pages_;
  T absent_;
};

struct Interpreter::State {
  using NativeFn = Value (*)(State&, std::span<const Value>, SourceLoc);
  struct FunctionCell {
    enum class Kind : uint8_t { Undefined, Native, Host, Lambda, HostSpecial, Macro };
    Kind kind = Kind::Undefined;
    bool standard = false;  // a Common Lisp function of the subset (package-locked in SBCL)
    uint16_t min_args = 0;
    uint16_t max_args = kVarArgs;
    NativeFn native = nullptr;
    Builtin host;
    Special special;
    const Lambda* lambda = nullptr;  // defun'd functions and macro expanders
    const Function* closure = nullptr;  // their closure (DEFUN inside a LET)
  };
  enum VarFlag : uint8_t { kSpecial = 1, kConstant = 2 };

  explicit State(Interpreter& owner);

  Interpreter& self;
  SymbolIndexed<FunctionCell> cells;
  SymbolIndexed<Value> globals{kUnbound};
  SymbolIndexed<uint8_t> var_flags{0};
  std::ostream* out;
  bool at_line_start = true;  // for ~& and FRESH-LINE on the output stream
  std::vector<std::unique_ptr<Lambda>> lambdas;      // every compiled lambda, alive with us
  std::vector<std::unique_ptr<BlockTag>> block_tags;

  // ---- value stack: frames of running lambdas and argument vectors. Raw storage: push()
  // writes every slot it hands out, so creating an interpreter neither initialises nor
  // touches the 2 MiB (that was most of the cost of a fresh interpreter). The stack of a
  // destroyed interpreter is kept for the next one created on the same thread (one spare
  // per thread): under AddressSanitizer every fresh 2 MiB block is a new mapping, faulted
  // in and poisoned, which was most of what a small fuzz input cost.
  struct StackRelease {
    void operator()(Value* p) const;
  };
  static constexpr size_t kStackSlots = size_t{1} << 18;
  static Value* acquire_stack();
  std::unique_ptr<Value[], StackRelease> stack{acquire_stack()};
  size_t stack_capacity = kStackSlots;
  size_t sp = 0;
  uint32_t depth = 0;
  uintptr_t stack_base = 0;                          // C++ stack address at depth 0
  static constexpr uintptr_t kStackBudget = 2 << 20;  // bytes of C++ stack for Lisp calls
  static constexpr uint32_t kMaxDepth = 100000;

  // Interpreter::set_poll: tick() at every loop iteration and call.
  std::function<void()> poll;
  uint32_t ticks = 0;
  void tick() {
    if ((++ticks & 4095u) == 0 && poll) poll();
  }

  Value* push(size_t n, SourceLoc loc) {
    if (sp + n > stack_capacity) throw Error("Lisp stack exhausted (recursion too deep)", loc);
    Value* base = &stack[sp];
    for (size_t i = 0; i < n; ++i) base[i] = NIL;
    sp += n;
    return base;
  }

  FunctionCell& cell(SymbolId id) { return cells.at(id); }
  [[nodiscard]] const FunctionCell* find_cell(SymbolId id) const {
    const FunctionCell* c = cells.find(id);
    return c != nullptr && c->kind != FunctionCell::Kind::Undefined ? c : nullptr;
  }

  // Registers a native function of the subset.
  void native(const char* name, NativeFn fn, uint16_t min_args, uint16_t max_args = kVarArgs);

  // ---- calls
  Value call(SymbolId fn, std::span<const Value> args, SourceLoc loc);
  Value call_cell(const FunctionCell& c, SymbolId fn, std::span<const Value> args, SourceLoc loc);
  Value funcall(Value designator, std::span<const Value> args, SourceLoc loc);
  Value call_lambda(const Lambda& fn, const Function* closure, std::span<const Value> args, SourceLoc loc);

  // ---- variables
  [[nodiscard]] bool is_special(SymbolId id) const {
    const uint8_t* f = var_flags.find(id);
    return f != nullptr && (*f & kSpecial) != 0;
  }
  [[nodiscard]] bool is_constant(SymbolId id) const {
    const uint8_t* f = var_flags.find(id);
    return f != nullptr && (*f & kConstant) != 0;
  }
  // The global value of `id`, or kUnbound.
  [[nodiscard]] Value bound_value(SymbolId id) const {
    const Value* v = globals.find(id);
    return v != nullptr ? *v : kUnbound;
  }
  void declare(SymbolId id, uint8_t flags);
  Value global_value(SymbolId id, SourceLoc loc) const;
  void set_global_value(SymbolId id, Value v, SourceLoc loc);
  Value& global_cell(SymbolId id) { return globals.at(id); }

  // SHOP substitution semantics: evaluate a bound value as a form.
  Value eval_datum(Value v, SourceLoc loc);
  // Compile `form` in the global environment and run it.
  Value eval_form(Value form, SourceLoc loc);
  void write(const std::string& text);
};

// Restores the value stack pointer when a frame or argument vector goes out of scope.
class StackMark {
 public:
  explicit StackMark(State& st) : st_(st), saved_(st.sp) {}
  ~StackMark() { st_.sp = saved_; }
  StackMark(const StackMark&) = delete;
  StackMark& operator=(const StackMark&) = delete;

 private:
  State& st_;
  size_t saved_;
};

// A dynamic binding of a special variable for the extent of a scope.
class DynamicBinding {
 public:
  DynamicBinding(State& st, SymbolId id, Value v) : st_(st), id_(id), old_(st.global_cell(id)) {
    st.global_cell(id) = v;
  }
  ~DynamicBinding() { st_.global_cell(id_) = old_; }
  DynamicBinding(const DynamicBinding&) = delete;
  DynamicBinding& operator=(const DynamicBinding&) = delete;

 private:
  State& st_;
  SymbolId id_;
  Value old_;
};

// Error helpers with SBCL's wording.
[[noreturn]] void type_error(Value v, const char* type, SourceLoc loc);
[[noreturn]] void arg_count_error(SymbolId fn, size_t given, SourceLoc loc);
// "(head ...)" abbreviation of a form for messages.
std::string describe_form(Value form);

// Builtin registration, one function per builtins_*.cpp file.
void register_number_builtins(State& st);
void register_list_builtins(State& st);
void register_sequence_builtins(State& st);
void register_data_builtins(State& st);
void register_format_builtins(State& st);

// Keyword arguments of sequence functions (:test :test-not :key :from-end :count ...).
struct KeyArgs {
  Value test = NIL;
  Value test_not = NIL;
  Value key = NIL;
  Value initial_value = kUnbound;
  bool from_end = false;
  std::span<const Value> rest;  // unparsed keywords (for functions with their own)
};
KeyArgs parse_keys(std::span<const Value> args, SymbolId fn, SourceLoc loc);
// Applies :key and compares with :test / :test-not (default EQL).
bool key_matches(State& st, const KeyArgs& k, Value item, Value element, SourceLoc loc);
Value apply_key(State& st, const KeyArgs& k, Value element, SourceLoc loc);

}  // namespace sc::lisp
