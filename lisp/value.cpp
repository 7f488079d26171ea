#include "lisp/value.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <new>
#include <stdexcept>

#include <sys/mman.h>

#include "support/diagnostic.hpp"
#include "lisp/list_walk.hpp"
#include "support/stack.hpp"

namespace sc::lisp {

bool Value::is_number() const {
  return is_fixnum() || is_single() ||
         (is_object() && (as_object()->kind == Kind::Double || as_object()->kind == Kind::Ratio ||
                          as_object()->kind == Kind::Bignum));
}

// ------------------------------------------------------------------------------ symbols
namespace {
// Every table interns these first, in this order, so each has the same id in every context:
// the fixed ids of namespace S, then every name whose id a static caches (the compiler's
// special forms and lambda-list keywords, the evaluator's fast calls, keyword arguments, the
// SHOP task-list keywords). well_known() refuses any other name.
constexpr const char* kWellKnown[] = {
    // namespace S
    "NIL", "T", "QUOTE", "FUNCTION", "QUASIQUOTE", "UNQUOTE", "UNQUOTE-SPLICING",
    // lambda lists and declarations (compiler.cpp, compiler_bindings.cpp, interpreter.cpp)
    "LAMBDA", "DECLARE", "&OPTIONAL", "&REST", "&BODY", "&KEY", "&AUX", "&ALLOW-OTHER-KEYS", ":ALLOW-OTHER-KEYS",
    // fast calls (nodes.cpp)
    "FORMAT", "+", "-", "<", ">", "<=", ">=", "=", "1+", "1-", "EQ", "EQL", "NOT", "NULL", "CAR", "CDR", "FIRST",
    "REST", "AREF", "SECOND", "CADR", "THIRD", "CADDR", "EQUAL", "INTERN",
    // sequence keyword arguments (builtins_sequences.cpp)
    ":TEST", ":TEST-NOT", ":KEY", ":FROM-END", ":INITIAL-VALUE",
    // SHOP task lists (shop/engine/compiler.cpp)
    ":ORDERED", ":UNORDERED", ":TASK", ":IMMEDIATE", "CALL",
    // special forms (Compiler::specials)
    "IF", "WHEN", "UNLESS", "AND", "OR", "COND", "CASE", "ECASE", "PROGN", "LOCALLY", "PROG1", "PROG2", "THE",
    "SETQ", "BLOCK", "RETURN-FROM", "RETURN", "DEFUN", "DEFMACRO", "DEFVAR", "DEFPARAMETER", "DEFCONSTANT",
    "EVAL-WHEN", "IN-PACKAGE", "DEFPACKAGE", "DECLAIM", "PROCLAIM", "DEFCLASS", "LET", "LET*", "FLET", "LABELS",
    "DESTRUCTURING-BIND", "MULTIPLE-VALUE-BIND", "UNWIND-PROTECT", "ASSERT", "SETF", "INCF", "DECF", "PUSH", "POP",
    "PUSHNEW", "DOLIST", "DOTIMES", "DO", "DO*", "LOOP", "TAGBODY", "GO", "CATCH", "THROW", "HANDLER-CASE",
    "HANDLER-BIND", "IGNORE-ERRORS", "RESTART-CASE", "MULTIPLE-VALUE-CALL", "MULTIPLE-VALUE-PROG1", "PROGV",
    "LOAD-TIME-VALUE", "SYMBOL-MACROLET", "MACROLET", "DEFSTRUCT", "DEFGENERIC", "DEFMETHOD", "WITH-OPEN-FILE",
    "WITH-OUTPUT-TO-STRING", "WITH-SLOTS", "WITH-ACCESSORS", "PSETQ", "PSETF", "ROTATEF", "SHIFTF", "TYPECASE",
    "ETYPECASE", "CTYPECASE", "CCASE", "DO-SYMBOLS", "PROG", "PROG*", "DEFSETF", "DEFINE-MODIFY-MACRO", "DEFTYPE",
    "CHECK-TYPE", "NTH-VALUE", "MULTIPLE-VALUE-LIST", "MULTIPLE-VALUE-SETQ"};

thread_local SymbolTable* t_symbols = nullptr;  // the innermost SymbolTableScope's table on this thread
}  // namespace

SymbolTable::SymbolTable() {
  for (const char* name : kWellKnown) intern(name);
  well_known_end_ = static_cast<SymbolId>(size());
}

SymbolTable::~SymbolTable() {
  const uint32_t n = size_.load(std::memory_order_relaxed);
  for (uint32_t k = 0; k < kSegments; ++k) {
    SymbolInfo* segment = segments_[k].load(std::memory_order_relaxed);
    if (segment == nullptr) break;
    const uint32_t first = (kFirst << k) - kFirst;  // the id of the segment's entry 0
    const uint32_t end = std::min(n - first, kFirst << k);
    for (uint32_t i = 0; i < end; ++i) segment[i].~SymbolInfo();
    ::operator delete(segment);
  }
}

SymbolId SymbolTable::add(SymbolInfo info) {
  const uint32_t id = size_.load(std::memory_order_relaxed);
  if (id == kMaxSymbols) throw Error("too many symbols");
  const uint32_t n = id + kFirst;
  const int top = std::bit_width(n) - 1;
  const uint32_t k = static_cast<uint32_t>(top) - kFirstBits;
  SymbolInfo* segment = segments_[k].load(std::memory_order_relaxed);
  if (segment == nullptr) {
    // Raw storage: entries are constructed as they are added (a large segment comes from
    // fresh pages that stay untouched until then).
    segment = static_cast<SymbolInfo*>(::operator new(sizeof(SymbolInfo) * (size_t{kFirst} << k)));
    segments_[k].store(segment, std::memory_order_release);
  }
  new (&segment[n - (1u << top)]) SymbolInfo(std::move(info));
  size_.store(id + 1, std::memory_order_release);
  return id;
}

SymbolId SymbolTable::intern(std::string_view name) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = index_.find(name); it != index_.end()) return it->second;
  SymbolInfo info;
  info.name = std::string(name);
  info.variable = !name.empty() && name[0] == '?';
  info.anonymous = name.size() > 1 && name[0] == '?' && name[1] == '_';
  info.primitive = !name.empty() && name[0] == '!';
  info.internal = name.size() > 1 && name[0] == '!' && name[1] == '!';
  info.keyword = !name.empty() && name[0] == ':';
  const SymbolId id = add(std::move(info));
  index_.emplace(std::string(name), id);
  return id;
}

