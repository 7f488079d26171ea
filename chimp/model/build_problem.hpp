#pragma once
// Builds a CHIMP problem for `domain` from parsed syntax (see build_domain.hpp for the
// error/warning policy). The problem interns its constants in the domain's SymbolTable.
#include "chimp/model/domain.hpp"
#include "chimp/model/problem.hpp"
#include "parsers/chimp/chimp_syntax.hpp"

namespace sc::chimp {

[[nodiscard]] Problem build_problem(const sc::parsers::chimp::ProblemFile& file,
                                    const Domain& domain);

}  // namespace sc::chimp
