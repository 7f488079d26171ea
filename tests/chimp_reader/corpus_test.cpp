// Every CHIMP domain and problem of the thesis listings and of the original CHIMP's bundled
// inputs parses and loads; counts are checked against numbers taken by hand from the files.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>

#include "chimp/model/load.hpp"
#include "support/diagnostic.hpp"
#include "tests/chimp_reader/test_support.hpp"

namespace sc::chimp {
namespace {

using testing::files_below;
using testing::shared_dir;
using testing::text;

#define REQUIRE_SHARED()                                        \
  if (shared_dir().empty()) GTEST_SKIP() << "../shared absent"; \
  const auto shared = shared_dir()

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Occurrences of `word` outside `#` comments, counted on the raw text.
size_t uncommented_count(const std::string& text, const std::string& word) {
  size_t found = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    line = line.substr(0, line.find('#'));
    for (size_t at = line.find(word); at != std::string::npos; at = line.find(word, at + 1))
      ++found;
  }
  return found;
}

// Replaces the only occurrence of `from` in `text` (the test fails if there is none).
std::string patched(std::string text, const std::string& from, const std::string& to) {
  auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

const Schema* find_schema(const Domain& d, const std::vector<Schema>& list,
                          const std::string& name, size_t nth = 0) {
  for (const auto& s : list)
    if (text(d, s.name()) == name && nth-- == 0) return &s;
  return nullptr;
}

bool has_warning(const std::vector<Warning>& warnings, uint32_t line, const std::string& part) {
  return std::any_of(warnings.begin(), warnings.end(), [&](const Warning& w) {
    return w.loc.line == line && w.message.find(part) != std::string::npos;
  });
}

struct DomainCounts {
  const char* path;  // below ../shared
  size_t operators, methods, resources, state_variables, fluent_usages;
};

// Counted by hand from the files ((:operator / (:method / (Resource / (StateVariable lines
// that are not commented out).
const DomainCounts kDomains[] = {
    {"oracle/chimp/inputs/domains/ordered_domain.ddl", 12, 30, 6, 4, 2},
    {"oracle/chimp/inputs/domains/race_domain.ddl", 11, 33, 5, 4, 2},
    {"oracle/chimp/inputs/domains/transterra_v1.ddl", 8, 24, 10, 0, 8},
    {"oracle/chimp/inputs/domains/dwr/dwr.ddl", 7, 14, 0, 10, 0},
    {"oracle/chimp/inputs/domains/dwr/dwr_resources2.ddl", 7, 14, 4, 10, 0},
    {"spec/thesis-listings/race_domain_D1.ddl", 12, 28, 6, 4, 2},
    {"spec/thesis-listings/dwr_domain_D2.ddl", 7, 14, 4, 10, 0},
};

TEST(ChimpCorpus, DomainsLoadWithHandCountedSizes) {
  REQUIRE_SHARED();
  for (const auto& expected : kDomains) {
    SCOPED_TRACE(expected.path);
    Domain d = load_domain((shared / expected.path).string());
    EXPECT_EQ(d.operators.size(), expected.operators);
    EXPECT_EQ(d.methods.size(), expected.methods);
    EXPECT_EQ(d.resources.size(), expected.resources);
    EXPECT_EQ(d.state_variables.size(), expected.state_variables);
    EXPECT_EQ(d.fluent_resource_usages.size(), expected.fluent_usages);
  }
}

TEST(ChimpCorpus, RaceDomainD1Details) {
  REQUIRE_SHARED();
  Domain d = load_domain((shared / "spec/thesis-listings/race_domain_D1.ddl").string());
  EXPECT_EQ(text(d, d.name), "RACEDomain");
  EXPECT_EQ(d.max_args, 5u);
  EXPECT_EQ(d.predicate_symbols.size(), 35u);

  const Schema* pick = find_schema(d, d.operators, "!pick_up_object");
  ASSERT_NE(pick, nullptr);
  EXPECT_FALSE(pick->weight_given);
  EXPECT_EQ(pick->weight, 0);
  EXPECT_EQ(pick->head.args.size(), 2u);
  EXPECT_EQ(pick->preconditions.size(), 4u);
  EXPECT_EQ(pick->effects.size(), 1u);
  EXPECT_EQ(pick->negative_effects, (std::vector<uint32_t>{0, 3}));  // (Del p1) (Del p4)
  EXPECT_EQ(pick->temporal.size(), 6u);
  EXPECT_EQ(pick->resource_usages.size(), 2u);
  // (Constraint Duration[4000,INF](task)) is the last constraint.
  const auto& duration = pick->temporal.back();
  EXPECT_EQ(duration.relation, Relation::Duration);
  EXPECT_EQ(duration.bounds, (std::vector<Bounds>{{4000, kInf}}));
  EXPECT_EQ(duration.from.kind, ElementRef::Kind::Task);
  // (Constraint Meets(p4,e1))
  const auto& meets = pick->temporal[4];
  EXPECT_EQ(meets.relation, Relation::Meets);
  EXPECT_EQ(meets.from, (ElementRef{ElementRef::Kind::Precondition, 3}));
  EXPECT_EQ(meets.to, (ElementRef{ElementRef::Kind::Effect, 0}));
  // Variables: ?obj ?arm from the head first.
  ASSERT_GE(pick->variables.size(), 2u);
  EXPECT_EQ(pick->variables[0], "obj");
  EXPECT_EQ(pick->variables[1], "arm");
  EXPECT_EQ(pick->loc.line, 93u);  // the (:operator line

  // !place_object: the two Param-filtered usages name undeclared resources and are dropped.
  const Schema* place = find_schema(d, d.operators, "!place_object");
  ASSERT_NE(place, nullptr);
  ASSERT_EQ(place->resource_usages.size(), 1u);
  EXPECT_EQ(text(d, d.resources[place->resource_usages[0].resource].name), "objManCapacity");
  EXPECT_TRUE(has_warning(d.warnings, 131, "leftArm1ManCapacity"));
  EXPECT_TRUE(has_warning(d.warnings, 134, "rightArm1ManCapacity"));

  EXPECT_EQ(d.operators_for(d.symbols->intern("!move_arm_to_side")).size(), 3u);
  EXPECT_EQ(d.methods_for(d.symbols->intern("assume_manipulation_pose")).size(), 3u);
  const Schema* amp = find_schema(d, d.methods, "assume_manipulation_pose", 2);
  ASSERT_NE(amp, nullptr);
  EXPECT_TRUE(amp->weight_given);
  EXPECT_EQ(amp->weight, 8);
  EXPECT_EQ(amp->subtasks.size(), 4u);
  EXPECT_EQ(amp->orderings.size(), 3u);

  const Schema* serve = find_schema(d, d.methods, "serve_coffee_to_guest");
  ASSERT_NE(serve, nullptr);
  EXPECT_EQ(serve->preconditions.size(), 2u);
  EXPECT_EQ(serve->subtasks.size(), 3u);
  EXPECT_EQ(serve->restrictions.size(), 4u);
  EXPECT_EQ(serve->orderings.size(), 2u);

  // (StateVariable RobotAt 2 n) and (FluentResourceUsage (Usage leftArm1 1) (Fluent Holding)
  // (Param 2 leftArm1)).
  EXPECT_EQ(text(d, d.state_variables[0].predicate), "RobotAt");
  EXPECT_EQ(d.state_variables[0].position, 2u);
  EXPECT_EQ(d.state_variables[0].values, (std::vector<SymbolId>{d.padding}));
  const auto& fru = d.fluent_resource_usages[0];
  EXPECT_EQ(text(d, d.resources[fru.resource].name), "leftArm1");
  EXPECT_EQ(text(d, fru.predicate), "Holding");
  ASSERT_EQ(fru.params.size(), 1u);
  EXPECT_EQ(fru.params[0].position, 2u);
  EXPECT_EQ(text(d, fru.params[0].value), "leftArm1");
}

TEST(ChimpCorpus, DwrDomainD2ParamUsagesAndWeights) {
  REQUIRE_SHARED();
  Domain d = load_domain((shared / "spec/thesis-listings/dwr_domain_D2.ddl").string());
  const Schema* leave = find_schema(d, d.operators, "!leave");
  ASSERT_NE(leave, nullptr);
  ASSERT_EQ(leave->resource_usages.size(), 2u);
  EXPECT_EQ(text(d, d.resources[leave->resource_usages[0].resource].name), "r1Activity");
  ASSERT_EQ(leave->resource_usages[0].params.size(), 1u);
  EXPECT_EQ(leave->resource_usages[0].params[0].position, 1u);
  EXPECT_EQ(text(d, leave->resource_usages[0].params[0].value), "r1");
  EXPECT_EQ(leave->negative_effects.size(), 2u);
  // Line 287: (:method 0 — an explicit zero weight.
  auto explicit_zero = std::find_if(d.methods.begin(), d.methods.end(),
                                    [](const Schema& s) { return s.loc.line == 287; });
  ASSERT_NE(explicit_zero, d.methods.end());
  EXPECT_TRUE(explicit_zero->weight_given);
  EXPECT_EQ(explicit_zero->weight, 0);
  size_t before_or_meets = 0;
  for (const auto& list : {&d.operators, &d.methods})
    for (const auto& s : *list)
      for (const auto& c : s.temporal) before_or_meets += c.relation == Relation::BeforeOrMeets;
  EXPECT_EQ(before_or_meets, 19u);  // DIFFERENCES.md: 19 uses, all in D.2
}

// D.3 and D.4 carry transcription defects (DIFFERENCES.md). The raw files fail with a precise
// message; with the three documented corrections they load.
TEST(ChimpCorpus, SpaceListingsFailPreciselyAndLoadWhenCorrected) {
  REQUIRE_SHARED();
  const auto d3_path = (shared / "spec/thesis-listings/space_domain_D3.ddl").string();
  const auto d4_path = (shared / "spec/thesis-listings/space_problem_D4.pdl").string();
  std::string d3 = read(d3_path);

  EXPECT_EQ(testing::domain_error("D3.ddl", d3),
            "D3.ddl:7:1: error: expected '(' or end of file but found '!tuck_arms'");
  std::string d3_paren_fixed = patched(d3, "!pickup_basecamp)\n", "!pickup_basecamp\n");
  EXPECT_EQ(testing::domain_error("D3b.ddl", d3_paren_fixed),
            "D3b.ddl:367:2: error: expected method element (Head, Pre, Sub, Ordering, Values, "
            "NotValues, Type, NotType, VarDifferent, Constraint, ResourceUsage, IC) but found "
            "'rdering'");
  Domain space = testing::domain_from_text(
      "D3c.ddl", patched(d3_paren_fixed, "(rdering s1 s2)", "(Ordering s1 s2)"));
  EXPECT_EQ(space.operators.size(), 9u);
  EXPECT_EQ(space.methods.size(), 24u);
  EXPECT_EQ(space.fluent_resource_usages.size(), 5u);
  const auto& filled = space.fluent_resource_usages[0];
  EXPECT_EQ(text(space, space.resources[filled.resource].name), "FilledSampleStorageCapacityRover");
  ASSERT_EQ(filled.params.size(), 2u);
  EXPECT_EQ(filled.params[1].position, 3u);
  EXPECT_EQ(text(space, filled.params[1].value), "filled");

  std::string d4 = read(d4_path);
  EXPECT_EQ(testing::problem_error("D4.pdl", d4, space),
            "D4.pdl:18:20: error: expected an argument symbol (ArgumentSymbols) but found "
            "'rovers'");
  Problem p = testing::problem_from_text(
      "D4b.pdl", patched(d4, "RobotAt(rovers", "RobotAt(rover1"), space);
  EXPECT_EQ(p.tasks.size(), 13u);
  EXPECT_EQ(p.fluents.size(), 13u);
  EXPECT_EQ(p.orderings.size(), 12u);
  // (Constraint Release[0,1](t1)) is the only Release on a task.
  size_t task_releases = 0;
  for (const auto& c : p.constraints) {
    if (c.relation == Relation::Release && c.from.kind == ProblemRef::Kind::Task) {
      ++task_releases;
      EXPECT_EQ(c.bounds, (std::vector<Bounds>{{0, 1}}));
      EXPECT_EQ(text(space, p.tasks[c.from.index].label), "t1");
    }
  }
  EXPECT_EQ(task_releases, 1u);
}

// Which domain each bundled problem belongs to, by folder (as the original runs used them).
std::vector<std::string> domains_for(const std::string& relative) {
  const std::string base = "oracle/chimp/inputs/domains/";
  if (relative.starts_with(base + "dwr/"))
    return {base + "dwr/dwr.ddl", base + "dwr/dwr_resources2.ddl"};
  if (relative.starts_with("oracle/chimp/inputs/problems/transterra_problems_v1/"))
    return {base + "transterra_v1.ddl"};
  if (relative.starts_with("oracle/chimp/inputs/problems/"))
    return {base + "ordered_domain.ddl", base + "race_domain.ddl"};
  return {};
}

TEST(ChimpCorpus, EveryBundledProblemLoads) {
  REQUIRE_SHARED();
  std::map<std::string, Domain> domains;
  size_t loaded = 0;
  for (const auto& path : files_below(shared / "oracle/chimp/inputs", ".pdl")) {
    const std::string relative = std::filesystem::relative(path, shared).string();
    SCOPED_TRACE(relative);
    auto names = domains_for(relative);
    ASSERT_FALSE(names.empty()) << "no domain known for this problem";
    for (const auto& name : names) {
      if (!domains.contains(name)) domains.emplace(name, load_domain((shared / name).string()));
      const Domain& domain = domains.at(name);
      // The one broken file: line 100 lacks a ')' (the original's ProblemParser fails on it
      // too); the reader reports where the missing parenthesis is noticed.
      if (relative == "oracle/chimp/inputs/domains/dwr/test_m_navigate0.pdl") {
        try {
          (void)load_problem(path.string(), domain);
          ADD_FAILURE() << "expected a parse error";
        } catch (const Error& e) {
          EXPECT_EQ(e.where().line, 101u);
          EXPECT_EQ(e.where().column, 1u);
          EXPECT_STREQ(e.what(), "expected ')' but found '('");
        }
        continue;
      }
      Problem p = load_problem(path.string(), domain);
      const std::string source = read(path);
      size_t redefined = std::count_if(p.warnings.begin(), p.warnings.end(), [](const Warning& w) {
        return w.message.find("is defined again") != std::string::npos;
      });
      EXPECT_EQ(p.tasks.size() + p.fluents.size() + redefined,
                uncommented_count(source, "(Task ") + uncommented_count(source, "(Fluent "));
      for (const auto& c : p.constraints) EXPECT_TRUE(c.loc.known());
      ++loaded;
    }
  }
  // 84 problem files: 38 DWR (two domains each, one broken), 22 TransTerrA, 24 RACE (two
  // domains each).
  EXPECT_EQ(loaded, 37u * 2 + 22 + 24 * 2);
}

TEST(ChimpCorpus, CoffeeProblemContents) {
  REQUIRE_SHARED();
  Domain d = load_domain((shared / "oracle/chimp/inputs/domains/ordered_domain.ddl").string());
  Problem p = load_problem(
      (shared / "oracle/chimp/inputs/problems/test_m_serve_coffee_problem_1.pdl").string(), d);
  ASSERT_EQ(p.tasks.size(), 1u);
  EXPECT_EQ(text(d, p.tasks[0].predicate), "serve_coffee_to_guest");
  EXPECT_EQ(p.tasks[0].args, (std::vector<SymbolId>{d.symbols->intern("placingAreaNorthLeftTable2")}));
  EXPECT_TRUE(p.tasks[0].is_ground());
  auto on_task = p.constraints_on({ProblemRef::Kind::Task, 0});
  ASSERT_EQ(on_task.size(), 1u);
  const auto& deadline = p.constraints[on_task[0]];
  EXPECT_EQ(deadline.relation, Relation::Deadline);
  EXPECT_EQ(deadline.bounds, (std::vector<Bounds>{{0, 1650000}}));
  EXPECT_EQ(deadline.loc.line, 102u);
  const auto& manipulation_areas = p.instances_of(d.symbols->intern("ManipulationArea"));
  EXPECT_EQ(manipulation_areas.size(), 5u);
}

TEST(ChimpCorpus, OpenTaskArgumentsAndRepeatedLabels) {
  REQUIRE_SHARED();
  const std::string base = "oracle/chimp/inputs/";
  Domain dwr = load_domain((shared / base / "domains/dwr/dwr.ddl").string());
  Problem bring = load_problem((shared / base / "domains/dwr/test/test_m_bring0.pdl").string(), dwr);
  ASSERT_EQ(bring.tasks.size(), 1u);
  EXPECT_EQ(bring.tasks[0].variable_args, (std::vector<uint32_t>{0}));
  EXPECT_EQ(text(dwr, bring.tasks[0].args[0]), "?c12");

  Domain space = load_domain((shared / base / "domains/transterra_v1.ddl").string());
  Problem meet = load_problem(
      (shared / base / "problems/transterra_problems_v1/test_m_rendezvous_meet2.pdl").string(),
      space);
  // t2 is defined on lines 46 and 47; the second definition wins.
  EXPECT_TRUE(has_warning(meet.warnings, 47, "replaces"));
  auto t2 = std::find_if(meet.tasks.begin(), meet.tasks.end(),
                         [&](const GroundFluent& t) { return text(space, t.label) == "t2"; });
  ASSERT_NE(t2, meet.tasks.end());
  EXPECT_EQ(text(space, t2->predicate), "!move_to");
  EXPECT_EQ(meet.tasks.size(), 4u);
}

}  // namespace
}  // namespace sc::chimp
