// Numeric functions of the subset (arithmetic semantics in lisp/numbers.cpp).
#include "lisp/interpreter_state.hpp"
#include "lisp/numbers.hpp"

namespace sc::lisp {

namespace {

using Args = std::span<const Value>;

Value plus(State&, Args a, SourceLoc loc) {
  Value r = Value::fixnum(0);
  for (Value v : a) r = num::add(r, v, loc);
  if (a.size() == 1) num::require_number(a[0], loc);
  return r;
}
Value times(State&, Args a, SourceLoc loc) {
  Value r = Value::fixnum(1);
  for (Value v : a) r = num::mul(r, v, loc);
  if (a.size() == 1) num::require_number(a[0], loc);
  return r;
}
Value minus(State&, Args a, SourceLoc loc) {
  if (a.size() == 1) return num::negate(a[0], loc);
  Value r = a[0];
  for (size_t i = 1; i < a.size(); ++i) r = num::sub(r, a[i], loc);
  return r;
}
Value divide(State&, Args a, SourceLoc loc) {
  if (a.size() == 1) return num::reciprocal(a[0], loc);
  Value r = a[0];
  for (size_t i = 1; i < a.size(); ++i) r = num::div(r, a[i], loc);
  return r;
}

template <typename Pred>
Value chain(Args a, SourceLoc loc, Pred pred) {
  for (Value v : a) num::require_real(v, loc);
  for (size_t i = 0; i + 1 < a.size(); ++i)
    if (!pred(num::compare(a[i], a[i + 1], loc))) return NIL;
  return T;
}
Value lt(State&, Args a, SourceLoc loc) { return chain(a, loc, [](int c) { return c < 0; }); }
Value gt(State&, Args a, SourceLoc loc) { return chain(a, loc, [](int c) { return c > 0; }); }
Value le(State&, Args a, SourceLoc loc) { return chain(a, loc, [](int c) { return c <= 0; }); }
Value ge(State&, Args a, SourceLoc loc) { return chain(a, loc, [](int c) { return c >= 0; }); }
Value num_eq(State&, Args a, SourceLoc loc) {
  for (Value v : a) num::require_number(v, loc);
  for (size_t i = 0; i + 1 < a.size(); ++i)
    if (!num::equal(a[i], a[i + 1], loc)) return NIL;
  return T;
}
Value num_ne(State&, Args a, SourceLoc loc) {  // all pairwise different
  for (Value v : a) num::require_number(v, loc);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = i + 1; j < a.size(); ++j)
      if (num::equal(a[i], a[j], loc)) return NIL;
  return T;
}

Value one_plus(State&, Args a, SourceLoc loc) { return num::add(a[0], Value::fixnum(1), loc); }
Value one_minus(State&, Args a, SourceLoc loc) { return num::sub(a[0], Value::fixnum(1), loc); }

// MAX / MIN return the winning argument itself, as SBCL does.
Value max_fn(State&, Args a, SourceLoc loc) {
  Value best = a[0];
  num::require_real(best, loc);
  for (size_t i = 1; i < a.size(); ++i)
    if (num::compare(a[i], best, loc) > 0) best = a[i];
  return best;
}
Value min_fn(State&, Args a, SourceLoc loc) {
  Value best = a[0];
  num::require_real(best, loc);
  for (size_t i = 1; i < a.size(); ++i)
    if (num::compare(a[i], best, loc) < 0) best = a[i];
  return best;
}
Value abs_fn(State&, Args a, SourceLoc loc) { return num::abs(a[0], loc); }

template <num::Rounding mode>
Value round_fn(State&, Args a, SourceLoc loc) { return num::quotient(a[0], a.size() > 1 ? &a[1] : nullptr, mode, loc); }
template <num::Rounding mode>
Value fround_fn(State&, Args a, SourceLoc loc) {
  return num::float_quotient(a[0], a.size() > 1 ? &a[1] : nullptr, mode, loc);
}
Value mod_fn(State&, Args a, SourceLoc loc) { return num::mod(a[0], a[1], loc); }
Value rem_fn(State&, Args a, SourceLoc loc) { return num::rem(a[0], a[1], loc); }
Value sqrt_fn(State&, Args a, SourceLoc loc) { return num::sqrt(a[0], loc); }
Value expt_fn(State&, Args a, SourceLoc loc) { return num::expt(a[0], a[1], loc); }
Value exp_fn(State&, Args a, SourceLoc loc) { return num::exp(a[0], loc); }
Value log_fn(State&, Args a, SourceLoc loc) { return num::log(a[0], a.size() > 1 ? &a[1] : nullptr, loc); }
Value float_fn(State&, Args a, SourceLoc loc) { return num::to_float(a[0], a.size() > 1 ? &a[1] : nullptr, loc); }
Value gcd_fn(State&, Args a, SourceLoc loc) {
  Value r = Value::fixnum(0);
  for (Value v : a) r = num::gcd(r, v, loc);
  return r;
}
Value signum_fn(State&, Args a, SourceLoc loc) {
  Value x = a[0];
  if (num::zerop(x, loc)) return x;
  Value one = num::plusp(x, loc) ? Value::fixnum(1) : Value::fixnum(-1);
  return x.is_fixnum() || is_integer(x) || x.is_kind(Kind::Ratio) ? one : num::to_float(one, &x, loc);
}

Value zerop(State&, Args a, SourceLoc loc) { return boolean(num::zerop(a[0], loc)); }
Value plusp(State&, Args a, SourceLoc loc) { return boolean(num::plusp(a[0], loc)); }
Value minusp(State&, Args a, SourceLoc loc) { return boolean(num::minusp(a[0], loc)); }
Value evenp(State&, Args a, SourceLoc loc) {
  num::require_integer(a[0], loc);
  return boolean(integer_value(a[0]) % 2 == 0);
}
Value oddp(State&, Args a, SourceLoc loc) {
  num::require_integer(a[0], loc);
  return boolean(integer_value(a[0]) % 2 != 0);
}
Value numberp(State&, Args a, SourceLoc) { return boolean(a[0].is_number()); }
Value integerp(State&, Args a, SourceLoc) { return boolean(is_integer(a[0])); }
Value rationalp(State&, Args a, SourceLoc) { return boolean(is_integer(a[0]) || a[0].is_kind(Kind::Ratio)); }
Value floatp(State&, Args a, SourceLoc) { return boolean(a[0].is_single() || a[0].is_kind(Kind::Double)); }

}  // namespace

