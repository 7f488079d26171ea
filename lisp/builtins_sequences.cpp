// Sequence functions on lists and vectors: LENGTH, ELT, REVERSE, REMOVE / DELETE (and
// -IF / -IF-NOT / -DUPLICATES), FIND, POSITION, COUNT, SORT, SOME / EVERY, REDUCE, SUBSEQ.
#include "lisp/list_walk.hpp"
#include "lisp/printer.hpp"
#include "lisp/sequences.hpp"

namespace sc::lisp {

namespace {

using Args = std::span<const Value>;

}  // namespace

// ------------------------------------------------------------------ shared helpers
KeyArgs parse_keys(std::span<const Value> args, SymbolId fn, SourceLoc loc) {
  static const Value test = well_known_sym(":TEST"), test_not = well_known_sym(":TEST-NOT"), key = well_known_sym(":KEY"), from_end = well_known_sym(":FROM-END"),
                     initial = well_known_sym(":INITIAL-VALUE");
  KeyArgs k;
  if (args.size() % 2 != 0)
    throw Error(fmt::format("odd number of keyword arguments to {}", SymbolTable::global().name(fn)), loc);
  for (size_t i = 0; i < args.size(); i += 2) {
    Value name = args[i], v = args[i + 1];
    if (name == test) k.test = v;
    else if (name == test_not) k.test_not = v;
    else if (name == key) k.key = v;
    else if (name == from_end) k.from_end = truthy(v);
    else if (name == initial) k.initial_value = v;
    else
      throw Error(fmt::format("unsupported keyword argument {} to {}", print(name), SymbolTable::global().name(fn)), loc);
  }
  return k;
}

Value apply_key(State& st, const KeyArgs& k, Value element, SourceLoc loc) {
  if (k.key.is_nil()) return element;
  return st.funcall(k.key, std::span<const Value>(&element, 1), loc);
}

bool key_matches(State& st, const KeyArgs& k, Value item, Value element, SourceLoc loc) {
  Value x = apply_key(st, k, element, loc);
  Value pair[2] = {item, x};
  if (!k.test_not.is_nil()) return !truthy(st.funcall(k.test_not, pair, loc));
  if (k.test.is_nil()) return eql(item, x);
  return truthy(st.funcall(k.test, pair, loc));
}

Value& array_element(Value array, std::span<const Value> indices, SourceLoc loc) {
  if (!array.is_kind(Kind::Vector)) type_error(array, "ARRAY", loc);
  auto& vec = const_cast<Vector&>(*static_cast<const Vector*>(array.as_object()));
  size_t rank = vec.dimensions.empty() ? 1 : vec.dimensions.size();
  if (indices.size() != rank)
    throw Error(fmt::format("wrong number of subscripts, {}, for an array of rank {}", indices.size(), rank), loc);
  size_t index = 0;
  for (size_t axis = 0; axis < rank; ++axis) {
    size_t dim = vec.dimensions.empty() ? vec.items.size() : vec.dimensions[axis];
    Value i = indices[axis];
    if (!i.is_fixnum() || i.as_fixnum() < 0 || static_cast<size_t>(i.as_fixnum()) >= dim)
      throw Error(fmt::format("invalid index {} for axis {} of an array of dimension {}", print(i), axis, dim), loc);
    index = index * dim + static_cast<size_t>(i.as_fixnum());
  }
  return vec.items[index];
}

std::vector<Value> sequence_items(Value seq, SourceLoc loc) {
  if (seq.is_list()) {
    require_list(seq, loc);
    return to_vector(seq);
  }
  if (seq.is_kind(Kind::Vector)) return static_cast<const Vector*>(seq.as_object())->items;
  type_error(seq, "SEQUENCE", loc);
}

Value sequence_like(Value like, const std::vector<Value>& items) {
  if (like.is_kind(Kind::Vector)) return Heap::global().vector(items);
  return list_from(items);
}

void merge_sort(State& st, std::vector<Value>& items, Value pred, Value key, SourceLoc loc) {
  std::vector<Value> keys(items.size());
  KeyArgs k;
  k.key = key;
  for (size_t i = 0; i < items.size(); ++i) keys[i] = apply_key(st, k, items[i], loc);
  std::vector<size_t> order(items.size()), tmp(items.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Bottom-up merge: an element of the right run goes first only if pred(right, left).
  for (size_t width = 1; width < order.size(); width *= 2) {
    for (size_t lo = 0; lo < order.size(); lo += 2 * width) {
      size_t mid = std::min(lo + width, order.size()), hi = std::min(lo + 2 * width, order.size());
      size_t a = lo, b = mid, out = lo;
      while (a < mid && b < hi) {
        Value pair[2] = {keys[order[b]], keys[order[a]]};
        tmp[out++] = truthy(st.funcall(pred, pair, loc)) ? order[b++] : order[a++];
      }
      while (a < mid) tmp[out++] = order[a++];
      while (b < hi) tmp[out++] = order[b++];
    }
    order.swap(tmp);
  }
  std::vector<Value> sorted(items.size());
  for (size_t i = 0; i < order.size(); ++i) sorted[i] = items[order[i]];
  items.swap(sorted);
}

namespace {

Value length_fn(State&, Args a, SourceLoc loc) {
  if (a[0].is_string()) return Value::fixnum(static_cast<int64_t>(as_string(a[0]).size()));
  if (a[0].is_kind(Kind::Vector)) return Value::fixnum(static_cast<int64_t>(static_cast<const Vector*>(a[0].as_object())->items.size()));
  const size_t n = list_length(a[0], loc);  // first, so that a circular list says LENGTH
  require_list(a[0], loc);
  return Value::fixnum(static_cast<int64_t>(n));
}
Value elt_fn(State&, Args a, SourceLoc loc) {
  if (a[0].is_kind(Kind::Vector)) return array_element(a[0], a.subspan(1, 1), loc);
  std::vector<Value> items = sequence_items(a[0], loc);
  if (!a[1].is_fixnum() || a[1].as_fixnum() < 0 || static_cast<size_t>(a[1].as_fixnum()) >= items.size())
    throw Error(fmt::format("invalid index {} for a sequence of length {}", print(a[1]), items.size()), loc);
  return items[static_cast<size_t>(a[1].as_fixnum())];
}
Value reverse_fn(State&, Args a, SourceLoc loc) {
  if (a[0].is_string()) return Heap::global().string(std::string(as_string(a[0]).rbegin(), as_string(a[0]).rend()));
  std::vector<Value> items = sequence_items(a[0], loc);
  std::reverse(items.begin(), items.end());
  return sequence_like(a[0], items);
}

enum class Select { Item, If, IfNot };
template <Select sel>
bool selected(State& st, const KeyArgs& k, Value probe, Value element, SourceLoc loc) {
  if constexpr (sel == Select::Item) {
    return key_matches(st, k, probe, element, loc);
  } else {
    Value x = apply_key(st, k, element, loc);
    bool r = truthy(st.funcall(probe, std::span<const Value>(&x, 1), loc));
    return sel == Select::If ? r : !r;
  }
}

template <Select sel>
Value remove_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("REMOVE"), loc);
  std::vector<Value> out;
  for (Value v : sequence_items(a[1], loc))
    if (!selected<sel>(st, k, a[0], v, loc)) out.push_back(v);
  return sequence_like(a[1], out);
}

Value remove_duplicates_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(1), intern("REMOVE-DUPLICATES"), loc);
  std::vector<Value> items = sequence_items(a[0], loc), out;
  // Without :from-end the LAST occurrence of each element is kept (SBCL's order).
  for (size_t i = 0; i < items.size(); ++i) {
    bool dup = false;
    Value key = apply_key(st, k, items[i], loc);
    size_t from = k.from_end ? 0 : i + 1, to = k.from_end ? i : items.size();
    for (size_t j = from; j < to && !dup; ++j) dup = key_matches(st, k, key, items[j], loc);
    if (!dup) out.push_back(items[i]);
  }
  return sequence_like(a[0], out);
}

