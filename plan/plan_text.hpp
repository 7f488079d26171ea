#pragma once
// Display text shared by every writer: an action as "(!OP A B)", a task as "name A B", and
// the arithmetic on printed costs (Lisp spellings such as "1.0", "0.0d0", "3/2").
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plan/plan.hpp"

namespace sc::plan {

// "(!OP A B)"; an action without arguments prints as "(!OP)".
std::string action_text(const Action& action);
// "name A B" (no parentheses), as the IPC format and the tree pictures want it.
std::string call_text(std::string_view name, const std::vector<std::string>& args);

// A printed Lisp number: integers, ratios "n/d", and floats with an optional exponent whose
// marker is one of e, d, f, s, l (any case). As in Common Lisp, a float without a d/l marker
// is a single-float, and `value` is then the double nearest to that single-float.
struct LispNumber {
  enum Kind { kInteger, kRatio, kSingle, kDouble };  // in contagion order
  Kind kind = kInteger;
  double value = 0;
};
std::optional<LispNumber> parse_lisp_number(std::string_view text);
// Just the value; nullopt if the text is no number.
std::optional<double> parse_number(std::string_view text);
// Printed as Lisp prints it: "16", "16.0" (single-float), "16.0d0" (double-float). Ratios
// are approximated by decimals.
std::string print_lisp_number(const LispNumber& number);
// Sum of the action costs in plan order with Lisp's float contagion, printed as Lisp would;
// empty when no action has a cost. Throws sc::Error if a cost is not a number.
std::string sum_costs(const std::vector<Action>& actions);

}  // namespace sc::plan