void register_number_builtins(State& st) {
  using R = num::Rounding;
  st.native("+", plus, 0);
  st.native("*", times, 0);
  st.native("-", minus, 1);
  st.native("/", divide, 1);
  st.native("<", lt, 1);
  st.native(">", gt, 1);
  st.native("<=", le, 1);
  st.native(">=", ge, 1);
  st.native("=", num_eq, 1);
  st.native("/=", num_ne, 1);
  st.native("1+", one_plus, 1, 1);
  st.native("1-", one_minus, 1, 1);
  st.native("MAX", max_fn, 1);
  st.native("MIN", min_fn, 1);
  st.native("ABS", abs_fn, 1, 1);
  st.native("FLOOR", round_fn<R::Floor>, 1, 2);
  st.native("CEILING", round_fn<R::Ceiling>, 1, 2);
  st.native("TRUNCATE", round_fn<R::Truncate>, 1, 2);
  st.native("ROUND", round_fn<R::Round>, 1, 2);
  st.native("FFLOOR", fround_fn<R::Floor>, 1, 2);
  st.native("FCEILING", fround_fn<R::Ceiling>, 1, 2);
  st.native("FTRUNCATE", fround_fn<R::Truncate>, 1, 2);
  st.native("FROUND", fround_fn<R::Round>, 1, 2);
  st.native("MOD", mod_fn, 2, 2);
  st.native("REM", rem_fn, 2, 2);
  st.native("SQRT", sqrt_fn, 1, 1);
  st.native("EXPT", expt_fn, 2, 2);
  st.native("EXP", exp_fn, 1, 1);
  st.native("LOG", log_fn, 1, 2);
  st.native("FLOAT", float_fn, 1, 2);
  st.native("GCD", gcd_fn, 0);
  st.native("SIGNUM", signum_fn, 1, 1);
  st.native("ZEROP", zerop, 1, 1);
  st.native("PLUSP", plusp, 1, 1);
  st.native("MINUSP", minusp, 1, 1);
  st.native("EVENP", evenp, 1, 1);
  st.native("ODDP", oddp, 1, 1);
  st.native("NUMBERP", numberp, 1, 1);
  st.native("REALP", numberp, 1, 1);
  st.native("INTEGERP", integerp, 1, 1);
  st.native("RATIONALP", rationalp, 1, 1);
  st.native("FLOATP", floatp, 1, 1);
}

}  // namespace sc::lisp
