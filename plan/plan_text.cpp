#include "plan/plan_text.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "support/diagnostic.hpp"

namespace sc::plan {

std::string call_text(std::string_view name, const std::vector<std::string>& args) {
  std::string text(name);
  for (const auto& arg : args) {
    text += ' ';
    text += arg;
  }
  return text;
}

std::string action_text(const Action& action) {
  std::string text(1, '(');
  text += call_text(action.name, action.args);
  text += ')';
  return text;
}

namespace {

bool all_digits(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text)
    if (std::isdigit(static_cast<unsigned char>(c)) == 0) return false;
  return true;
}

std::string_view without_sign(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  return text;
}

// Decimal syntax "digits[.digits][marker[sign]digits]" with at least one digit before or
// after the point; returns the text with the exponent marker replaced by 'e'.
std::optional<std::string> decimal_for_strtod(std::string_view text) {
  std::string_view body = without_sign(text);
  size_t exponent_at = body.find_first_of("eEdDfFsSlL");
  std::string_view mantissa = body.substr(0, exponent_at);
  size_t point = mantissa.find('.');
  std::string_view whole = mantissa.substr(0, point);
  std::string_view fraction =
      point == std::string_view::npos ? std::string_view{} : mantissa.substr(point + 1);
  if (!whole.empty() && !all_digits(whole)) return std::nullopt;
  if (!fraction.empty() && !all_digits(fraction)) return std::nullopt;
  if (whole.empty() && fraction.empty()) return std::nullopt;
  std::string result(text.substr(0, text.size() - body.size()));
  result += mantissa;
  if (exponent_at != std::string_view::npos) {
    std::string_view exponent = without_sign(body.substr(exponent_at + 1));
    if (!all_digits(exponent)) return std::nullopt;
    result += 'e';
    result += body.substr(exponent_at + 1);
  }
  return result;
}

}  // namespace

std::optional<LispNumber> parse_lisp_number(std::string_view text) {
  size_t slash = text.find('/');
  if (slash != std::string_view::npos) {
    std::string_view numerator = text.substr(0, slash);
    std::string_view denominator = text.substr(slash + 1);
    if (!all_digits(without_sign(numerator)) || !all_digits(denominator)) return std::nullopt;
    double d = std::strtod(std::string(denominator).c_str(), nullptr);
    if (d == 0) return std::nullopt;
    return LispNumber{LispNumber::kRatio, std::strtod(std::string(numerator).c_str(), nullptr) / d};
  }
  auto decimal = decimal_for_strtod(text);
  if (!decimal) return std::nullopt;
  double value = std::strtod(decimal->c_str(), nullptr);
  bool has_fraction = text.find('.') != std::string_view::npos && text.back() != '.';
  if (text.find_first_of("dDlL") != std::string_view::npos) return LispNumber{LispNumber::kDouble, value};
  if (has_fraction || text.find_first_of("eEfFsS") != std::string_view::npos)
    return LispNumber{LispNumber::kSingle, static_cast<double>(static_cast<float>(value))};
  return LispNumber{LispNumber::kInteger, value};  // "12" and "12." are integers
}

std::optional<double> parse_number(std::string_view text) {
  auto number = parse_lisp_number(text);
  if (!number) return std::nullopt;
  return number->value;
}

namespace {

// Shortest round-trip digits in Lisp float syntax: a point is always present and the
// exponent, if any, uses `marker` ("1.0d20"); `marker` is also appended when `always`.
std::string lisp_float_text(std::string digits, char marker, bool always) {
  std::string exponent;
  size_t e = digits.find('e');
  if (e != std::string::npos) {
    exponent = digits.substr(e + 1);
    digits.resize(e);
    if (!exponent.empty() && exponent.front() == '+') exponent.erase(0, 1);
  }
  if (digits.find('.') == std::string::npos && digits.find_first_of("ni") == std::string::npos)
    digits += ".0";
  if (!exponent.empty()) return digits + marker + exponent;
  return always ? digits + marker + "0" : digits;
}

}  // namespace

std::string print_lisp_number(const LispNumber& number) {
  switch (number.kind) {
    case LispNumber::kInteger: return fmt::format("{:.0f}", number.value);
    case LispNumber::kSingle: return lisp_float_text(fmt::format("{}", static_cast<float>(number.value)), 'e', false);
    case LispNumber::kRatio:
    case LispNumber::kDouble: break;
  }
  return lisp_float_text(fmt::format("{}", number.value), 'd', number.kind == LispNumber::kDouble);
}

std::string sum_costs(const std::vector<Action>& actions) {
  bool any = false;
  LispNumber total;
  for (const auto& action : actions) {
    if (action.cost.empty()) continue;
    auto term = parse_lisp_number(action.cost);
    if (!term)
      throw Error(fmt::format("cost of {} is not a number: '{}'", action_text(action), action.cost));
    // Contagion: the result has the wider kind; single-float sums round to single.
    total.kind = std::max(total.kind, term->kind);
    total.value += term->value;
    if (total.kind == LispNumber::kSingle) total.value = static_cast<double>(static_cast<float>(total.value));
    any = true;
  }
  return any ? print_lisp_number(total) : std::string{};
}

}  // namespace sc::plan