SymbolId SymbolTable::find(std::string_view name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = index_.find(name);
  return it == index_.end() ? ~0u : it->second;
}

SymbolId SymbolTable::gensym(std::string_view prefix) {
  // Not entered in the index: like an uninterned symbol, it is distinct from every
  // symbol the reader can produce.
  const std::lock_guard<std::mutex> lock(mutex_);
  SymbolInfo info;
  info.name = std::string(prefix) + std::to_string(++gensym_counter_);
  info.variable = !prefix.empty() && prefix[0] == '?';
  info.anonymous = prefix.size() > 1 && prefix[0] == '?' && prefix[1] == '_';
  info.uninterned = true;
  return add(std::move(info));
}

SymbolTable& SymbolTable::global() {
  if (t_symbols != nullptr) return *t_symbols;
  static SymbolTable table;
  return table;
}

SymbolTableScope::SymbolTableScope(SymbolTable& table) : previous_(t_symbols) { t_symbols = &table; }
SymbolTableScope::~SymbolTableScope() { t_symbols = previous_; }

SymbolId well_known(std::string_view name) {
  SymbolTable& table = SymbolTable::global();
  const SymbolId id = table.find(name);
  if (id >= table.well_known_end())
    throw std::logic_error("'" + std::string(name) + "' is not a well-known symbol (lisp/value.cpp, kWellKnown)");
  return id;
}

// ---------------------------------------------------------------------------------- heap
Heap::~Heap() {
  for (Object* o : owned_) {
    switch (o->kind) {
      case Kind::String: static_cast<String*>(o)->~String(); break;
      case Kind::Vector: static_cast<Vector*>(o)->~Vector(); break;
      case Kind::HashTable: static_cast<HashTable*>(o)->~HashTable(); break;
      default: break;
    }
  }
  for (const Block& b : blocks_) {
    if (b.huge) ::operator delete(b.data, std::align_val_t{kMaxBlockBytes});
    else ::operator delete(b.data);
  }
}

