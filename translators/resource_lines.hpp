#pragma once
// Duration and ResourceUsage lines of one operator from the post-pass resource map
// (plan/resource_map.hpp): capacity-1 resources, fixed or named by an argument.
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "plan/resource_map.hpp"

namespace sc::translators {

// `declare(resource)` is called for every resource a line uses. `objects` are the
// constants an argument-named resource is instantiated for.
std::vector<std::string> resource_lines(const plan::ResourceMap& map, const std::string& op_name, size_t arity,
                                        const std::set<std::string>& objects, int64_t milliseconds_per_unit,
                                        const std::function<void(const std::string&)>& declare);

}  // namespace sc::translators
