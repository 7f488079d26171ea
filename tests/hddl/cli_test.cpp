// `shopchimp shop` and `shopchimp validate` on HDDL files: recognition, output in the HDDL
// vocabulary, our verifier accepting every written plan, errors and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hddl_text.hpp"

namespace sc::parsers::hddl::test {
namespace {

class HddlCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shopchimp-hddl-cli-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    domain_ = write("domain.hddl", kDomain);
    problem_ = write("p1.hddl", kProblem);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  int run(const std::string& args) {
    const std::string out = (dir_ / "stdout").string(), err = (dir_ / "stderr").string();
    const int status = std::system((std::string(SHOPCHIMP_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
    out_ = slurp(out);
    err_ = slurp(err);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::filesystem::path dir_;
  std::string domain_, problem_, out_, err_;
};

TEST_F(HddlCli, IpcPlanInTheHddlVocabularyPassesOurVerifier) {
  ASSERT_EQ(run("shop " + domain_ + " " + problem_ + " --format ipc"), 0) << err_;
  EXPECT_EQ(out_.rfind("==>\n", 0), 0u) << out_;
  EXPECT_NE(out_.find(" drive Truck depot a\n"), std::string::npos) << out_;  // the objects' spelling
  EXPECT_NE(out_.find("deliver p1 c -> m-deliver"), std::string::npos) << out_;
  EXPECT_EQ(out_.find('%'), std::string::npos) << out_;  // no synthetic root, goal or marks
  EXPECT_EQ(out_.find('!'), std::string::npos) << out_;
  EXPECT_EQ(out_.find("DRIVE"), std::string::npos) << out_;
  const std::string plan = write("plan.ipc", out_);
  // Same input, same bytes.
  ASSERT_EQ(run("shop " + domain_ + " " + problem_ + " --format ipc"), 0);
  EXPECT_EQ(out_, slurp(plan));
  ASSERT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan), 0) << out_ << err_;
  EXPECT_NE(out_.find("valid: a decomposition"), std::string::npos) << out_;
  ASSERT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan + " --steps-only"), 0) << out_ << err_;
}

TEST_F(HddlCli, FilesInEitherOrderAndTextOutput) {
  ASSERT_EQ(run("shop " + problem_ + " " + domain_), 0) << err_;
  EXPECT_EQ(out_.rfind("; problem tiny-1\n; plan: length ", 0), 0u) << out_;
  EXPECT_NE(out_.find("\n(drive Truck depot a)\n"), std::string::npos) << out_;
}

TEST_F(HddlCli, ValidateRejectsABrokenPlan) {
  ASSERT_EQ(run("shop " + domain_ + " " + problem_ + " --format ipc"), 0) << err_;
  // The first drive starts where the truck is not: the replay names the step.
  std::string broken = out_;
  const size_t first = broken.find(" drive Truck depot a\n");
  ASSERT_NE(first, std::string::npos);
  broken.replace(first, 21, " drive Truck a b\n");
  const std::string plan = write("broken.ipc", broken);
  EXPECT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan + " --steps-only"), 1) << out_ << err_;
  EXPECT_NE(out_.find("invalid: step 1 (drive)"), std::string::npos) << out_;
  EXPECT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan), 1) << out_ << err_;
  EXPECT_NE(out_.find("invalid: no decomposition"), std::string::npos) << out_;
}

TEST_F(HddlCli, ValidateChecksTheGoal) {
  // A plan that only moves the truck executes but leaves the goal unreached.
  const std::string plan = write("moves.ipc", "==>\n0 drive Truck depot a\nroot\n<==\n");
  EXPECT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan + " --steps-only"), 1) << out_ << err_;
  EXPECT_NE(out_.find("the goal does not hold"), std::string::npos) << out_;
}

TEST_F(HddlCli, BadInputIsExitTwoWithLocation) {
  const std::string bad = write("bad.hddl", "(define (domain d)\n  (:predicates (p ?x - thing)))\n");
  EXPECT_EQ(run("shop " + bad + " " + problem_), 2);
  EXPECT_NE(err_.find("bad.hddl:2:24: error: expected a declared type but found 'thing'"), std::string::npos) << err_;
  const std::string neither = write("plan.txt", "hello world\n");
  EXPECT_EQ(run("shop " + neither), 2);
  EXPECT_NE(err_.find("plan.txt:1:1: error: neither SHOP Lisp nor HDDL"), std::string::npos) << err_;
  const std::string shop = write("x.lisp", "(defdomain x ())\n");
  EXPECT_EQ(run("shop " + domain_ + " " + shop + " " + problem_), 2);
  EXPECT_NE(err_.find("a SHOP Lisp file among HDDL files"), std::string::npos) << err_;
  EXPECT_EQ(run("shop " + domain_), 2);
  EXPECT_NE(err_.find("expected an HDDL problem file too"), std::string::npos) << err_;
  EXPECT_EQ(run("shop " + domain_ + " " + problem_ + " --tree"), 2);
}

TEST_F(HddlCli, TranslatedToChimpPlansAndTheChimpPlanPassesTheHddlVerifier) {
  const std::string out = (dir_ / "tiny").string();
  ASSERT_EQ(run("translate " + domain_ + " " + problem_ + " -o " + out + " --strict"), 0) << out_ << err_;
  EXPECT_NE(err_.find("translation: EXACT"), std::string::npos) << err_;
  std::istringstream ddl(slurp(out + ".ddl"));
  std::string marked;  // lines with the bookkeeping of shop/hddl's search techniques
  for (std::string line; std::getline(ddl, line);)
    for (const char* mark : {"%VISIT", "%STATE-KEY", "%PROGRESS"})
      if (line.rfind('#', 0) != 0 && line.find(mark) != std::string::npos) marked += line + "\n";
  EXPECT_EQ(marked, "");
  ASSERT_EQ(run("chimp " + out + ".ddl " + out + ".pdl --check --format json --time-limit 60"), 0) << out_ << err_;
  const std::string plan = write("chimp.json", out_);
  ASSERT_EQ(run("validate " + domain_ + " " + problem_ + " " + plan), 0) << out_ << err_;
  EXPECT_NE(out_.find("valid: a decomposition"), std::string::npos) << out_;
  // The verifier is not fooled by a CHIMP plan with a wrong argument.
  std::string wrong = slurp(plan);
  const size_t drive = wrong.find("\"!DRIVE\", \"args\": [\"TRUCK\", \"");
  ASSERT_NE(drive, std::string::npos) << wrong;
  wrong.replace(wrong.find("\"TRUCK\"", drive), 7, "\"P1\"");
  EXPECT_EQ(run("validate " + domain_ + " " + problem_ + " " + write("wrong.json", wrong)), 1) << out_ << err_;
}

TEST_F(HddlCli, LimitsEndTheSearchWithExitThree) {
  EXPECT_EQ(run("shop " + domain_ + " " + problem_ + " --no-cycle-avoidance --no-pull-up --no-deferred-binding --time-limit 2 --memory-limit 500"), 3) << out_ << err_;
  EXPECT_NE(err_.find("search stopped"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::parsers::hddl::test
