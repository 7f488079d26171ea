#pragma once
// Lisp values as a tagged 64-bit word. Symbols, fixnums and single-floats are immediate;
// everything else (conses, strings, doubles, ratios, vectors, hash tables, functions) lives in
// an arena owned by a Heap (the thread's current one). Equality follows Common Lisp: eq / eql /
// equal / equalp. This one representation serves the reader, the evaluator and the SHOP engine's
// terms, so no conversion happens between precondition matching and `eval`.
#include <array>
#include <atomic>
#include <bit>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "support/source.hpp"

namespace sc::lisp {

enum class Tag : uint8_t { Object = 0, Symbol = 1, Fixnum = 2, Single = 3 };
enum class Kind : uint8_t { Cons, String, Double, Ratio, Vector, HashTable, Function, Bignum };

// Integers beyond the 61-bit fixnum range are boxed 128-bit integers (class Bignum): enough
// for SBCL's most-positive-fixnum (2^62-1) and sums of it, which SHOP helper code uses as
// "infinity". Arithmetic beyond 127 bits is an error, never a silent wraparound.
__extension__ typedef __int128 int128;
__extension__ typedef unsigned __int128 uint128;

struct Object {
  Kind kind;
};

using SymbolId = uint32_t;

class Value {
 public:
  constexpr Value() : bits_(static_cast<uint64_t>(Tag::Symbol)) {}  // NIL
  static constexpr Value symbol(SymbolId id) {
    return Value((static_cast<uint64_t>(id) << 2) | static_cast<uint64_t>(Tag::Symbol));
  }
  static constexpr int64_t kFixnumMax = (int64_t{1} << 61) - 1;
  static constexpr int64_t kFixnumMin = -(int64_t{1} << 61);
  // Precondition: kFixnumMin <= n <= kFixnumMax (use make_integer for checked construction).
  static constexpr Value fixnum(int64_t n) {
    return Value((static_cast<uint64_t>(n) << 2) | static_cast<uint64_t>(Tag::Fixnum));
  }
  static Value single(float f) {
    uint32_t raw;
    std::memcpy(&raw, &f, sizeof raw);
    return Value((static_cast<uint64_t>(raw) << 2) | static_cast<uint64_t>(Tag::Single));
  }
  static Value object(const Object* o) { return Value(reinterpret_cast<uint64_t>(o)); }
  static constexpr Value from_bits(uint64_t bits) { return Value(bits); }

  [[nodiscard]] constexpr Tag tag() const { return static_cast<Tag>(bits_ & 3u); }
  [[nodiscard]] constexpr uint64_t bits() const { return bits_; }
  [[nodiscard]] constexpr bool is_symbol() const { return tag() == Tag::Symbol; }
  [[nodiscard]] constexpr bool is_fixnum() const { return tag() == Tag::Fixnum; }
  [[nodiscard]] constexpr bool is_single() const { return tag() == Tag::Single; }
  [[nodiscard]] constexpr bool is_object() const { return tag() == Tag::Object; }
  [[nodiscard]] constexpr bool is_nil() const { return bits_ == Value().bits_; }
  [[nodiscard]] constexpr SymbolId as_symbol() const { return static_cast<SymbolId>(bits_ >> 2); }
  [[nodiscard]] constexpr int64_t as_fixnum() const { return static_cast<int64_t>(bits_) >> 2; }
  [[nodiscard]] float as_single() const {
    auto raw = static_cast<uint32_t>(bits_ >> 2);
    float f;
    std::memcpy(&f, &raw, sizeof f);
    return f;
  }
  [[nodiscard]] const Object* as_object() const { return reinterpret_cast<const Object*>(bits_); }
  [[nodiscard]] bool is_kind(Kind k) const { return is_object() && as_object()->kind == k; }
  [[nodiscard]] bool is_cons() const { return is_kind(Kind::Cons); }
  [[nodiscard]] bool is_list() const { return is_nil() || is_cons(); }
  [[nodiscard]] bool is_string() const { return is_kind(Kind::String); }
  [[nodiscard]] bool is_number() const;

  // eq: identity (also true for equal immediates: symbols, fixnums, same single-float bits).
  friend constexpr bool operator==(Value a, Value b) { return a.bits_ == b.bits_; }

