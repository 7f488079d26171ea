// Generated problems read and solve: `shopchimp generate` writes the same bytes for the same
// seed, the SHOP2 RACE problems are solved by `shopchimp shop` on the legacy RACE domain
// and validated, the SHOP2 DWR problems likewise on domains/shop2/dwr, and the CHIMP problems are solved by `shopchimp chimp` in the thesis's
// configurations with a plan that passes the independent check.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

const std::string kShared = SHOPCHIMP_SHARED_DIR;
const std::string kChimpInputs = kShared + "/oracle/chimp/inputs";
const std::string kRaceShop2 = kShared + "/oracle/shop3/race/shop2_domain.lisp";
const std::string kRaceChimp = kChimpInputs + "/domains/ordered_domain.ddl";
const std::string kDwrChimp = kChimpInputs + "/domains/dwr/dwr_resources2.ddl";
const std::string kMoveDurations = kShared + "/oracle/chimp/move_duration_lookup.tsv";
const std::string kRaceThesisFlags = " --htn-unification --guess-ordering --move-durations " + kMoveDurations;
const std::string kDwrThesisFlags =
    " --route-planning --guess-ordering --heuristic deepest,fewestsubs,newest --horizon 600000";

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class GeneratedProblems : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kRaceShop2)) GTEST_SKIP() << "../shared absent";
    dir_ = std::filesystem::temp_directory_path() /
           ("shopchimp-generate-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }

  // Exit code of `shopchimp ARGS`; stdout in out_.
  int run(const std::string& args) {
    std::string out = (dir_ / "stdout").string();
    int status = std::system(("timeout 120 " + std::string(SHOPCHIMP_BINARY) + " " + args + " >" + out + " 2>" +
                              (dir_ / "stderr").string())
                                 .c_str());
    out_ = read(out);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string generate(const std::string& kind, int seed, int goals) {
    EXPECT_EQ(run(fmt("generate " + kind, seed, goals) + " --out-dir " + dir_.string()), 0) << read(err());
    return (dir_ / (kind + "-g" + std::to_string(goals) + "-s" + std::to_string(seed))).string();
  }
  static std::string fmt(const std::string& head, int seed, int goals) {
    return head + " --seed " + std::to_string(seed) + " --goals " + std::to_string(goals);
  }
  std::string err() const { return (dir_ / "stderr").string(); }

  std::filesystem::path dir_;
  std::string out_;
};

TEST_F(GeneratedProblems, SameSeedSameBytesFromTheProgram) {
  ASSERT_EQ(run(fmt("generate race", 11, 5) + " --form shop2"), 0);
  std::string first = out_;
  ASSERT_EQ(run(fmt("generate race", 11, 5) + " --form shop2"), 0);
  EXPECT_EQ(out_, first);
  ASSERT_EQ(run(fmt("generate dwr", 11, 5)), 0);
  first = out_;
  ASSERT_EQ(run(fmt("generate dwr", 11, 5)), 0);
  EXPECT_EQ(out_, first);
  ASSERT_EQ(run(fmt("generate dwr", 11, 5) + " --form shop2"), 0);
  first = out_;
  ASSERT_EQ(run(fmt("generate dwr", 11, 5) + " --form shop2"), 0);
  EXPECT_EQ(out_, first);
  EXPECT_EQ(run(fmt("generate dwr", 11, 5) + " --form pddl"), 2);
  EXPECT_EQ(run(fmt("generate race", 11, 0)), 2);
  EXPECT_EQ(run("generate blocks --seed 1"), 2);
}

TEST_F(GeneratedProblems, RaceShop2ProblemsAreSolvedAndValidate) {
  for (int seed = 1; seed <= 3; ++seed) {
    for (int goals : {2, 3}) {
      std::string base = generate("race", seed, goals);
      std::string plan = base + ".plan";
      EXPECT_EQ(run("shop " + kRaceShop2 + " " + base + ".lisp"), 0) << base << "\n" << read(err());
      std::ofstream(plan, std::ios::binary) << out_;
      EXPECT_EQ(run("validate " + kRaceShop2 + " " + base + ".lisp " + plan), 0) << base << "\n" << out_;
    }
  }
}

// The SHOP2 form on the bundled SHOP2 DWR domain: solved, and `validate` accepts the plan
// as a decomposition of the problem's tasks.
TEST_F(GeneratedProblems, DwrShop2ProblemsAreSolvedAndValidate) {
  const std::string domain = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/dwr/dwr.lisp";
  for (int seed = 1; seed <= 3; ++seed) {
    for (int goals : {2, 4, 6}) {
      std::string base = generate("dwr", seed, goals);
      std::string plan = base + ".plan";
      EXPECT_EQ(run("shop " + domain + " " + base + ".lisp"), 0) << base << "\n" << read(err());
      std::ofstream(plan, std::ios::binary) << out_;
      EXPECT_EQ(run("validate " + domain + " " + base + ".lisp " + plan), 0) << base << "\n" << out_;
    }
  }
}

TEST_F(GeneratedProblems, RaceChimpProblemsAreSolvedInTheThesisConfiguration) {
  for (int seed = 1; seed <= 3; ++seed) {
    for (int goals : {2, 3}) {
      std::string base = generate("race", seed, goals);
      EXPECT_EQ(run("chimp " + kRaceChimp + " " + base + ".pdl --check" + kRaceThesisFlags), 0) << base << "\n"
                                                                                               << read(err());
      EXPECT_NE(out_.find("Check: passed"), std::string::npos) << base;
    }
  }
}

TEST_F(GeneratedProblems, DwrChimpProblemsAreSolvedInTheThesisConfiguration) {
  for (int seed = 1; seed <= 3; ++seed) {
    std::string base = generate("dwr", seed, 2);
    EXPECT_EQ(run("chimp " + kDwrChimp + " " + base + ".pdl --check" + kDwrThesisFlags), 0) << base << "\n"
                                                                                           << read(err());
    EXPECT_NE(out_.find("Check: passed"), std::string::npos) << base;
  }
}

}  // namespace
