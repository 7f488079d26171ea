#pragma once
// Common Lisp arithmetic on the number types of lisp/value.hpp: integers (fixnums and
// 128-bit boxed integers), ratios, single-floats and double-floats, with CL's contagion
// rules (rational op single -> single, anything op double -> double, integer / integer ->
// ratio or integer). Results SBCL would signal an error for (division by zero, float
// overflow, complex results) and results beyond the supported range are sc::Error at `loc`.
#include <span>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::lisp::num {

// Throws "The value X is not of type NUMBER" (or REAL / INTEGER) unless v qualifies.
void require_number(Value v, SourceLoc loc);
void require_real(Value v, SourceLoc loc);
void require_integer(Value v, SourceLoc loc);

Value add(Value a, Value b, SourceLoc loc);
Value sub(Value a, Value b, SourceLoc loc);
Value mul(Value a, Value b, SourceLoc loc);
Value div(Value a, Value b, SourceLoc loc);
Value negate(Value a, SourceLoc loc);
Value reciprocal(Value a, SourceLoc loc);

// Real comparison: <0, 0, >0. Exact between rationals; floats are compared with
// rationals through long double (exact for every fixnum and every float).
int compare(Value a, Value b, SourceLoc loc);
// CL `=` (numbers of any type).
bool equal(Value a, Value b, SourceLoc loc);

bool zerop(Value a, SourceLoc loc);
bool plusp(Value a, SourceLoc loc);
bool minusp(Value a, SourceLoc loc);
Value abs(Value a, SourceLoc loc);

// Integer division family; `b` may be absent (divisor 1). Returns the first value (the
// integer quotient), as the subset supports only the primary value.
enum class Rounding { Floor, Ceiling, Truncate, Round };
Value quotient(Value a, const Value* b, Rounding mode, SourceLoc loc);
// FFLOOR / FROUND ...: the quotient as a float (double for double arguments, else single).
Value float_quotient(Value a, const Value* b, Rounding mode, SourceLoc loc);
Value mod(Value a, Value b, SourceLoc loc);
Value rem(Value a, Value b, SourceLoc loc);

Value sqrt(Value a, SourceLoc loc);
Value expt(Value base, Value power, SourceLoc loc);
Value exp(Value a, SourceLoc loc);
Value log(Value a, const Value* base, SourceLoc loc);

// FLOAT: rationals become single-floats (or the type of `prototype`), floats stay.
Value to_float(Value a, const Value* prototype, SourceLoc loc);
Value to_single(Value a, SourceLoc loc);
Value to_double(Value a, SourceLoc loc);
// As a C double (for host code: costs, comparisons in sort keys).
double to_c_double(Value a, SourceLoc loc);

Value gcd(Value a, Value b, SourceLoc loc);

}  // namespace sc::lisp::num
