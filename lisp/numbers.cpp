#include "lisp/numbers.hpp"

#include <cmath>

#include "lisp/printer.hpp"
#include "support/diagnostic.hpp"

namespace sc::lisp::num {

namespace {

// Contagion rank of a number: the result type of a binary operation is the higher rank.
enum Rank { Integer = 0, Rational = 1, Single = 2, Double = 3 };

Rank rank_of(Value v) {
  if (v.is_fixnum()) return Integer;
  if (v.is_single()) return Single;
  switch (v.as_object()->kind) {
    case Kind::Double: return Double;
    case Kind::Ratio: return Rational;
    default: return Integer;  // Bignum
  }
}

[[noreturn]] void type_error(Value v, const char* type, SourceLoc loc) {
  throw Error(fmt::format("The value {} is not of type {}", print(v), type), loc);
}

[[noreturn]] void range_error(SourceLoc loc) {
  throw Error("integer arithmetic exceeds the supported range (128-bit integers)", loc);
}

[[noreturn]] void division_by_zero(SourceLoc loc) { throw Error("arithmetic error DIVISION-BY-ZERO signalled", loc); }

// Numerator and denominator of a rational.
struct Q {
  int128 num;
  int128 den;
};
Q rational_of(Value v) {
  if (v.is_kind(Kind::Ratio)) return {as_ratio(v).num, as_ratio(v).den};
  return {integer_value(v), 1};
}

int128 abs128(int128 x) { return x < 0 ? -x : x; }
int128 gcd128(int128 a, int128 b) {
  a = abs128(a);
  b = abs128(b);
  while (b != 0) {
    int128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}

int128 checked_mul(int128 a, int128 b, SourceLoc loc) {
  int128 r;
  if (__builtin_mul_overflow(a, b, &r)) range_error(loc);
  return r;
}
int128 checked_add(int128 a, int128 b, SourceLoc loc) {
  int128 r;
  if (__builtin_add_overflow(a, b, &r)) range_error(loc);
  return r;
}

Value make_rational(int128 num, int128 den, SourceLoc loc) {
  if (den == 0) division_by_zero(loc);
  if (den < 0) {
    num = -num;
    den = -den;
  }
  int128 g = gcd128(num, den);
  if (g > 1) {
    num /= g;
    den /= g;
  }
  if (den == 1) return make_integer(num);
  constexpr int128 kMax = INT64_MAX;
  if (abs128(num) > kMax || den > kMax) throw Error("ratio exceeds the supported range (64-bit parts)", loc);
  return Heap::global().ratio(static_cast<int64_t>(num), static_cast<int64_t>(den));
}

long double to_ld(Value v) {
  if (v.is_fixnum()) return static_cast<long double>(v.as_fixnum());
  if (v.is_single()) return v.as_single();
  switch (v.as_object()->kind) {
    case Kind::Double: return as_double(v);
    case Kind::Ratio: return static_cast<long double>(as_ratio(v).num) / static_cast<long double>(as_ratio(v).den);
    default: return static_cast<long double>(integer_value(v));
  }
}
double to_d(Value v) {
  if (v.is_kind(Kind::Ratio)) return static_cast<double>(as_ratio(v).num) / static_cast<double>(as_ratio(v).den);
  return static_cast<double>(to_ld(v));
}
float to_f(Value v) {
  if (v.is_single()) return v.as_single();
  return static_cast<float>(to_d(v));
}

Value checked_single(float f, SourceLoc loc) {
  if (!std::isfinite(f)) throw Error("arithmetic error FLOATING-POINT-OVERFLOW signalled", loc);
  return Value::single(f);
}
Value checked_double(double d, SourceLoc loc) {
  if (!std::isfinite(d)) throw Error("arithmetic error FLOATING-POINT-OVERFLOW signalled", loc);
  return Heap::global().make_double(d);
}

enum class Op { Add, Sub, Mul, Div };

Value arith(Op op, Value a, Value b, SourceLoc loc) {
  require_number(a, loc);
  require_number(b, loc);
  Rank r = std::max(rank_of(a), rank_of(b));
  switch (r) {
    case Integer: {
      int128 x = integer_value(a), y = integer_value(b), out;
      switch (op) {
        case Op::Add:
          if (__builtin_add_overflow(x, y, &out)) range_error(loc);
          return make_integer(out);
        case Op::Sub:
          if (__builtin_sub_overflow(x, y, &out)) range_error(loc);
          return make_integer(out);
        case Op::Mul:
          if (__builtin_mul_overflow(x, y, &out)) range_error(loc);
          return make_integer(out);
        case Op::Div: return make_rational(x, y, loc);
      }
      break;
    }
    case Rational: {
      Q x = rational_of(a), y = rational_of(b);
      switch (op) {
        case Op::Add:
          return make_rational(checked_add(checked_mul(x.num, y.den, loc), checked_mul(y.num, x.den, loc), loc),
                               checked_mul(x.den, y.den, loc), loc);
        case Op::Sub:
          return make_rational(checked_add(checked_mul(x.num, y.den, loc), -checked_mul(y.num, x.den, loc), loc),
                               checked_mul(x.den, y.den, loc), loc);
        case Op::Mul: return make_rational(checked_mul(x.num, y.num, loc), checked_mul(x.den, y.den, loc), loc);
        case Op::Div: return make_rational(checked_mul(x.num, y.den, loc), checked_mul(x.den, y.num, loc), loc);
      }
      break;
    }
    case Single: {
      float x = to_f(a), y = to_f(b);
      switch (op) {
        case Op::Add: return checked_single(x + y, loc);
        case Op::Sub: return checked_single(x - y, loc);
        case Op::Mul: return checked_single(x * y, loc);
        case Op::Div:
          if (y == 0) division_by_zero(loc);
          return checked_single(x / y, loc);
      }
      break;
    }
    case Double: {
      double x = to_d(a), y = to_d(b);
      switch (op) {
        case Op::Add: return checked_double(x + y, loc);
        case Op::Sub: return checked_double(x - y, loc);
        case Op::Mul: return checked_double(x * y, loc);
        case Op::Div:
          if (y == 0) division_by_zero(loc);
          return checked_double(x / y, loc);
      }
      break;
    }
  }
  return NIL;
}

// A float result in the float type of `like` (double if `like` is double, else single).
Value float_like(long double x, Value like, SourceLoc loc) {
  if (rank_of(like) == Double) return checked_double(static_cast<double>(x), loc);
  return checked_single(static_cast<float>(x), loc);
}

int128 float_to_integer(long double x, SourceLoc loc) {
  if (!std::isfinite(x) || std::fabs(x) > 1.0e38L) range_error(loc);
  return static_cast<int128>(x);
}

// Floor division of integers.
int128 floor_div(int128 n, int128 d) {
  int128 q = n / d;
  if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
  return q;
}

int128 rounded_quotient(int128 n, int128 d, Rounding mode) {
  if (d < 0) {
    n = -n;
    d = -d;
  }
  int128 fl = floor_div(n, d);
  int128 r = n - fl * d;  // 0 <= r < d
  switch (mode) {
    case Rounding::Floor: return fl;
    case Rounding::Ceiling: return r == 0 ? fl : fl + 1;
    case Rounding::Truncate: return (n < 0 && r != 0) ? fl + 1 : fl;
    case Rounding::Round: {
      int128 twice = 2 * r;
      if (twice < d) return fl;
      if (twice > d) return fl + 1;
      return (fl % 2 == 0) ? fl : fl + 1;  // ties to even
    }
  }
  return fl;
}

long double round_float(long double x, Rounding mode) {
  switch (mode) {
    case Rounding::Floor: return std::floor(x);
    case Rounding::Ceiling: return std::ceil(x);
    case Rounding::Truncate: return std::trunc(x);
    case Rounding::Round: {
      long double fl = std::floor(x);
      long double diff = x - fl;
      if (diff < 0.5L) return fl;
      if (diff > 0.5L) return fl + 1;
      return std::fmod(fl, 2.0L) == 0 ? fl : fl + 1;
    }
  }
  return x;
}

}  // namespace

void require_number(Value v, SourceLoc loc) {
  if (!v.is_number()) type_error(v, "NUMBER", loc);
}
void require_real(Value v, SourceLoc loc) {
  if (!v.is_number()) type_error(v, "REAL", loc);
}
void require_integer(Value v, SourceLoc loc) {
  if (!is_integer(v)) type_error(v, "INTEGER", loc);
}

Value add(Value a, Value b, SourceLoc loc) {
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(a.as_fixnum() + b.as_fixnum());
  return arith(Op::Add, a, b, loc);
}
Value sub(Value a, Value b, SourceLoc loc) {
  if (a.is_fixnum() && b.is_fixnum()) return make_integer(a.as_fixnum() - b.as_fixnum());
  return arith(Op::Sub, a, b, loc);
}
Value mul(Value a, Value b, SourceLoc loc) {
  int64_t out;
  if (a.is_fixnum() && b.is_fixnum() && !__builtin_mul_overflow(a.as_fixnum(), b.as_fixnum(), &out))
    return make_integer(out);
  return arith(Op::Mul, a, b, loc);
}
Value div(Value a, Value b, SourceLoc loc) { return arith(Op::Div, a, b, loc); }
Value negate(Value a, SourceLoc loc) { return sub(Value::fixnum(0), a, loc); }
Value reciprocal(Value a, SourceLoc loc) { return div(Value::fixnum(1), a, loc); }

int compare(Value a, Value b, SourceLoc loc) {
  if (a.is_fixnum() && b.is_fixnum()) return (a.as_fixnum() > b.as_fixnum()) - (a.as_fixnum() < b.as_fixnum());
  require_real(a, loc);
  require_real(b, loc);
  Rank ra = rank_of(a), rb = rank_of(b);
  if (ra <= Rational && rb <= Rational) {
    Q x = rational_of(a), y = rational_of(b);
    int128 l = checked_mul(x.num, y.den, loc), r = checked_mul(y.num, x.den, loc);
    return (l > r) - (l < r);
  }
  if (ra == Rational || rb == Rational) {
    // Compare num/den with a float f as num against f*den.
    bool a_is_ratio = ra == Rational;
    Q q = rational_of(a_is_ratio ? a : b);
    long double f = to_ld(a_is_ratio ? b : a) * static_cast<long double>(q.den);
    long double n = static_cast<long double>(q.num);
    int c = (n > f) - (n < f);
    return a_is_ratio ? c : -c;
  }
  long double x = to_ld(a), y = to_ld(b);
  return (x > y) - (x < y);
}

bool equal(Value a, Value b, SourceLoc loc) {
  if (a.is_fixnum() && b.is_fixnum()) return a == b;
  require_number(a, loc);
  require_number(b, loc);
  return compare(a, b, loc) == 0;
}

bool zerop(Value a, SourceLoc loc) {
  require_number(a, loc);
  return to_ld(a) == 0;
}
bool plusp(Value a, SourceLoc loc) {
  require_real(a, loc);
  return to_ld(a) > 0;
}
bool minusp(Value a, SourceLoc loc) {
  require_real(a, loc);
  return to_ld(a) < 0;
}
Value abs(Value a, SourceLoc loc) { return minusp(a, loc) ? negate(a, loc) : a; }

Value quotient(Value a, const Value* b, Rounding mode, SourceLoc loc) {
  Value one = Value::fixnum(1);
  Value d = b ? *b : one;
  require_real(a, loc);
  require_real(d, loc);
  if (rank_of(a) <= Rational && rank_of(d) <= Rational) {
    Q x = rational_of(a), y = rational_of(d);
    if (y.num == 0) division_by_zero(loc);
    return make_integer(rounded_quotient(checked_mul(x.num, y.den, loc), checked_mul(x.den, y.num, loc), mode));
  }
  Value q = div(a, d, loc);
  return make_integer(float_to_integer(round_float(to_ld(q), mode), loc));
}

Value float_quotient(Value a, const Value* b, Rounding mode, SourceLoc loc) {
  Value q = quotient(a, b, mode, loc);
  Value like = a;
  if (b && rank_of(*b) == Double) like = *b;
  return float_like(to_ld(q), like, loc);
}

Value mod(Value a, Value b, SourceLoc loc) {
  return sub(a, mul(b, quotient(a, &b, Rounding::Floor, loc), loc), loc);
}
Value rem(Value a, Value b, SourceLoc loc) {
  return sub(a, mul(b, quotient(a, &b, Rounding::Truncate, loc), loc), loc);
}

Value sqrt(Value a, SourceLoc loc) {
  require_real(a, loc);
  if (minusp(a, loc)) throw Error(fmt::format("(SQRT {}) is a complex number, which is not supported", print(a)), loc);
  if (rank_of(a) == Double) return checked_double(std::sqrt(as_double(a)), loc);
  return checked_single(std::sqrt(to_f(a)), loc);
}

Value expt(Value base, Value power, SourceLoc loc) {
  require_number(base, loc);
  require_number(power, loc);
  if (is_integer(power)) {
    int128 p = integer_value(power);
    bool invert = p < 0;
    if (invert) p = -p;
    Value one = rank_of(base) >= Single ? float_like(1.0L, base, loc) : Value::fixnum(1);
    Value result = one, square = base;
    while (p > 0) {
      if (p & 1) result = mul(result, square, loc);
      p >>= 1;
      if (p > 0) square = mul(square, square, loc);
    }
    return invert ? reciprocal(result, loc) : result;
  }
  if (minusp(base, loc)) throw Error("EXPT of a negative number to a non-integer power is complex, which is not supported", loc);
  Rank r = std::max(rank_of(base), rank_of(power));
  if (r == Double) return checked_double(std::pow(to_d(base), to_d(power)), loc);
  return checked_single(std::pow(to_f(base), to_f(power)), loc);
}

Value exp(Value a, SourceLoc loc) {
  require_real(a, loc);
  if (rank_of(a) == Double) return checked_double(std::exp(as_double(a)), loc);
  return checked_single(std::exp(to_f(a)), loc);
}

Value log(Value a, const Value* base, SourceLoc loc) {
  require_real(a, loc);
  if (!plusp(a, loc)) throw Error(fmt::format("(LOG {}) is not a positive real number, which is not supported", print(a)), loc);
  bool is_double = rank_of(a) == Double || (base && rank_of(*base) == Double);
  if (base) {
    require_real(*base, loc);
    if (is_double) return checked_double(std::log(to_d(a)) / std::log(to_d(*base)), loc);
    return checked_single(std::log(to_f(a)) / std::log(to_f(*base)), loc);
  }
  if (is_double) return checked_double(std::log(to_d(a)), loc);
  return checked_single(std::log(to_f(a)), loc);
}

Value to_float(Value a, const Value* prototype, SourceLoc loc) {
  require_real(a, loc);
  if (prototype) {
    require_real(*prototype, loc);
    if (rank_of(*prototype) == Double) return to_double(a, loc);
    if (rank_of(*prototype) == Single) return to_single(a, loc);
    type_error(*prototype, "FLOAT", loc);
  }
  if (rank_of(a) >= Single) return a;
  return to_single(a, loc);
}

Value to_single(Value a, SourceLoc loc) {
  require_real(a, loc);
  return a.is_single() ? a : checked_single(to_f(a), loc);
}
Value to_double(Value a, SourceLoc loc) {
  require_real(a, loc);
  if (a.is_kind(Kind::Double)) return a;
  return checked_double(to_d(a), loc);
}
double to_c_double(Value a, SourceLoc loc) {
  require_real(a, loc);
  return to_d(a);
}

Value gcd(Value a, Value b, SourceLoc loc) {
  require_integer(a, loc);
  require_integer(b, loc);
  return make_integer(gcd128(integer_value(a), integer_value(b)));
}

}  // namespace sc::lisp::num