 private:
  constexpr explicit Value(uint64_t bits) : bits_(bits) {}
  uint64_t bits_;
};

struct Cons : Object {
  Value car;
  Value cdr;
  SourceLoc car_loc;  // where the car was read; unknown for conses made at run time
};
struct String : Object {
  std::string text;
};
struct Double : Object {
  double value;
};
struct Ratio : Object {  // normalised: den > 1, gcd(num, den) == 1
  int64_t num;
  int64_t den;
};
struct Bignum : Object {  // always outside the fixnum range (smaller values are fixnums)
  // Two halves rather than an int128 member: arena objects are only 8-byte aligned.
  uint64_t low;
  int64_t high;
  [[nodiscard]] int128 value() const { return static_cast<int128>((static_cast<uint128>(high) << 64) | low); }
};
struct Vector : Object {
  std::vector<Value> items;       // row-major
  std::vector<size_t> dimensions;  // empty for a one-dimensional vector
};
struct Function : Object {
  SymbolId name;  // the named function (#'name), resolved by the evaluator; LAMBDA for closures
  // Closures only: the compiled lambda (owned by the Interpreter) and the boxes of the
  // variables it captured (arena memory, ncaptured entries).
  const void* code = nullptr;
  uint32_t ncaptured = 0;
  Value* captured = nullptr;
};

// Hash tables keep their entries in insertion order, so MAPHASH is deterministic (and
// matches SBCL's order for tables without REMHASH).
struct HashTable : Object {
  enum class Test : uint8_t { Eq, Eql, Equal, Equalp };
  struct Entry {
    Value key;
    Value value;
    bool live;
  };
  Test test = Test::Eql;
  std::vector<Entry> entries;
  std::unordered_multimap<size_t, uint32_t> index;  // key hash -> position in entries
  size_t count = 0;

  [[nodiscard]] const Value* find(Value key) const;
  void put(Value key, Value value);
  bool remove(Value key);
  void clear();
  [[nodiscard]] size_t hash(Value key) const;
  [[nodiscard]] bool same_key(Value a, Value b) const;
};

// ---------------------------------------------------------------------------------------
// Symbols. One namespace (package prefixes are dropped by the reader); keywords keep their
// leading ':' in the name so they are distinct symbols. Names are stored as read (the reader
// upcases unescaped tokens).
struct SymbolInfo {
  std::string name;
  bool variable = false;   // starts with '?'
  bool anonymous = false;  // starts with "?_"
  bool primitive = false;  // starts with '!'
  bool internal = false;   // starts with "!!"
  bool keyword = false;    // starts with ':'
  bool uninterned = false; // made by gensym: in no index, printed with "#:"
};

// A symbol table belongs to a context (lisp/context.hpp): a program may hold several, each
// with its own names, and a SymbolId means something only in the table that made it. Every
// table starts with the same well-known names at the same ids (S:: below, then the names of
// well_known()), so ids cached in statics are right in every table. A table is shared by
// every thread planning in its context: interning and gensyms take a lock; reading a
// symbol's name and flags does not, because entries live in segments that never move once
// published (a growing vector would move them under a reader's feet). Segment k holds
// kFirst << k entries, so a few dozen segment pointers cover every id, and an entry is
// constructed only when its symbol is added: a process that reads a small problem touches a
// few pages of the table, not the 512 KB pointer array and 160 KB first chunk of fixed
// 4096-entry chunks.
class SymbolTable {
 public:
  SymbolTable();
  ~SymbolTable();
  SymbolTable(const SymbolTable&) = delete;
  SymbolTable& operator=(const SymbolTable&) = delete;
  SymbolId intern(std::string_view name);
  // Returns ~0u when absent.
  [[nodiscard]] SymbolId find(std::string_view name) const;
  [[nodiscard]] const SymbolInfo& info(SymbolId id) const {
    const uint32_t n = id + kFirst;  // in [kFirst << k, kFirst << (k + 1)) for segment k
    const int top = std::bit_width(n) - 1;
    return segments_[top - kFirstBits].load(std::memory_order_acquire)[n - (1u << top)];
  }
  [[nodiscard]] const std::string& name(SymbolId id) const { return info(id).name; }
  [[nodiscard]] size_t size() const { return size_.load(std::memory_order_acquire); }
  // Fresh uninterned-style symbol (a gensym) with the given prefix: "#:?X12" semantics.
  SymbolId gensym(std::string_view prefix);
  // Ids below this are the well-known names, the same in every table.
  [[nodiscard]] SymbolId well_known_end() const { return well_known_end_; }

