// List functions: constructors, accessors, predicates, MEMBER / ASSOC / set operations,
// mapping, FUNCALL and APPLY.
#include "lisp/list_walk.hpp"
#include "lisp/printer.hpp"
#include "lisp/sequences.hpp"
#include "support/stack.hpp"

namespace sc::lisp {

namespace {

using Args = std::span<const Value>;
Heap& heap() { return Heap::global(); }

Value list_arg(Value v, SourceLoc loc) {
  if (!v.is_list()) type_error(v, "LIST", loc);
  return v;
}
// CAR/CDR of a list-typed value (NIL for NIL).
Value car_of(Value v, SourceLoc loc) { return car(list_arg(v, loc)); }
Value cdr_of(Value v, SourceLoc loc) { return cdr(list_arg(v, loc)); }

Value car_fn(State&, Args a, SourceLoc loc) { return car_of(a[0], loc); }
Value cdr_fn(State&, Args a, SourceLoc loc) { return cdr_of(a[0], loc); }
template <size_t n>
Value nth_fixed(State&, Args a, SourceLoc loc) {
  Value l = a[0];
  for (size_t i = 0; i < n; ++i) l = cdr_of(l, loc);
  return car_of(l, loc);
}
// CxxR by path: letters read right to left ("ADD" in CADDR = cdr, cdr, car).
template <char... path>
Value cxr(State&, Args a, SourceLoc loc) {
  Value v = a[0];
  constexpr char ops[] = {path...};
  for (size_t i = sizeof...(path); i-- > 0;) v = ops[i] == 'A' ? car_of(v, loc) : cdr_of(v, loc);
  return v;
}

Value cons_fn(State&, Args a, SourceLoc) { return heap().cons(a[0], a[1]); }
Value list_fn(State&, Args a, SourceLoc) { return list_from(a); }
Value list_star(State&, Args a, SourceLoc) {
  return list_from(a.first(a.size() - 1), a.back());
}
Value nth_fn(State&, Args a, SourceLoc loc) {
  if (!a[0].is_fixnum() || a[0].as_fixnum() < 0) type_error(a[0], "UNSIGNED-BYTE", loc);
  Value l = a[1];
  for (int64_t i = a[0].as_fixnum(); i > 0; --i) l = cdr_of(l, loc);
  return car_of(l, loc);
}
Value nthcdr_fn(State&, Args a, SourceLoc loc) {
  if (!a[0].is_fixnum() || a[0].as_fixnum() < 0) type_error(a[0], "UNSIGNED-BYTE", loc);
  Value l = a[1];
  for (int64_t i = a[0].as_fixnum(); i > 0; --i) l = cdr_of(l, loc);
  return l;
}
Value last_fn(State&, Args a, SourceLoc loc) {
  Value l = list_arg(a[0], loc);
  size_t n = a.size() > 1 ? static_cast<size_t>(a[1].as_fixnum()) : 1;
  size_t len = 0;
  for (Value c = l; c.is_cons(); c = as_cons(c).cdr) ++len;
  for (size_t i = 0; i + n < len; ++i) l = as_cons(l).cdr;
  return l;
}
Value butlast_fn(State&, Args a, SourceLoc loc) {
  require_list(a[0], loc);
  std::vector<Value> items = to_vector(a[0]);
  size_t n = a.size() > 1 ? static_cast<size_t>(a[1].as_fixnum()) : 1;
  items.resize(items.size() > n ? items.size() - n : 0);
  return list_from(items);
}

Value null_fn(State&, Args a, SourceLoc) { return boolean(a[0].is_nil()); }
Value consp(State&, Args a, SourceLoc) { return boolean(a[0].is_cons()); }
Value listp(State&, Args a, SourceLoc) { return boolean(a[0].is_list()); }
Value atom(State&, Args a, SourceLoc) { return boolean(!a[0].is_cons()); }
Value endp(State&, Args a, SourceLoc loc) { return boolean(list_arg(a[0], loc).is_nil()); }

// A fresh copy of the proper list `l` whose last cdr is `tail` (APPEND copies all but its
// last argument), built front to back without an intermediate vector.
Value copy_onto(Value l, Value tail) {
  if (!l.is_cons()) return tail;
  Value head = Heap::global().cons(as_cons(l).car, NIL);
  Value last = head;
  for (l = as_cons(l).cdr; l.is_cons(); l = as_cons(l).cdr) {
    Value cell = Heap::global().cons(as_cons(l).car, NIL);
    as_cons_mut(last).cdr = cell;
    last = cell;
  }
  as_cons_mut(last).cdr = tail;
  return head;
}

Value append_fn(State&, Args a, SourceLoc loc) {
  if (a.empty()) return NIL;
  Value result = a.back();
  for (size_t i = a.size() - 1; i-- > 0;) {
    require_list(a[i], loc);
    result = copy_onto(a[i], result);
  }
  return result;
}
Value nconc_fn(State& st, Args a, SourceLoc loc) { return append_fn(st, a, loc); }
Value copy_list(State&, Args a, SourceLoc loc) {
  Value l = list_arg(a[0], loc);
  std::vector<Value> items;
  for (; l.is_cons(); l = as_cons(l).cdr) items.push_back(as_cons(l).car);
  return list_from(items, l);
}
// Down the cdrs by iteration, into the cars by guarded recursion.
Value copy_tree_of(Value v) {
  std::vector<Value> items;
  CdrCycleCheck cycle;
  for (; v.is_cons(); v = as_cons(v).cdr) {
    if (cycle.seen(v)) circular_list_error("COPY-TREE");
    items.push_back(v);
  }
  Value result = v;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    if (as_cons(*it).car.is_cons()) check_stack_room("COPY-TREE");
    result = heap().cons(copy_tree_of(as_cons(*it).car), result, as_cons(*it).car_loc);
  }
  return result;
}
Value copy_tree(State&, Args a, SourceLoc) { return copy_tree_of(a[0]); }
Value acons(State&, Args a, SourceLoc) { return heap().cons(heap().cons(a[0], a[1]), a[2]); }

// MEMBER / ASSOC / RASSOC / ADJOIN and their -IF variants.
Value member_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("MEMBER"), loc);
  for (Value l = list_arg(a[1], loc); l.is_cons(); l = as_cons(l).cdr)
    if (key_matches(st, k, a[0], as_cons(l).car, loc)) return l;
  return NIL;
}
template <bool want>
Value member_if(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("MEMBER-IF"), loc);
  for (Value l = list_arg(a[1], loc); l.is_cons(); l = as_cons(l).cdr) {
    Value x = apply_key(st, k, as_cons(l).car, loc);
    if (truthy(st.funcall(a[0], std::span<const Value>(&x, 1), loc)) == want) return l;
  }
  return NIL;
}
template <bool by_cdr>
Value assoc_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern(by_cdr ? "RASSOC" : "ASSOC"), loc);
  for (Value l = list_arg(a[1], loc); l.is_cons(); l = as_cons(l).cdr) {
    Value pair = as_cons(l).car;
    if (pair.is_nil()) continue;
    if (!pair.is_cons()) type_error(pair, "LIST", loc);
    if (key_matches(st, k, a[0], by_cdr ? as_cons(pair).cdr : as_cons(pair).car, loc)) return pair;
  }
  return NIL;
}
Value assoc_if(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("ASSOC-IF"), loc);
  for (Value l = list_arg(a[1], loc); l.is_cons(); l = as_cons(l).cdr) {
    Value pair = as_cons(l).car;
    if (!pair.is_cons()) continue;
    Value x = apply_key(st, k, as_cons(pair).car, loc);
    if (truthy(st.funcall(a[0], std::span<const Value>(&x, 1), loc))) return pair;
  }
  return NIL;
}
bool in_list(State& st, const KeyArgs& k, Value item, Value l, SourceLoc loc) {
  Value key = apply_key(st, k, item, loc);
  for (; l.is_cons(); l = as_cons(l).cdr)
    if (key_matches(st, k, key, as_cons(l).car, loc)) return true;
  return false;
}
Value adjoin_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("ADJOIN"), loc);
  require_list(a[1], loc);
  return in_list(st, k, a[0], a[1], loc) ? a[1] : heap().cons(a[0], a[1]);
}
// UNION / INTERSECTION / SET-DIFFERENCE push the selected elements of the first list, in
// order, onto the result, as SBCL's list versions do (so they come out reversed).
Value select_onto(State& st, Args a, SourceLoc loc, const char* name, bool keep_members, Value start) {
  KeyArgs k = parse_keys(a.subspan(2), intern(name), loc);
  require_list(a[0], loc);
  require_list(a[1], loc);
  Value out = start;
  for (Value x : ListRange(a[0]))
    if (in_list(st, k, x, a[1], loc) == keep_members) out = heap().cons(x, out);
  return out;
}
Value union_fn(State& st, Args a, SourceLoc loc) {
  if (a[0].is_nil()) return a[1];
  if (a[1].is_nil()) return a[0];
  return select_onto(st, a, loc, "UNION", false, a[1]);
}
Value intersection_fn(State& st, Args a, SourceLoc loc) { return select_onto(st, a, loc, "INTERSECTION", true, NIL); }
Value set_difference_fn(State& st, Args a, SourceLoc loc) {
  if (a[1].is_nil()) return a[0];
  return select_onto(st, a, loc, "SET-DIFFERENCE", false, NIL);
}
Value subsetp_fn(State& st, Args a, SourceLoc loc) {
  KeyArgs k = parse_keys(a.subspan(2), intern("SUBSETP"), loc);
  for (Value x : ListRange(list_arg(a[0], loc)))
    if (!in_list(st, k, x, a[1], loc)) return NIL;
  return T;
}

