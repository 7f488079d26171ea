#pragma once
// defproblem / make-problem -> shop::Problem, with SHOP3's argument conventions
// (shop3/io/input.lisp make-problem): (name [domain] state tasks) where name may be
// (name :domain d ...); the 4-argument form is recognised by a non-NIL, non-keyword
// fourth argument, exactly as SHOP3 does.
#include <vector>

#include "shop/loader/forms.hpp"
#include "shop/model/domain.hpp"

namespace sc::shop::loader {

// `args` are the (already evaluated) arguments of make-problem.
Problem make_problem(const std::vector<Elem>& args, SourceLoc loc);
// (defproblem name . args): the arguments are taken literally.
Problem parse_defproblem(Value form, SourceLoc loc);

}  // namespace sc::shop::loader
