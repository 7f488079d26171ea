// Manifests: problem files relative to the manifest, names per line, and errors that name
// file:line:col.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "evaluation/problem_set.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::evaluation {
namespace {

namespace fs = std::filesystem;

class ManifestTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("shopchimp-manifest-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_ / "problems");
    std::ofstream(dir_ / "problems/a.lisp") << "(defproblem a d () ())\n";
    std::ofstream(dir_ / "problems/b.lisp") << "(defproblem b d () ())\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The manifest registered under a path in dir_, so relative names resolve there.
  uint32_t manifest(const std::string& text) {
    return SourceManager::global().add((dir_ / "campaign.manifest").string(), text);
  }
  std::string error_of(const std::string& text) {
    try {
      read_manifest(manifest(text));
    } catch (const Error& e) {
      return e.render();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ManifestTest, ReadsFilesRelativeToTheManifestAndTheirNames) {
  auto lines = read_manifest(manifest("# the campaign\nproblems/a.lisp\n\n  problems/b.lisp  B other  # two\n"));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].file, (dir_ / "problems/a.lisp").string());
  EXPECT_TRUE(lines[0].names.empty());
  EXPECT_EQ(lines[0].file_loc.line, 2u);
  EXPECT_EQ(lines[1].names, (std::vector<std::string>{"B", "other"}));
  EXPECT_EQ(lines[1].file_loc.line, 4u);
  EXPECT_EQ(lines[1].file_loc.column, 3u);
  EXPECT_EQ(lines[1].name_locs[1].column, 22u);
}

TEST_F(ManifestTest, AMissingProblemFileIsReportedAtItsField) {
  std::string error = error_of("problems/a.lisp\n   problems/nope.lisp\n");
  EXPECT_EQ(error.rfind((dir_ / "campaign.manifest").string() + ":2:4: error: expected a SHOP problem file but '", 0),
            0u)
      << error;
  EXPECT_NE(error.find("nope.lisp' is not a readable file"), std::string::npos) << error;
  // A folder is not a problem file either.
  EXPECT_NE(error_of("problems\n").find(":1:1: error: expected a SHOP problem file"), std::string::npos);
}

TEST_F(ManifestTest, HandWrittenChimpFilesPerLine) {
  std::ofstream(dir_ / "problems/a.ddl") << "";
  std::ofstream(dir_ / "problems/a.pdl") << "";
  auto lines = read_manifest(manifest("problems/a.lisp A chimp-domain=problems/a.ddl chimp-problem=problems/a.pdl\n"));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].names, (std::vector<std::string>{"A"}));
  EXPECT_EQ(lines[0].chimp_domain, (dir_ / "problems/a.ddl").string());
  EXPECT_EQ(lines[0].chimp_problem, (dir_ / "problems/a.pdl").string());
  EXPECT_NE(error_of("problems/a.lisp chimp-domain=problems/a.ddl\n")
                .find(":1:1: error: expected both chimp-domain=FILE and chimp-problem=FILE, or neither"),
            std::string::npos);
  EXPECT_NE(error_of("problems/a.lisp chimp-domain=problems/a.ddl chimp-problem=nope.pdl\n")
                .find(":1:59: error: expected a CHIMP problem file but '"),
            std::string::npos)
      << error_of("problems/a.lisp chimp-domain=problems/a.ddl chimp-problem=nope.pdl\n");
  EXPECT_NE(error_of("problems/a.lisp colour=red\n").find(":1:17: error: expected chimp-domain=FILE or chimp-problem=FILE but found 'colour=red'"),
            std::string::npos);
}

TEST_F(ManifestTest, ANameListedTwiceOnALineIsReportedAtTheSecond) {
  std::string error = error_of("problems/a.lisp x y X\n");
  EXPECT_NE(error.find("campaign.manifest:1:21: error: problem X is listed twice on this line (first at column 17)"),
            std::string::npos)
      << error;
}

TEST_F(ManifestTest, TwoEntriesWithOneNameAreRefusedAtTheSecond) {
  uint32_t file = manifest("problems/a.lisp\nproblems/b.lisp\n");
  SourceLoc first{file, 1, 1};
  SourceLoc second{file, 2, 1};
  std::vector<ProblemEntry> entries = {{"A", {}, first, {}, {}}, {"A", {}, second, {}, {}}};
  try {
    check_unique_names(entries);
    FAIL() << "duplicate accepted";
  } catch (const Error& e) {
    EXPECT_NE(e.render().find("campaign.manifest:2:1: error: problem A is planned twice in this campaign (first at "),
              std::string::npos)
        << e.render();
  }
  // Names that would share a plan folder count as the same.
  EXPECT_THROW(check_unique_names({{"A/B", {}, {}, {}, {}}, {"A_B", {}, {}, {}, {}}}), Error);
  EXPECT_NO_THROW(check_unique_names({{"A", {}, {}, {}, {}}, {"B", {}, {}, {}, {}}}));
}

TEST(FileStem, KeepsSafeCharactersOnly) {
  EXPECT_EQ(file_stem("SERVE-COFFEE-1"), "SERVE-COFFEE-1");
  EXPECT_EQ(file_stem("shop+postpass"), "shop+postpass");
  EXPECT_EQ(file_stem("a/b c"), "a_b_c");
  EXPECT_EQ(file_stem(""), "_");
}

}  // namespace
}  // namespace sc::evaluation