  // The calling thread's table: the innermost SymbolTableScope's (a ContextScope sets one),
  // else the process's default table (the CLI's).
  static SymbolTable& global();

 private:
  static constexpr uint32_t kFirstBits = 8;
  static constexpr uint32_t kFirst = 1u << kFirstBits;      // entries of segment 0
  static constexpr uint32_t kSegments = 32 - kFirstBits;    // ids below 2^32 - kFirst
  static constexpr uint32_t kMaxSymbols = 1u << 28;          // 268 million symbols
  SymbolId add(SymbolInfo info);  // with mutex_ held
  std::array<std::atomic<SymbolInfo*>, kSegments> segments_{};
  std::atomic<uint32_t> size_{0};
  mutable std::mutex mutex_;
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, SymbolId, Hash, std::equal_to<>> index_;
  uint64_t gensym_counter_ = 0;
  SymbolId well_known_end_ = 0;
};

// Makes `table` the calling thread's SymbolTable::global() until the scope ends.
class SymbolTableScope {
 public:
  explicit SymbolTableScope(SymbolTable& table);
  ~SymbolTableScope();
  SymbolTableScope(const SymbolTableScope&) = delete;
  SymbolTableScope& operator=(const SymbolTableScope&) = delete;

 private:
  SymbolTable* previous_;
};

inline SymbolId intern(std::string_view name) { return SymbolTable::global().intern(name); }
inline Value sym(std::string_view name) { return Value::symbol(intern(name)); }
inline const std::string& symbol_name(Value v) { return SymbolTable::global().name(v.as_symbol()); }
inline const SymbolInfo& symbol_info(Value v) { return SymbolTable::global().info(v.as_symbol()); }
// The id of a well-known name (lisp/value.cpp lists them), the same in every table: what a
// static may cache (`static const SymbolId x = well_known("LAMBDA")`). Throws std::logic_error
// for any other name, whose id differs between contexts.
SymbolId well_known(std::string_view name);
inline Value well_known_sym(std::string_view name) { return Value::symbol(well_known(name)); }

// Well-known symbols with fixed ids (asserted by the SymbolTable constructor).
namespace S {
constexpr SymbolId NIL = 0;
constexpr SymbolId T = 1;
constexpr SymbolId QUOTE = 2;
constexpr SymbolId FUNCTION = 3;
constexpr SymbolId QUASIQUOTE = 4;
constexpr SymbolId UNQUOTE = 5;
constexpr SymbolId UNQUOTE_SPLICING = 6;
}  // namespace S
inline constexpr Value NIL = Value::symbol(S::NIL);
inline constexpr Value T = Value::symbol(S::T);
inline Value boolean(bool b) { return b ? T : NIL; }

// ---------------------------------------------------------------------------------------
// Heap: arena allocation. Objects are never freed individually; a planning run is bounded by
// the search limits. Vectors and hash tables own std containers and are destroyed with the
// heap. Besides the process-wide heap (the reader's and the evaluator's data), short-lived
// arenas hold results that must be freed with their owner (a plan's actions): they start
// with a small block and double it, up to the global heap's block size.
class Heap {
 public:
  explicit Heap(size_t first_block_bytes = kMaxBlockBytes) : next_block_(first_block_bytes) {}
  Heap(const Heap&) = delete;
  Heap& operator=(const Heap&) = delete;
  ~Heap();

  Value cons(Value car, Value cdr, SourceLoc car_loc = {});
  Value string(std::string text);
  Value make_double(double d);
  Value ratio(int64_t num, int64_t den);  // normalises; den != 0; may return a fixnum
  Value vector(std::vector<Value> items);
  Value function(SymbolId name);
  // A closure over `ncaptured` boxes (filled in by the caller through Function::captured).
  Value closure(const void* code, uint32_t ncaptured);
  Value hash_table(HashTable::Test test);
  Value bignum(int128 n);  // precondition: n is outside the fixnum range
  [[nodiscard]] size_t bytes_allocated() const { return bytes_; }