void* Heap::allocate(size_t size) {
  size = (size + 7) & ~size_t{7};
  if (blocks_.empty() || used_in_block_ + size > block_size_) {
    block_size_ = std::max(next_block_, size);
    next_block_ = std::min(2 * next_block_, kMaxBlockBytes);
    // Full-size blocks are aligned huge pages where the kernel offers them (one fault per
    // 2 MiB instead of per 4 KiB: a Lisp-heavy helper conses megabytes per plan, and the
    // page faults were a tenth of its time). Small blocks serve short-lived arenas.
    const bool huge = block_size_ == kMaxBlockBytes;
    char* block = static_cast<char*>(huge ? ::operator new(block_size_, std::align_val_t{kMaxBlockBytes})
                                          : ::operator new(block_size_));
#ifdef MADV_HUGEPAGE
    if (huge) madvise(block, block_size_, MADV_HUGEPAGE);
#endif
    blocks_.push_back({block, huge});
    used_in_block_ = 0;
  }
  void* p = blocks_.back().data + used_in_block_;
  used_in_block_ += size;
  bytes_ += size;
  return p;
}

Value Heap::cons(Value car, Value cdr, SourceLoc car_loc) {
  auto* c = new (allocate(sizeof(Cons))) Cons{};
  c->kind = Kind::Cons;
  c->car = car;
  c->cdr = cdr;
  c->car_loc = car_loc;
  return Value::object(c);
}

Value Heap::string(std::string text) {
  auto* s = new (allocate(sizeof(String))) String{};
  s->kind = Kind::String;
  s->text = std::move(text);
  owned_.push_back(s);
  return Value::object(s);
}

Value Heap::make_double(double d) {
  auto* o = new (allocate(sizeof(Double))) Double{};
  o->kind = Kind::Double;
  o->value = d;
  return Value::object(o);
}

Value Heap::ratio(int64_t num, int64_t den) {
  if (den == 0) throw Error("division by zero");
  if (den < 0) {
    num = -num;
    den = -den;
  }
  int64_t g = std::gcd(num < 0 ? -num : num, den);
  if (g > 1) {
    num /= g;
    den /= g;
  }
  if (den == 1) return make_integer(num);
  auto* r = new (allocate(sizeof(Ratio))) Ratio{};
  r->kind = Kind::Ratio;
  r->num = num;
  r->den = den;
  return Value::object(r);
}

Value Heap::vector(std::vector<Value> items) {
  auto* v = new (allocate(sizeof(Vector))) Vector{};
  v->kind = Kind::Vector;
  v->items = std::move(items);
  owned_.push_back(v);
  return Value::object(v);
}

Value Heap::function(SymbolId name) {
  auto* f = new (allocate(sizeof(Function))) Function{};
  f->kind = Kind::Function;
  f->name = name;
  return Value::object(f);
}

Value Heap::closure(const void* code, uint32_t ncaptured) {
  auto* f = new (allocate(sizeof(Function))) Function{};
  f->kind = Kind::Function;
  f->name = intern("LAMBDA");
  f->code = code;
  f->ncaptured = ncaptured;
  if (ncaptured != 0) {
    f->captured = static_cast<Value*>(allocate(sizeof(Value) * ncaptured));
    for (uint32_t i = 0; i < ncaptured; ++i) new (&f->captured[i]) Value();
  }
  return Value::object(f);
}

Value Heap::hash_table(HashTable::Test test) {
  auto* h = new (allocate(sizeof(HashTable))) HashTable{};
  h->kind = Kind::HashTable;
  h->test = test;
  owned_.push_back(h);
  return Value::object(h);
}

Value Heap::bignum(int128 n) {
  auto* b = new (allocate(sizeof(Bignum))) Bignum{};
  b->kind = Kind::Bignum;
  b->low = static_cast<uint64_t>(n);
  b->high = static_cast<int64_t>(n >> 64);
  return Value::object(b);
}

namespace {
thread_local Heap* t_heap = nullptr;  // the innermost HeapScope's heap on this thread
}  // namespace

