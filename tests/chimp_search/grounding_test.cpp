// Grounding (chimp/meta/grounding.hpp): an action argument left open by every other
// meta-constraint gets a value, and a usage filtered on that argument then applies. Hand-made
// domain: !paint(?c) may take red or blue, nothing binds it, and painting red would use two
// units of a brush that has one. Without grounding the plan says !paint({red|blue}) and the
// usage is never met; with it, red fails and blue is chosen.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/chimp_search/test_paths.hpp"

namespace sc::chimp {
namespace {

const char* kPaint = R"((HybridHTNDomain Paint)
(MaxArgs 1)
(PredicateSymbols !paint paint)
(Resource brush 1)
(:operator
 (Head !paint(?c))
 (ResourceUsage (Usage brush 2) (Param 1 red))
 (Constraint Duration[10,10](task))
 (Values ?c red blue))
(:method
 (Head paint())
 (Sub s1 !paint(?c)))
)";

const char* kPaintProblem = R"((Problem
(ArgumentSymbols red blue)
(Task g1 paint())
)
)";

test::Outcome paint(bool ground) {
  search::PlannerOptions options;
  options.limits.time_seconds = 20;
  if (!ground) {
    options.order = search::default_order();
    options.order.erase(std::find(options.order.begin(), options.order.end(), "ground"));
  }
  return test::solve(test::write_temp("paint.ddl", kPaint), test::write_temp("paint.pdl", kPaintProblem),
                     std::move(options));
}

TEST(Grounding, AnOpenArgumentGetsTheValueItsFilteredUsagesAllow) {
  test::Outcome on = paint(true);
  ASSERT_TRUE(on.found);
  EXPECT_TRUE(on.check_problems.empty());
  ASSERT_EQ(on.actions.size(), 1u);
  EXPECT_EQ(on.actions[0].rfind("(!paint blue)", 0), 0u) << on.actions[0];

  test::Outcome off = paint(false);
  ASSERT_TRUE(off.found);
  ASSERT_EQ(off.actions.size(), 1u);
  EXPECT_NE(off.actions[0].find('{'), std::string::npos) << "left open: " << off.actions[0];
}

}  // namespace
}  // namespace sc::chimp