// Mapping over one or more lists.
enum class MapMode { Collect, Ignore, Concatenate };
template <MapMode mode, bool on_cells>
Value map_lists(State& st, Args a, SourceLoc loc) {
  Value fn = a[0];
  std::vector<Value> cursors(a.begin() + 1, a.end());
  for (Value c : cursors) require_list(c, loc);
  std::vector<Value> results, call(cursors.size());
  while (true) {
    for (size_t i = 0; i < cursors.size(); ++i) {
      if (!cursors[i].is_cons()) goto done;
      call[i] = on_cells ? cursors[i] : as_cons(cursors[i]).car;
      cursors[i] = as_cons(cursors[i]).cdr;
    }
    {
      Value r = st.funcall(fn, call, loc);
      if (mode != MapMode::Ignore) results.push_back(r);
    }
  }
done:
  if (mode == MapMode::Ignore) return a[1];
  if (mode == MapMode::Collect) return list_from(results);
  Value out = NIL;
  for (size_t i = results.size(); i-- > 0;) out = list_from(to_vector(results[i]), out);
  return out;
}

Value funcall_fn(State& st, Args a, SourceLoc loc) { return st.funcall(a[0], a.subspan(1), loc); }
Value apply_fn(State& st, Args a, SourceLoc loc) {
  std::vector<Value> args(a.begin() + 1, a.end() - 1);
  Value spread = a.back();
  require_list(spread, loc);
  for (Value v : ListRange(spread)) args.push_back(v);
  return st.funcall(a[0], args, loc);
}
Value identity(State&, Args a, SourceLoc) { return a[0]; }