Heap& Heap::global() {
  if (t_heap != nullptr) return *t_heap;
  // The first blocks are small and double up to the 2 MiB huge-page blocks: a program that
  // plans one small problem conses a few hundred kilobytes, and its first huge page alone
  // (2 MiB cleared by the kernel at the first cons) was about 2% of its CPU time.
  static Heap heap(size_t{64} << 10);
  return heap;
}

HeapScope::HeapScope(Heap& heap) : previous_(t_heap) { t_heap = &heap; }
HeapScope::~HeapScope() { t_heap = previous_; }

Value make_integer(int64_t n) {
  if (n > Value::kFixnumMax || n < Value::kFixnumMin) return Heap::global().bignum(n);
  return Value::fixnum(n);
}

Value make_integer(int128 n) {
  if (n > Value::kFixnumMax || n < Value::kFixnumMin) return Heap::global().bignum(n);
  return Value::fixnum(static_cast<int64_t>(n));
}

// ---------------------------------------------------------------------------------- lists
Value list(std::initializer_list<Value> items) {
  return list_from(std::span<const Value>(items.begin(), items.size()));
}

Value list_from(std::span<const Value> items, Value tail) {
  Value result = tail;
  for (auto it = items.rbegin(); it != items.rend(); ++it) result = Heap::global().cons(*it, result);
  return result;
}

void circular_list_error(const char* what, SourceLoc loc) { throw Error(fmt::format("{}: the list is circular", what), loc); }

std::vector<Value> to_vector(Value l) {
  std::vector<Value> out;
  CdrCycleCheck cycle;
  for (; l.is_cons(); l = as_cons(l).cdr) {
    if (cycle.seen(l)) circular_list_error("walking a list");
    out.push_back(as_cons(l).car);
  }
  return out;
}

size_t list_length(Value l, SourceLoc loc) {
  size_t n = 0;
  CdrCycleCheck cycle;
  for (; l.is_cons(); l = as_cons(l).cdr) {
    if (cycle.seen(l)) circular_list_error("LENGTH", loc);
    ++n;
  }
  return n;
}

size_t length(Value l) { return list_length(l, {}); }

// ------------------------------------------------------------------------------- equality
bool eql(Value a, Value b) {
  if (a == b) return true;
  if (!a.is_object() || !b.is_object()) return false;
  Kind ka = a.as_object()->kind;
  if (ka != b.as_object()->kind) return false;
  if (ka == Kind::Double) return as_double(a) == as_double(b);
  if (ka == Kind::Ratio) return as_ratio(a).num == as_ratio(b).num && as_ratio(a).den == as_ratio(b).den;
  if (ka == Kind::Bignum) return integer_value(a) == integer_value(b);
  return false;
}

bool equal(Value a, Value b) {
  CdrCycleCheck cycle;
  while (true) {
    if (eql(a, b)) return true;
    if (a.is_cons() && b.is_cons()) {
      if (as_cons(a).car.is_cons()) check_stack_room("EQUAL");
      if (!equal(as_cons(a).car, as_cons(b).car)) return false;
      if (cycle.seen(a)) circular_list_error("EQUAL");
      a = as_cons(a).cdr;
      b = as_cons(b).cdr;
      continue;
    }
    if (a.is_string() && b.is_string()) return as_string(a) == as_string(b);
    return false;
  }
}

namespace {
// Exact comparison of two real numbers as CL's `=` does (rationals compared exactly with
// floats by converting the float to its exact rational value; doubles suffice here).
long double to_long_double(Value v) {
  if (v.is_fixnum()) return static_cast<long double>(v.as_fixnum());
  if (v.is_single()) return v.as_single();
  if (v.is_kind(Kind::Double)) return as_double(v);
  if (v.is_kind(Kind::Bignum)) return static_cast<long double>(integer_value(v));
  const Ratio& r = as_ratio(v);
  return static_cast<long double>(r.num) / static_cast<long double>(r.den);
}
}  // namespace

