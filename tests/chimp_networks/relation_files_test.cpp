// Every relation name used by a Constraint in the thesis listings and the reference inputs
// resolves, and every bound group written there is accepted.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "chimp/temporal/allen.hpp"

namespace sc::chimp {
namespace {

namespace fs = std::filesystem;

struct Use {
  std::string name;
  std::vector<Bounds> groups;
};

Time bound_value(std::string text) {
  std::erase(text, ' ');
  return text == "INF" ? kInf : std::stoll(text);
}

// "(Constraint Name[lo,hi][lo,hi](args" -> name and bound groups; spaces may precede a group
// and stand inside it ("Release [0,0]", "[4000 ,INF]"). Commented-out lines are skipped.
std::vector<Use> constraint_uses(const std::string& text) {
  std::vector<Use> uses;
  const std::string key = "(Constraint";
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + 1)) {
    const size_t line_start = text.rfind('\n', at) + 1;  // npos + 1 == 0 on the first line
    if (text.find('#', line_start) < at) continue;
    size_t i = at + key.size();
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    Use use;
    while (i < text.size() && std::isalpha(static_cast<unsigned char>(text[i]))) use.name += text[i++];
    for (;;) {
      while (i < text.size() && text[i] == ' ') ++i;
      if (i >= text.size() || text[i] != '[') break;
      const size_t close = text.find(']', i);
      const std::string inside = text.substr(i + 1, close - i - 1);
      const size_t comma = inside.find(',');
      use.groups.push_back({bound_value(inside.substr(0, comma)), bound_value(inside.substr(comma + 1))});
      i = close + 1;
    }
    uses.push_back(std::move(use));
  }
  return uses;
}

TEST(RelationFiles, EveryConstraintInTheSharedFilesResolves) {
  const fs::path shared(SHOPCHIMP_SHARED_DIR);
  if (!fs::exists(shared / "spec")) GTEST_SKIP() << "no shared folder";
  std::set<std::string> names;
  size_t count = 0;
  for (const fs::path& root : {shared / "spec" / "thesis-listings", shared / "oracle" / "chimp" / "inputs"}) {
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      const auto ext = entry.path().extension();
      if (ext != ".ddl" && ext != ".pdl") continue;
      std::ifstream in(entry.path());
      std::stringstream text;
      text << in.rdbuf();
      for (const Use& use : constraint_uses(text.str())) {
        SCOPED_TRACE(entry.path().string() + ": " + use.name);
        EXPECT_NO_THROW((void)make_relation(relation_named(use.name), use.groups));
        names.insert(use.name);
        ++count;
      }
    }
  }
  EXPECT_GT(count, 1000u);
  for (const char* expected : {"Before", "BeforeOrMeets", "Meets", "During", "Starts", "Finishes",
                               "Equals", "Overlaps", "OverlappedBy", "Duration", "Release", "Deadline"}) {
    EXPECT_EQ(names.count(expected), 1u) << expected;
  }
}

}  // namespace
}  // namespace sc::chimp
