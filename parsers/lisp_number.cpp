#include "parsers/lisp_number.hpp"

#include <boost/spirit/home/x3.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "support/diagnostic.hpp"

namespace sc::parsers {

namespace x3 = boost::spirit::x3;

namespace {

// Grammar of CL decimal numbers. The token has already been delimited by the reader, so
// each rule must consume it completely.
const auto sign = x3::char_("+-");
const auto digits = +x3::digit;
const auto integer_syntax = -sign >> digits >> -x3::lit('.');
const auto ratio_syntax = -sign >> digits >> '/' >> digits;
const auto exponent = x3::char_("esfdlESFDL") >> -sign >> digits;
const auto float_syntax = (-sign >> *x3::digit >> '.' >> digits >> -exponent) |
                          (-sign >> digits >> -('.' >> *x3::digit) >> exponent);

bool matches(std::string_view token, const auto& rule) {
  auto first = token.begin();
  return x3::parse(first, token.end(), rule) && first == token.end();
}

int64_t to_int64(std::string_view digits_text) {
  if (!digits_text.empty() && digits_text.front() == '+') digits_text.remove_prefix(1);
  int64_t value = 0;
  auto [ptr, ec] = std::from_chars(digits_text.data(), digits_text.data() + digits_text.size(), value);
  if (ec != std::errc() || ptr != digits_text.data() + digits_text.size())
    throw Error(fmt::format("integer {} exceeds the supported range (61-bit fixnums)", digits_text));
  return value;
}

}  // namespace

std::optional<lisp::Value> parse_lisp_number(std::string_view token) {
  if (token.empty()) return std::nullopt;
  // Spirit's standard character classes accept only ASCII (found by fuzz_shop_loader: a
  // UTF-8 byte reached x3::digit's assertion); no number has other characters.
  for (char c : token)
    if (static_cast<unsigned char>(c) >= 0x80) return std::nullopt;
  if (matches(token, ratio_syntax)) {
    auto slash = token.find('/');
    return lisp::Heap::global().ratio(to_int64(token.substr(0, slash)), to_int64(token.substr(slash + 1)));
  }
  if (matches(token, integer_syntax)) {
    if (token.back() == '.') token.remove_suffix(1);
    return lisp::make_integer(to_int64(token));
  }
  if (matches(token, float_syntax)) {
    std::string normal(token);
    bool is_double = false;
    for (char& c : normal) {
      if (std::string_view("esfdlESFDL").find(c) != std::string_view::npos) {
        is_double = c == 'd' || c == 'D' || c == 'l' || c == 'L';
        c = 'e';
      }
    }
    // A literal beyond the format's range is a reader error in SBCL, not an infinity.
    if (is_double) {
      double d = std::strtod(normal.c_str(), nullptr);
      if (std::isinf(d)) throw Error(fmt::format("floating-point number {} is too large for a DOUBLE-FLOAT", token));
      return lisp::Heap::global().make_double(d);
    }
    float f = std::strtof(normal.c_str(), nullptr);
    if (std::isinf(f)) throw Error(fmt::format("floating-point number {} is too large for a SINGLE-FLOAT", token));
    return lisp::Value::single(f);
  }
  return std::nullopt;
}

}  // namespace sc::parsers
