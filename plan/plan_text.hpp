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

// Value of a printed Lisp number: integers, decimals with an optional exponent whose marker
// is one of e, d, f, s, l (any case), and ratios "n/d". nullopt if the text is no number.
std::optional<double> parse_number(std::string_view text);
// A cost for display: integral values keep one decimal ("3.0", as Lisp prints floats),
// others the shortest text that reads back to the same double.
std::string format_cost(double value);
// Sum of the action costs, formatted; empty when no action has a cost. Throws sc::Error if
// a cost is not a number.
std::string sum_costs(const std::vector<Action>& actions);

}  // namespace sc::plan
