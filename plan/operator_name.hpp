#pragma once
// How every table of the project names an operator: planners print `!MOVE_BASE`, models and
// CHIMP files may write `move_base` or `!move_base`, and all of them mean one operator.
#include <string>
#include <string_view>

#include "support/ascii.hpp"

namespace sc::plan {

// Upper-cased name without its leading '!'s: the key operators are matched by.
inline std::string operator_key(std::string_view name) {
  while (!name.empty() && name.front() == '!') name.remove_prefix(1);
  return ascii_upper(std::string(name));
}

}  // namespace sc::plan
