#include "lisp/printer.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>

#include "lisp/list_walk.hpp"
#include "support/stack.hpp"

namespace sc::lisp {

namespace {

// The significant digits of to_chars' scientific text "d.ddde±x" without trailing zeros;
// returns the exponent x.
int scientific_digits(std::string_view text, std::string& digits) {
  auto epos = text.find('e');
  digits.clear();
  for (char c : text.substr(0, epos))
    if (c != '.') digits.push_back(c);
  while (digits.size() > 1 && digits.back() == '0') digits.pop_back();
  return std::stoi(std::string(text.substr(epos + 1)));
}

// When x lies exactly halfway between two shortest digit strings, std::to_chars picks the
// even last digit but SBCL's free-format printer the upper one (2.58203125f0 prints as
// 2.5820313): bump a lower even choice if the upper string reads back as x too.
template <typename F>
void round_tie_up(F x, std::string& digits, int exp10) {
  if ((digits.back() - '0') % 2 != 0) return;
  std::array<char, 1200> exact;  // every float's exact decimal expansion fits
  auto res = std::to_chars(exact.data(), exact.data() + exact.size(), x, std::chars_format::scientific, 1100);
  std::string expansion;
  scientific_digits(std::string_view(exact.data(), static_cast<size_t>(res.ptr - exact.data())), expansion);
  if (expansion != digits + "5") return;
  std::string upper = digits;
  ++upper.back();
  std::string text = upper.substr(0, 1) + "." + upper.substr(1) + "e" + std::to_string(exp10);
  F back{};
  std::from_chars(text.data(), text.data() + text.size(), back);
  if (back == x) digits = std::move(upper);
}

// Shortest round-trip digits of |x| and its decimal exponent e such that
// |x| = 0.d1d2d3... * 10^e.
template <typename F>
void shortest_digits(F x, std::string& digits, int& exponent) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, std::fabs(x), std::chars_format::scientific);
  int exp10 = scientific_digits(std::string_view(buf, static_cast<size_t>(res.ptr - buf)), digits);
  exponent = exp10 + 1;
  round_tie_up(std::fabs(x), digits, exp10);
}

// SBCL's FLONUM-TO-STRING style output for a finite float; `marker` is the exponent marker
// ("e" for single-floats, "d" for double-floats) and `always_marker` forces "d0" on
// positional doubles.
template <typename F>
std::string format_float(F x, char marker, bool always_marker) {
  if (std::isnan(x)) return "#<NaN>";
  if (std::isinf(x)) return x > 0 ? "#.SB-EXT:DOUBLE-FLOAT-POSITIVE-INFINITY" : "#.SB-EXT:DOUBLE-FLOAT-NEGATIVE-INFINITY";
  std::string out;
  if (std::signbit(x)) out.push_back('-');
  if (x == 0) {
    out += "0.0";
    if (always_marker) out += "d0";
    return out;
  }
  std::string digits;
  int e = 0;
  shortest_digits(x, digits, e);
  F ax = std::fabs(x);
  if (ax >= static_cast<F>(1e-3) && ax < static_cast<F>(1e7)) {
    if (e <= 0) {
      out += "0.";
      out.append(static_cast<size_t>(-e), '0');
      out += digits;
    } else if (static_cast<size_t>(e) >= digits.size()) {
      out += digits;
      out.append(static_cast<size_t>(e) - digits.size(), '0');
      out += ".0";
    } else {
      out += digits.substr(0, static_cast<size_t>(e));
      out += '.';
      out += digits.substr(static_cast<size_t>(e));
    }
    if (always_marker) out += "d0";
    return out;
  }
  // Exponent form: d.ddd e(e-1)
  out += digits[0];
  out += '.';
  out += digits.size() > 1 ? digits.substr(1) : "0";
  out += marker;
  out += std::to_string(e - 1);
  return out;
}

bool needs_bars(const std::string& name) {
  if (name.empty()) return true;
  for (char c : name) {
    auto u = static_cast<unsigned char>(c);
    if (std::islower(u) || std::isspace(u) || c == '(' || c == ')' || c == '"' || c == ';' ||
        c == '\'' || c == '|' || c == '\\' || c == '`' || c == ',')
      return true;
  }
  return false;
}

