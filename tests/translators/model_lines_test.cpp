// The translation's Duration and ResourceUsage from the execution model
// (translators/resource_lines.hpp), against lines written out by hand from small models.
#include <gtest/gtest.h>

#include <map>

#include "support/source.hpp"
#include "translators/resource_lines.hpp"

namespace sc::translators {
namespace {

plan::ExecutionModel model_of(const std::string& name, const std::string& text) {
  return plan::ExecutionModel::parse(SourceManager::global().add(name, text));
}

struct Lines {
  ModelLines out;
  std::map<std::string, int64_t> declared;
};

Lines lines_of(const plan::ExecutionModel& model, const std::string& op, size_t arity) {
  Lines l;
  l.out = model_lines(model, op, arity, [&](const std::string& r, int64_t c) { l.declared[r] = c; });
  return l;
}

TEST(ModelLines, FixedDurationInMsAndUsagesWithCapacitiesAndParamFilters) {
  auto model = model_of("arms.model",
                        "unit s 1000\n"
                        "resource base\nresource objMove 2\nresource leftArm1\n"
                        "operator !pick ?o ?arm\n  duration [7, 9]\n  uses base objMove:2\n"
                        "operator !pick ?o leftArm1\n  uses leftArm1\n");
  Lines l = lines_of(model, "!PICK", 2);
  // Seconds become ms; the per-arm rule's usage applies only when argument 2 is LEFTARM1.
  EXPECT_EQ(l.out.lines, (std::vector<std::string>{
                             "  (ResourceUsage (Usage base 1))",
                             "  (ResourceUsage (Usage objMove 2))",
                             "  (ResourceUsage (Usage leftArm1 1) (Param 2 LEFTARM1))",
                             "  (Constraint Duration[7000,9000](task))",
                         }));
  EXPECT_EQ(l.declared, (std::map<std::string, int64_t>{{"base", 1}, {"leftArm1", 1}, {"objMove", 2}}));
  EXPECT_TRUE(l.out.approximations.empty()) << l.out.approximations.front();
}

TEST(ModelLines, ALookupBecomesTheBoundsOfItsRowsAndSaysWhereItIs) {
  auto model = model_of("travel.model",
                        "unit ms\nresource base\n"
                        "table travel 2\n  a b [5000, INF]\n  b a [2000, 3000]\n  * * [8000, 9000]\nend\n"
                        "operator !move_base ?to\n  duration lookup travel ^$1 $1\n  uses base\n");
  Lines l = lines_of(model, "!MOVE_BASE", 1);
  ASSERT_EQ(l.out.lines.size(), 2U);
  EXPECT_EQ(l.out.lines[1], "  (Constraint Duration[2000,INF](task))");  // min of mins, one row unbounded
  ASSERT_EQ(l.out.approximations.size(), 1U);
  EXPECT_EQ(l.out.approximations[0].rfind("travel.model:9:3: duration lookup travel of !MOVE_BASE", 0), 0U)
      << l.out.approximations[0];
  EXPECT_NE(l.out.approximations[0].find("Duration[2000,INF] ms"), std::string::npos) << l.out.approximations[0];
}

TEST(ModelLines, DurationsOnConstantPatternsBecomeTheirHull) {
  auto model = model_of("per-arm.model",
                        "unit ms\nresource l\nresource r\n"
                        "operator !grip ?arm\n  uses l\n"
                        "operator !grip left\n  duration 4\n"
                        "operator !grip right\n  duration [6, 10]\n");
  Lines l = lines_of(model, "!GRIP", 1);
  EXPECT_EQ(l.out.lines.back(), "  (Constraint Duration[4,10](task))");
  ASSERT_EQ(l.out.approximations.size(), 1U);
  EXPECT_NE(l.out.approximations[0].find("per-arm.model:7:3, per-arm.model:9:3"), std::string::npos)
      << l.out.approximations[0];
}

TEST(ModelLines, OperatorsTheModelDoesNotDescribeGetNothingAndANote) {
  auto model = model_of("small.model", "unit ms\noperator !a ?x\n  duration 1\n");
  Lines wrong_arity = lines_of(model, "!A", 2);
  EXPECT_TRUE(wrong_arity.out.lines.empty());
  ASSERT_EQ(wrong_arity.out.approximations.size(), 1U);
  EXPECT_EQ(wrong_arity.out.approximations[0], "the model has no rule for !A with 2 arguments: no Duration or ResourceUsage");
  EXPECT_TRUE(lines_of(model, "!B", 0).out.lines.empty());
  // SHOP's internal operators are never in a plan: no lines and nothing to say.
  Lines internal = lines_of(model, "!!INOP", 0);
  EXPECT_TRUE(internal.out.lines.empty());
  EXPECT_TRUE(internal.out.approximations.empty());
}

TEST(ModelLines, AModelWithoutMsKeepsItsUnitAndSaysSo) {
  auto model = model_of("steps.model", "unit step\noperator !a\n  duration 3\n");
  Lines l = lines_of(model, "!a", 0);
  EXPECT_EQ(l.out.lines, (std::vector<std::string>{"  (Constraint Duration[3,3](task))"}));
  ASSERT_EQ(l.out.approximations.size(), 1U);
  EXPECT_NE(l.out.approximations[0].find("unit 'step' names no ms factor"), std::string::npos);
}

}  // namespace
}  // namespace sc::translators