Value getf_fn(State&, Args a, SourceLoc loc) {
  for (Value l = list_arg(a[0], loc); l.is_cons() && cdr(l).is_cons(); l = cdr(cdr(l)))
    if (car(l) == a[1]) return car(cdr(l));
  return a.size() > 2 ? a[2] : NIL;
}

}  // namespace

void require_list(Value v, SourceLoc loc) {
  Value c = v;
  CdrCycleCheck cycle;
  for (; c.is_cons(); c = as_cons(c).cdr)
    if (cycle.seen(c)) circular_list_error("expected a proper list", loc);
  if (!c.is_nil()) type_error(v, "LIST", loc);
}

void register_list_builtins(State& st) {
  st.native("CAR", car_fn, 1, 1);
  st.native("CDR", cdr_fn, 1, 1);
  st.native("REST", cdr_fn, 1, 1);
  st.native("FIRST", nth_fixed<0>, 1, 1);
  st.native("SECOND", nth_fixed<1>, 1, 1);
  st.native("THIRD", nth_fixed<2>, 1, 1);
  st.native("FOURTH", nth_fixed<3>, 1, 1);
  st.native("FIFTH", nth_fixed<4>, 1, 1);
  st.native("SIXTH", nth_fixed<5>, 1, 1);
  st.native("SEVENTH", nth_fixed<6>, 1, 1);
  st.native("EIGHTH", nth_fixed<7>, 1, 1);
  st.native("NINTH", nth_fixed<8>, 1, 1);
  st.native("TENTH", nth_fixed<9>, 1, 1);
  st.native("CAAR", cxr<'A', 'A'>, 1, 1);
  st.native("CADR", cxr<'A', 'D'>, 1, 1);
  st.native("CDAR", cxr<'D', 'A'>, 1, 1);
  st.native("CDDR", cxr<'D', 'D'>, 1, 1);
  st.native("CADDR", cxr<'A', 'D', 'D'>, 1, 1);
  st.native("CDDDR", cxr<'D', 'D', 'D'>, 1, 1);
  st.native("CAADR", cxr<'A', 'A', 'D'>, 1, 1);
  st.native("CDADR", cxr<'D', 'A', 'D'>, 1, 1);
  st.native("CADAR", cxr<'A', 'D', 'A'>, 1, 1);
  st.native("CADDDR", cxr<'A', 'D', 'D', 'D'>, 1, 1);
  st.native("CONS", cons_fn, 2, 2);
  st.native("LIST", list_fn, 0);
  st.native("LIST*", list_star, 1);
  st.native("NTH", nth_fn, 2, 2);
  st.native("NTHCDR", nthcdr_fn, 2, 2);
  st.native("LAST", last_fn, 1, 2);
  st.native("BUTLAST", butlast_fn, 1, 2);
  st.native("NULL", null_fn, 1, 1);
  st.native("NOT", null_fn, 1, 1);
  st.native("CONSP", consp, 1, 1);
  st.native("LISTP", listp, 1, 1);
  st.native("ATOM", atom, 1, 1);
  st.native("ENDP", endp, 1, 1);
  st.native("APPEND", append_fn, 0);
  st.native("NCONC", nconc_fn, 0);
  st.native("COPY-LIST", copy_list, 1, 1);
  st.native("COPY-TREE", copy_tree, 1, 1);
  st.native("ACONS", acons, 3, 3);
  st.native("MEMBER", member_fn, 2);
  st.native("MEMBER-IF", member_if<true>, 2);
  st.native("MEMBER-IF-NOT", member_if<false>, 2);
  st.native("ASSOC", assoc_fn<false>, 2);
  st.native("RASSOC", assoc_fn<true>, 2);
  st.native("ASSOC-IF", assoc_if, 2);
  st.native("ADJOIN", adjoin_fn, 2);
  st.native("UNION", union_fn, 2);
  st.native("INTERSECTION", intersection_fn, 2);
  st.native("SET-DIFFERENCE", set_difference_fn, 2);
  st.native("SUBSETP", subsetp_fn, 2);
  st.native("MAPCAR", map_lists<MapMode::Collect, false>, 2);
  st.native("MAPC", map_lists<MapMode::Ignore, false>, 2);
  st.native("MAPCAN", map_lists<MapMode::Concatenate, false>, 2);
  st.native("MAPLIST", map_lists<MapMode::Collect, true>, 2);
  st.native("MAPL", map_lists<MapMode::Ignore, true>, 2);
  st.native("FUNCALL", funcall_fn, 1);
  st.native("APPLY", apply_fn, 2);
  st.native("IDENTITY", identity, 1, 1);
  st.native("GETF", getf_fn, 2, 3);
}

}  // namespace sc::lisp
