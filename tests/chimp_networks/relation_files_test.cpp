// Every relation name used by a Constraint in the thesis listings and the reference inputs
// resolves, and every bound group written there is accepted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "chimp/temporal/allen.hpp"

namespace sc::chimp {
namespace {

namespace fs = std::filesystem;

Time bound_value(const std::string& text) { return text == "INF" ? kInf : std::stoll(text); }

TEST(RelationFiles, EveryConstraintInTheSharedFilesResolves) {
  const fs::path shared(SHOPCHIMP_SHARED_DIR);
  if (!fs::exists(shared / "spec")) GTEST_SKIP() << "no shared folder";
  // (Constraint Name[lo,hi][lo,hi](args): names and bound groups; "Release [0,0]" has a space.
  const std::regex constraint(R"(\(Constraint\s+([A-Za-z]+)\s*((?:\[[^\]]*\]\s*)*)\()");
  const std::regex group(R"(\[\s*(-?\d+|INF)\s*,\s*(-?\d+|INF)\s*\])");
  std::set<std::string> names;
  size_t uses = 0;
  for (const fs::path& root : {shared / "spec" / "thesis-listings", shared / "oracle" / "chimp" / "inputs"}) {
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      const auto ext = entry.path().extension();
      if (ext != ".ddl" && ext != ".pdl") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      const std::string content = text.str();
      for (std::sregex_iterator it(content.begin(), content.end(), constraint), end; it != end; ++it) {
        const std::string name = (*it)[1];
        // Commented-out experiments (e.g. "#(Constraint Deadline[INF,INF]") are not input.
        const auto line_start = content.rfind('\n', static_cast<size_t>(it->position())) + 1;
        if (content.find('#', line_start) < static_cast<size_t>(it->position())) continue;
        SCOPED_TRACE(entry.path().string() + ": " + it->str());
        const Relation relation = relation_named(name);
        std::vector<Bounds> groups;
        const std::string bounds_text = (*it)[2];
        for (std::sregex_iterator g(bounds_text.begin(), bounds_text.end(), group), gend; g != gend; ++g) {
          groups.push_back({bound_value((*g)[1]), bound_value((*g)[2])});
        }
        EXPECT_NO_THROW((void)make_relation(relation, groups));
        names.insert(name);
        ++uses;
      }
    }
  }
  EXPECT_GT(uses, 1000u);
  for (const char* expected : {"Before", "BeforeOrMeets", "Meets", "During", "Starts", "Finishes",
                               "Equals", "Overlaps", "OverlappedBy", "Duration", "Release", "Deadline"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected;
  }
}

}  // namespace
}  // namespace sc::chimp