template <Select sel>
Value find_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("FIND"), loc);
  std::vector<Value> items = sequence_items(a[1], loc);
  if (k.from_end) std::reverse(items.begin(), items.end());
  for (Value v : items)
    if (selected<sel>(st, k, a[0], v, loc)) return v;
  return NIL;
}

template <Select sel>
Value position_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("POSITION"), loc);
  std::vector<Value> items = sequence_items(a[1], loc);
  for (size_t n = 0; n < items.size(); ++n) {
    size_t i = k.from_end ? items.size() - 1 - n : n;
    if (selected<sel>(st, k, a[0], items[i], loc)) return Value::fixnum(static_cast<int64_t>(i));
  }
  return NIL;
}

template <Select sel>
Value count_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("COUNT"), loc);
  int64_t n = 0;
  for (Value v : sequence_items(a[1], loc))
    if (selected<sel>(st, k, a[0], v, loc)) ++n;
  return Value::fixnum(n);
}

Value sort_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("SORT"), loc);
  std::vector<Value> items = sequence_items(a[0], loc);
  merge_sort(st, items, a[1], k.key, loc);
  if (a[0].is_kind(Kind::Vector)) {
    const_cast<Vector*>(static_cast<const Vector*>(a[0].as_object()))->items = items;
    return a[0];
  }
  return list_from(items);
}

