#pragma once
// SHOP2 -> CHIMP translation (docs/translation.md). The translation keeps SHOP's meaning
// where CHIMP can state it and reports, at the SHOP form's file:line:col, what it
// approximates or drops; the summary says whether the result is exact (every CHIMP plan is
// a SHOP2 plan).
//  - Reified records (Instance C ?i) + (p ?i v) become one fluent per record kind
//    (translators/domain_analysis.hpp); step counters and fresh names are dropped.
//  - Preconditions: axioms unfolded, static facts compiled into Values, negations into
//    NotValues / VarDifferent / exclusions (translators/condition_compiler.hpp).
//  - If-then-else: branch k carries the negation of branches 1..k-1.
//  - Effects: deletes close the matching precondition; forall over static facts is
//    expanded, forall over fluents splits the operator into "applies" / "does not apply".
//  - Fresh names passed to subtasks draw on a pool of new constants, each taken once by
//    the helper operator !!NEW_OBJECT.
//  - Ordered task lists: Ordering + Before (default) or Ordering only (parallel).
//  - Exclusions an operator needs over variables that are not its arguments extend its
//    CHIMP head by those variables; callers pass fresh variables. Method negations run as
//    a helper operator !!NOT<n> before the method's subtasks. translators/plan_mapping.hpp
//    maps CHIMP plans back to SHOP2 actions.
#include <string>
#include <vector>

#include "plan/execution_model.hpp"
#include "shop/model/domain.hpp"
#include "support/limits.hpp"
#include "translators/translation_report.hpp"

namespace sc::translators {

struct ChimpTranslation {
  std::string domain_text;   // a .ddl file
  std::string problem_text;  // a .pdl file
  TranslationReport report;
  std::vector<std::string> warnings;  // report.warning_lines()
  std::string summary;                // report.summary(parallel)
  // What the model's durations became in CHIMP where CHIMP cannot say the same (also among
  // the report's notes), e.g. a travel-time lookup as the bounds of its rows.
  std::vector<std::string> timing_notes;
};

struct TranslationOptions {
  // Optional: Duration (in ms) and ResourceUsage of every operator (translators/resource_lines.hpp).
  const plan::ExecutionModel* model = nullptr;
  bool parallel = false;  // Ordering only, no Before between subtasks
  // A fresh name that a method passes to its subtasks names a new object: the translation
  // adds this many new constants, each one a method may take once (docs/translation.md).
  size_t fresh_objects = 2;
  // Time and memory for the whole translation (nodes are not counted): a join of static
  // facts or the exclusions of a large domain can take long.
  SearchLimits limits;
};

// Throws sc::Error (with the location of the offending form) for SHOP forms that are not
// well-formed, LimitReached when options.limits stop it; everything well-formed but
// untranslatable is reported.
ChimpTranslation translate_shop_to_chimp(const shop::Domain& domain, const shop::Problem& problem,
                                         const TranslationOptions& options = {});

}  // namespace sc::translators
