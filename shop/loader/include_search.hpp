#pragma once
// (:include name [pathname]) of SHOP3 (domain-include-search / domain-include-parse): the
// file is looked up relative to the including file, then in the directories listed in the
// environment variable SHOPCHIMP_INCLUDE_PATH (colon-separated, by file name); it is read
// without read-time evaluation and the items of `(define (domain name) ...)` (PDDL) or
// `(defdomain name items)` (SHOP) are returned.
#include <string>
#include <vector>

#include "shop/loader/forms.hpp"

namespace sc::shop::loader {

std::vector<Elem> include_items(Value name, Value path, SourceLoc loc, const std::string& including_dir);

}  // namespace sc::shop::loader