// SOME / EVERY / NOTANY / NOTEVERY over one or more sequences.
enum class Quant { Some, Every, NotAny, NotEvery };
template <Quant q>
Value quantifier(State& st, Args a, SourceLoc loc) {
  std::vector<std::vector<Value>> seqs;
  size_t n = SIZE_MAX;
  for (size_t i = 1; i < a.size(); ++i) {
    seqs.push_back(sequence_items(a[i], loc));
    n = std::min(n, seqs.back().size());
  }
  std::vector<Value> call(seqs.size());
  for (size_t i = 0; i < n; ++i) {
    for (size_t s = 0; s < seqs.size(); ++s) call[s] = seqs[s][i];
    Value r = st.funcall(a[0], call, loc);
    if constexpr (q == Quant::Some) { if (truthy(r)) return r; }
    if constexpr (q == Quant::Every) { if (!truthy(r)) return NIL; }
    if constexpr (q == Quant::NotAny) { if (truthy(r)) return NIL; }
    if constexpr (q == Quant::NotEvery) { if (!truthy(r)) return T; }
  }
  if constexpr (q == Quant::Some) return NIL;
  if constexpr (q == Quant::NotEvery) return NIL;
  return T;
}

Value reduce_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("REDUCE"), loc);
  std::vector<Value> items = sequence_items(a[1], loc);
  for (Value& v : items) v = apply_key(st, k, v, loc);
  if (k.from_end) std::reverse(items.begin(), items.end());
  if (k.initial_value != kUnbound) items.insert(items.begin(), k.initial_value);
  if (items.empty()) return st.funcall(a[0], {}, loc);
  Value acc = items[0];
  for (size_t i = 1; i < items.size(); ++i) {
    Value pair[2] = {acc, items[i]};
    if (k.from_end) std::swap(pair[0], pair[1]);
    acc = st.funcall(a[0], pair, loc);
  }
  return acc;
}

Value subseq_fn(State&, Args a, SourceLoc loc) {
  auto bound = [&](Value v, size_t dflt, size_t size) -> size_t {
    if (v.is_nil()) return dflt;
    if (!v.is_fixnum() || v.as_fixnum() < 0 || static_cast<size_t>(v.as_fixnum()) > size)
      throw Error(fmt::format("bounding index {} is out of range for a sequence of length {}", print(v), size), loc);
    return static_cast<size_t>(v.as_fixnum());
  };
  if (a[0].is_string()) {
    const std::string& s = as_string(a[0]);
    size_t start = bound(a[1], 0, s.size()), end = bound(a.size() > 2 ? a[2] : NIL, s.size(), s.size());
    if (start > end) throw Error("SUBSEQ start is after end", loc);
    return Heap::global().string(s.substr(start, end - start));
  }
  std::vector<Value> items = sequence_items(a[0], loc);
  size_t start = bound(a[1], 0, items.size()), end = bound(a.size() > 2 ? a[2] : NIL, items.size(), items.size());
  if (start > end) throw Error("SUBSEQ start is after end", loc);
  return sequence_like(a[0], std::vector<Value>(items.begin() + static_cast<std::ptrdiff_t>(start),
                                                items.begin() + static_cast<std::ptrdiff_t>(end)));
}

}  // namespace

void register_sequence_builtins(State& st) {
  st.native("LENGTH", length_fn, 1, 1);
  st.native("ELT", elt_fn, 2, 2);
  st.native("REVERSE", reverse_fn, 1, 1);
  st.native("NREVERSE", reverse_fn, 1, 1);
  st.native("REMOVE", remove_fn<Select::Item>, 2);
  st.native("REMOVE-IF", remove_fn<Select::If>, 2);
  st.native("REMOVE-IF-NOT", remove_fn<Select::IfNot>, 2);
  st.native("DELETE", remove_fn<Select::Item>, 2);
  st.native("DELETE-IF", remove_fn<Select::If>, 2);
  st.native("DELETE-IF-NOT", remove_fn<Select::IfNot>, 2);
  st.native("REMOVE-DUPLICATES", remove_duplicates_fn, 1);
  st.native("DELETE-DUPLICATES", remove_duplicates_fn, 1);
  st.native("FIND", find_fn<Select::Item>, 2);
  st.native("FIND-IF", find_fn<Select::If>, 2);
  st.native("FIND-IF-NOT", find_fn<Select::IfNot>, 2);
  st.native("POSITION", position_fn<Select::Item>, 2);
  st.native("POSITION-IF", position_fn<Select::If>, 2);
  st.native("POSITION-IF-NOT", position_fn<Select::IfNot>, 2);
  st.native("COUNT", count_fn<Select::Item>, 2);
  st.native("COUNT-IF", count_fn<Select::If>, 2);
  st.native("COUNT-IF-NOT", count_fn<Select::IfNot>, 2);
  st.native("SORT", sort_fn, 2);
  st.native("STABLE-SORT", sort_fn, 2);
  st.native("SOME", quantifier<Quant::Some>, 2);
  st.native("EVERY", quantifier<Quant::Every>, 2);
  st.native("NOTANY", quantifier<Quant::NotAny>, 2);
  st.native("NOTEVERY", quantifier<Quant::NotEvery>, 2);
  st.native("REDUCE", reduce_fn, 2);
  st.native("SUBSEQ", subseq_fn, 2, 3);
}

}  // namespace sc::lisp