  // The heap this thread allocates in: the innermost HeapScope's, else the process-wide one.
  static Heap& global();

 private:
  static constexpr size_t kMaxBlockBytes = size_t{2} << 20;  // one huge page
  void* allocate(size_t size);
  struct Block {
    char* data;
    bool huge;  // kMaxBlockBytes, aligned to it
  };
  std::vector<Block> blocks_;
  size_t used_in_block_ = 0;
  size_t block_size_ = 0;
  size_t next_block_;
  size_t bytes_ = 0;
  std::vector<Object*> owned_;  // objects with non-trivial destructors
};

// Makes `heap` the calling thread's Heap::global() until the scope ends: a planner on its own
// thread conses there, and reads data of other heaps (a shared domain's) without writing them.
class HeapScope {
 public:
  explicit HeapScope(Heap& heap);
  ~HeapScope();
  HeapScope(const HeapScope&) = delete;
  HeapScope& operator=(const HeapScope&) = delete;

 private:
  Heap* previous_;
};

// Integer construction: a fixnum when it fits, else a boxed Bignum (128-bit). Arithmetic
// detects int128 overflow with __builtin_*_overflow and throws sc::Error.
Value make_integer(int64_t n);
Value make_integer(int128 n);
inline Value make_integer(int n) { return make_integer(int64_t{n}); }
inline bool is_integer(Value v) { return v.is_fixnum() || v.is_kind(Kind::Bignum); }
inline int128 integer_value(Value v) {  // precondition: is_integer(v)
  return v.is_fixnum() ? int128{v.as_fixnum()} : static_cast<const Bignum*>(v.as_object())->value();
}

// Convenience accessors (precondition: the value has that kind).
inline const Cons& as_cons(Value v) { return *static_cast<const Cons*>(v.as_object()); }
inline Cons& as_cons_mut(Value v) { return *const_cast<Cons*>(static_cast<const Cons*>(v.as_object())); }
inline Value car(Value v) { return v.is_cons() ? as_cons(v).car : NIL; }
inline Value cdr(Value v) { return v.is_cons() ? as_cons(v).cdr : NIL; }
inline const std::string& as_string(Value v) { return static_cast<const String*>(v.as_object())->text; }
inline double as_double(Value v) { return static_cast<const Double*>(v.as_object())->value; }
inline const Ratio& as_ratio(Value v) { return *static_cast<const Ratio*>(v.as_object()); }
inline HashTable& as_hash_table(Value v) {
  return *const_cast<HashTable*>(static_cast<const HashTable*>(v.as_object()));
}
inline const Function& as_function(Value v) { return *static_cast<const Function*>(v.as_object()); }
// The location a list element was read at (unknown for run-time conses / non-conses).
inline SourceLoc loc_of(Value list_cell) { return list_cell.is_cons() ? as_cons(list_cell).car_loc : SourceLoc{}; }

Value list(std::initializer_list<Value> items);
Value list_from(std::span<const Value> items, Value tail = NIL);
std::vector<Value> to_vector(Value list);
size_t length(Value list);

// Equality predicates of Common Lisp.
bool eql(Value a, Value b);
bool equal(Value a, Value b);
bool equalp(Value a, Value b);
// A hash consistent with `equal` (numbers by eql, strings by content, conses recursively).
size_t hash_equal(Value v);
// A hash consistent with `equalp` (numbers by value, strings ignoring case).
size_t hash_equalp(Value v);

// Iterate a proper list: for (Value item : ListRange(v)).
class ListRange {
 public:
  explicit ListRange(Value list) : list_(list) {}
  class iterator {
   public:
    explicit iterator(Value cell) : cell_(cell) {}
    Value operator*() const { return as_cons(cell_).car; }
    iterator& operator++() {
      cell_ = as_cons(cell_).cdr;
      if (!cell_.is_cons()) cell_ = NIL;
      return *this;
    }
    bool operator!=(const iterator& o) const { return !(cell_ == o.cell_); }
    [[nodiscard]] Value cell() const { return cell_; }

   private:
    Value cell_;
  };
  [[nodiscard]] iterator begin() const { return iterator(list_.is_cons() ? list_ : NIL); }
  [[nodiscard]] iterator end() const { return iterator(NIL); }

 private:
  Value list_;
};

}  // namespace sc::lisp