void print_symbol(std::string& out, SymbolId id, PrintStyle style) {
  const auto& info = SymbolTable::global().info(id);
  bool uninterned = SymbolTable::global().find(info.name) != id;
  if (style == PrintStyle::Prin1 && uninterned) out += "#:";
  if (style == PrintStyle::Prin1 && !info.keyword && needs_bars(info.name)) {
    out += '|';
    for (char c : info.name) {
      if (c == '|' || c == '\\') out += '\\';
      out += c;
    }
    out += '|';
    return;
  }
  out += info.name;
}

// A multi-dimensional array as SBCL prints it: #2A((1 2) (3 4)).
void print_array(std::string& out, const Vector& vec, size_t axis, size_t offset, PrintStyle style) {
  if (axis == 0) {
    out += '#';
    out += std::to_string(vec.dimensions.size());
    out += 'A';
  }
  size_t stride = 1;
  for (size_t a = axis + 1; a < vec.dimensions.size(); ++a) stride *= vec.dimensions[a];
  out += '(';
  for (size_t i = 0; i < vec.dimensions[axis]; ++i) {
    if (i > 0) out += ' ';
    if (axis + 1 == vec.dimensions.size()) print_to(out, vec.items[offset + i], style);
    else print_array(out, vec, axis + 1, offset + i * stride, style);
  }
  out += ')';
}

}  // namespace

std::string format_single(float f) { return format_float(f, 'e', false); }
std::string format_double(double d) { return format_float(d, 'd', true); }

void print_to(std::string& out, Value v, PrintStyle style) {
  switch (v.tag()) {
    case Tag::Symbol: print_symbol(out, v.as_symbol(), style); return;
    case Tag::Fixnum: out += std::to_string(v.as_fixnum()); return;
    case Tag::Single: out += format_single(v.as_single()); return;
    case Tag::Object: break;
  }
  switch (v.as_object()->kind) {
    case Kind::Cons: {
      check_stack_room("printing a list");
      const Cons& c = as_cons(v);
      if (c.car == Value::symbol(S::QUOTE) && c.cdr.is_cons() && as_cons(c.cdr).cdr.is_nil()) {
        out += '\'';
        print_to(out, as_cons(c.cdr).car, style);
        return;
      }
      if (c.car == Value::symbol(S::FUNCTION) && c.cdr.is_cons() && as_cons(c.cdr).cdr.is_nil()) {
        out += "#'";
        print_to(out, as_cons(c.cdr).car, style);
        return;
      }
      out += '(';
      bool first = true;
      Value cell = v;
      CdrCycleCheck cycle;
      for (; cell.is_cons(); cell = as_cons(cell).cdr) {
        if (cycle.seen(cell)) circular_list_error("printing a list");
        if (!first) out += ' ';
        first = false;
        print_to(out, as_cons(cell).car, style);
      }
      if (!cell.is_nil()) {
        out += " . ";
        print_to(out, cell, style);
      }
      out += ')';
      return;
    }
    case Kind::String:
      if (style == PrintStyle::Princ) {
        out += as_string(v);
      } else {
        out += '"';
        for (char c : as_string(v)) {
          if (c == '"' || c == '\\') out += '\\';
          out += c;
        }
        out += '"';
      }
      return;
    case Kind::Double: out += format_double(as_double(v)); return;
    case Kind::Ratio: out += fmt::format("{}/{}", as_ratio(v).num, as_ratio(v).den); return;
    case Kind::Vector: {
      check_stack_room("printing a vector");
      const Vector& vec = *static_cast<const Vector*>(v.as_object());
      if (vec.dimensions.size() > 1) {
        print_array(out, vec, 0, 0, style);
        return;
      }
      out += "#(";
      bool first = true;
      for (Value item : vec.items) {
        if (!first) out += ' ';
        first = false;
        print_to(out, item, style);
      }
      out += ')';
      return;
    }
    case Kind::Bignum: {
      int128 n = integer_value(v);
      bool negative = n < 0;
      std::string digits;
      do {
        int128 digit = n % 10;
        digits.push_back(static_cast<char>('0' + (digit < 0 ? -digit : digit)));
        n /= 10;
      } while (n != 0);
      if (negative) digits.push_back('-');
      out.append(digits.rbegin(), digits.rend());
      return;
    }
    case Kind::HashTable: out += "#<HASH-TABLE>"; return;
    case Kind::Function:
      out += "#<FUNCTION ";
      print_symbol(out, static_cast<const Function*>(v.as_object())->name, style);
      out += '>';
      return;
  }
}

std::string print(Value v, PrintStyle style) {
  std::string out;
  print_to(out, v, style);
  return out;
}

}  // namespace sc::lisp