bool equalp(Value a, Value b) {
  if (a.is_number() && b.is_number()) return to_long_double(a) == to_long_double(b);
  if (a.is_string() && b.is_string()) {
    const auto& x = as_string(a);
    const auto& y = as_string(b);
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (std::toupper(static_cast<unsigned char>(x[i])) != std::toupper(static_cast<unsigned char>(y[i])))
        return false;
    return true;
  }
  if (a.is_cons() && b.is_cons()) {
    // Down the cdrs by iteration, into the cars by recursion (guarded: data can nest deep).
    CdrCycleCheck cycle;
    for (; a.is_cons() && b.is_cons(); a = as_cons(a).cdr, b = as_cons(b).cdr) {
      if (cycle.seen(a)) circular_list_error("EQUALP");
      if (as_cons(a).car.is_object()) check_stack_room("EQUALP");
      if (!equalp(as_cons(a).car, as_cons(b).car)) return false;
    }
    return equalp(a, b);
  }
  if (a.is_kind(Kind::Vector) && b.is_kind(Kind::Vector)) {
    check_stack_room("EQUALP");
    const auto& x = static_cast<const Vector*>(a.as_object())->items;
    const auto& y = static_cast<const Vector*>(b.as_object())->items;
    if (x.size() != y.size()) return false;
    for (size_t i = 0; i < x.size(); ++i)
      if (!equalp(x[i], y[i])) return false;
    return true;
  }
  return eql(a, b);
}

size_t hash_equal(Value v) {
  if (!v.is_object()) return std::hash<uint64_t>{}(v.bits());
  switch (v.as_object()->kind) {
    case Kind::Cons: {
      size_t h = 0x9e3779b97f4a7c15ull;
      CdrCycleCheck cycle;
      for (; v.is_cons(); v = as_cons(v).cdr) {
        if (cycle.seen(v)) circular_list_error("hashing a list");
        if (as_cons(v).car.is_cons()) check_stack_room("hashing a list");
        h = (h ^ hash_equal(as_cons(v).car)) * 0x100000001b3ull;
      }
      return h ^ hash_equal(v);
    }
    case Kind::String: return std::hash<std::string>{}(as_string(v));
    case Kind::Double: return std::hash<double>{}(as_double(v));
    case Kind::Ratio: return std::hash<int64_t>{}(as_ratio(v).num * 31 + as_ratio(v).den);
    case Kind::Bignum: return std::hash<int64_t>{}(static_cast<int64_t>(integer_value(v) >> 3));
    default: return std::hash<const void*>{}(v.as_object());
  }
}

namespace {
size_t mix_integer(int64_t n) {
  auto x = static_cast<uint64_t>(n) * 0x9e3779b97f4a7c15ull;
  return static_cast<size_t>(x ^ (x >> 29));
}
}  // namespace

size_t hash_equalp(Value v) {
  // EQUALP numbers are = numbers: an integral float hashes as that integer (1, 1.0 and 1.0d0
  // alike). Fixnums, by far the most common, skip the conversion.
  if (v.is_fixnum()) return mix_integer(v.as_fixnum());
  if (v.is_number()) {
    const long double x = to_long_double(v) + 0.0L;
    if (std::trunc(x) == x && std::fabs(x) < 0x1p63L) return mix_integer(static_cast<int64_t>(x));
    return std::hash<long double>{}(x);
  }
  if (v.is_string()) {
    size_t h = 0xcbf29ce484222325ull;
    for (char c : as_string(v)) h = (h ^ static_cast<size_t>(std::toupper(static_cast<unsigned char>(c)))) * 0x100000001b3ull;
    return h;
  }
  if (v.is_cons()) {
    size_t h = 0x9e3779b97f4a7c15ull;
    CdrCycleCheck cycle;
    for (; v.is_cons(); v = as_cons(v).cdr) {
      if (cycle.seen(v)) circular_list_error("hashing a list");
      if (as_cons(v).car.is_object()) check_stack_room("hashing a list");
      h = (h ^ hash_equalp(as_cons(v).car)) * 0x100000001b3ull;
    }
    return h ^ hash_equalp(v);
  }
  if (v.is_kind(Kind::Vector)) {
    check_stack_room("hashing a vector");
    size_t h = 0x51ed27ull;
    for (Value item : static_cast<const Vector*>(v.as_object())->items) h = (h ^ hash_equalp(item)) * 0x100000001b3ull;
    return h;
  }
  return hash_equal(v);
}

}  // namespace sc::lisp
