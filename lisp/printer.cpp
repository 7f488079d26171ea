#include "lisp/printer.hpp"

#include <fmt/format.h>

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <vector>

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
  // The flag, not a look-up of the name in the index: that took the table's lock at every
  // printed symbol, and two threads printing (plans, FORMAT in helpers) waited on each other.
  const auto& info = SymbolTable::global().info(id);
  if (style == PrintStyle::Prin1 && info.uninterned) out += "#:";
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

std::string brief(Value v) {
  std::string text = print(v);
  if (text.size() <= kBriefLength) return text;
  size_t cut = kBriefLength - 3;
  // Never inside a UTF-8 sequence (strings and |symbols| may hold any text).
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u) --cut;
  text.resize(cut);
  text += "...";
  return text;
}

std::string format_single(float f) { return format_float(f, 'e', false); }
std::string format_double(double d) { return format_float(d, 'd', true); }

namespace {

// Everything but conses and one-dimensional vectors: their printed form needs no walk into
// other values (multi-dimensional arrays recurse per axis, a depth their rank bounds).
void print_leaf(std::string& out, Value v, PrintStyle style) {
  switch (v.tag()) {
    case Tag::Symbol: print_symbol(out, v.as_symbol(), style); return;
    case Tag::Fixnum: out += std::to_string(v.as_fixnum()); return;
    case Tag::Single: out += format_single(v.as_single()); return;
    case Tag::Object: break;
  }
  switch (v.as_object()->kind) {
    case Kind::Cons: return;  // walked by print_to
    case Kind::Vector: {
      check_stack_room("printing an array");
      print_array(out, *static_cast<const Vector*>(v.as_object()), 0, 0, style);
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

// (QUOTE x) and (FUNCTION x) print as 'x and #'x; returns the prefix or nullptr.
const char* reader_macro_prefix(const Cons& c) {
  if (!c.cdr.is_cons() || !as_cons(c.cdr).cdr.is_nil()) return nullptr;
  if (c.car == Value::symbol(S::QUOTE)) return "'";
  if (c.car == Value::symbol(S::FUNCTION)) return "#'";
  return nullptr;
}

const Vector* flat_vector(Value v) {
  if (!v.is_object() || v.as_object()->kind != Kind::Vector) return nullptr;
  const auto* vec = static_cast<const Vector*>(v.as_object());
  return vec->dimensions.size() > 1 ? nullptr : vec;
}

// A list or vector whose opening is printed and whose rest is still to come.
struct OpenContainer {
  Value opened;              // the list or vector as it was opened
  Value cell;                // list: the cons whose car was printed last
  const Vector* vector;      // nullptr for a list
  size_t next_item = 0;      // vector: index of the next item
  bool dotted_tail = false;  // list: the tail after " . " is being printed
  CdrCycleCheck cycle;
};

// A container that contains itself through cars or items makes the walk descend forever, and
// from the first repeat on the open containers repeat with some period p. Comparing each
// newly opened container with the one open at depth 2^k - 1 (Brent's scheme along the
// stack) finds the repeat within about twice the depth where it starts, at one comparison
// per opening.
void check_not_open_inside_itself(const std::vector<OpenContainer>& open, Value container) {
  if (open.empty()) return;
  size_t anchor = std::bit_floor(open.size()) - 1;
  if (open[anchor].opened == container) circular_list_error("printing a list");
}

}  // namespace

// Iterative, with an explicit stack of open lists and vectors: data nested a million deep
// prints like any other (a recursive walk would need a stack frame per level).
void print_to(std::string& out, Value v, PrintStyle style) {
  std::vector<OpenContainer> open;
  for (;;) {
    // Print the opening of v (or all of it, if it is a leaf).
    CdrCycleCheck prefixes;  // 'x may quote itself: (setf (cadr x) x)
    while (v.is_cons()) {
      const Cons& c = as_cons(v);
      const char* prefix = reader_macro_prefix(c);
      if (prefix == nullptr) break;
      if (prefixes.seen(v)) circular_list_error("printing a list");
      out += prefix;
      v = as_cons(c.cdr).car;
    }
    if (v.is_cons()) {
      check_not_open_inside_itself(open, v);
      out += '(';
      open.push_back({v, v, nullptr, 0, false, {}});
      if (open.back().cycle.seen(v)) circular_list_error("printing a list");
      v = as_cons(v).car;
      continue;
    }
    if (const Vector* vec = flat_vector(v); vec != nullptr && !vec->items.empty()) {
      check_not_open_inside_itself(open, v);
      out += "#(";
      open.push_back({v, v, vec, 1, false, {}});
      v = vec->items[0];
      continue;
    }
    if (const Vector* vec = flat_vector(v); vec != nullptr) {
      out += "#()";
    } else {
      print_leaf(out, v, style);
    }
    // Close what is complete; continue with the next element of the innermost open one.
    bool descended = false;
    while (!open.empty() && !descended) {
      OpenContainer& top = open.back();
      if (top.vector != nullptr) {
        if (top.next_item < top.vector->items.size()) {
          out += ' ';
          v = top.vector->items[top.next_item++];
          descended = true;
          continue;
        }
      } else if (!top.dotted_tail) {
        Value rest = as_cons(top.cell).cdr;
        if (rest.is_cons()) {
          if (top.cycle.seen(rest)) circular_list_error("printing a list");
          out += ' ';
          top.cell = rest;
          v = as_cons(rest).car;
          descended = true;
          continue;
        }
        if (!rest.is_nil()) {
          out += " . ";
          top.dotted_tail = true;
          v = rest;
          descended = true;
          continue;
        }
      }
      out += ')';
      open.pop_back();
    }
    if (!descended) return;
  }
}

std::string print(Value v, PrintStyle style) {
  std::string out;
  print_to(out, v, style);
  return out;
}

}  // namespace sc::lisp
