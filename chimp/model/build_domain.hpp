#pragma once
// Builds the CHIMP domain model from parsed syntax, checking what the grammar cannot:
// declarations, arities, labels, relation names and bounds. Errors throw sc::Error at the
// offending element; non-fatal findings go to Domain::warnings (see docs/chimp-input.md for
// which is which).
#include "chimp/model/domain.hpp"
#include "parsers/chimp/chimp_syntax.hpp"

namespace sc::chimp {

[[nodiscard]] Domain build_domain(const sc::parsers::chimp::DomainFile& file);

}  // namespace sc::chimp
