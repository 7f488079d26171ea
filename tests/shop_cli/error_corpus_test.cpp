// The corpus of broken SHOP inputs (tests/shop_cli/cases/*.lisp): each file's first line says
// `; expect: LINE:COL text`; `shopchimp shop FILE` must exit with code 2 (never crash) and
// print "FILE:LINE:COL: error: ..." containing the text.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using sc::cli_test::Result;
using sc::cli_test::run_shop;
using sc::cli_test::run_tool;
using sc::cli_test::scratch_dir;

const fs::path kCases = fs::path(SHOPCHIMP_SOURCE_DIR) / "tests/shop_cli/cases";

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCases))
    if (e.path().extension() == ".lisp") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ErrorCorpus : public testing::TestWithParam<std::string> {};

TEST_P(ErrorCorpus, ReportsLocationAndExitsWithTwo) {
  const fs::path file = kCases / (GetParam() + ".lisp");
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  const std::string tag = "; expect: ";
  ASSERT_EQ(header.rfind(tag, 0), 0u) << file << " lacks the expectation line";
  const std::string rest = header.substr(tag.size());
  const std::string where = rest.substr(0, rest.find(' '));
  const std::string text = rest.substr(rest.find(' ') + 1);
  const Result r = run_shop({file.string()});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find(file.string() + ":" + where + ": error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Cases, ErrorCorpus, testing::ValuesIn(case_names()));

TEST(ShopCli, UnknownProblemNameIsBadInput) {
  const Result r = run_shop({(kCases / "wrong_arity.lisp").string(), "--problem", "nosuch"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no problem named NOSUCH"), std::string::npos) << r.err;
}

TEST(ShopCli, MissingFileIsBadInput) {
  const Result r = run_shop({(kCases / "does-not-exist.lisp").string()});
  EXPECT_EQ(r.code, 2) << r.err;
}

TEST(ShopCli, BadWhichIsBadInput) {
  const Result r = run_shop({(kCases / "wrong_arity.lisp").string(), "--which", "sideways"});
  EXPECT_EQ(r.code, 2) << r.err;
}

// validate --steps-only: replays a plan and names the first operator whose precondition fails
// (tests/verify has the decomposition checks).
TEST(ShopCli, ValidateReportsTheFirstFailingStep) {
  const auto dir = scratch_dir("shopchimp-validate-test");
  std::ofstream(dir / "d.lisp") << "(defdomain swap ((:operator (!pickup ?a) () () ((have ?a)))\n"
                                   "  (:operator (!drop ?a) ((have ?a)) ((have ?a)) ())))\n";
  std::ofstream(dir / "p.lisp") << "(defproblem p swap ((have banjo)) ((!drop banjo)))\n";
  std::ofstream(dir / "good.plan") << "(!DROP BANJO) 1.0\n(!PICKUP KIWI) 1.0\n";
  std::ofstream(dir / "bad.plan") << "; a comment\n(!drop banjo)\n(!drop banjo)\n";
  const auto args = [&](const char* plan) {
    return std::vector<std::string>{(dir / "d.lisp").string(), (dir / "p.lisp").string(), (dir / plan).string()};
  };
  auto replay = args("good.plan");  // its steps replay, but it is no decomposition of the task (!drop banjo)
  replay.push_back("--steps-only");
  const Result good = run_tool("validate", replay, " 2>&1");
  EXPECT_EQ(good.code, 0) << good.err;
  EXPECT_NE(good.err.find("valid: 2 steps, cost 2.0"), std::string::npos) << good.err;
  auto bad_replay = args("bad.plan");
  bad_replay.push_back("--steps-only");
  const Result bad = run_tool("validate", bad_replay, " 2>&1");
  EXPECT_EQ(bad.code, 1) << bad.err;
  EXPECT_NE(bad.err.find("invalid: step 2 (!DROP BANJO)"), std::string::npos) << bad.err;
}

// validate replays with limits too: a precondition whose helper never returns ends with 3.
TEST(ShopCli, ValidateStopsAtItsTimeLimit) {
  const auto dir = scratch_dir("shopchimp-validate-test");
  std::ofstream(dir / "loop.lisp") << "(defdomain d ((:operator (!a) ((eval (do () (nil)))) () ())))\n"
                                      "(defproblem p d () ((!a)))\n";
  std::ofstream(dir / "loop.plan") << "(!A)\n";
  const std::string file = (dir / "loop.lisp").string();
  const Result r = run_tool("validate", {file, file, (dir / "loop.plan").string(), "--time-limit", "1"},
                            " 2>&1 >/dev/null", "timeout 60 ");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("time limit of 1 s reached"), std::string::npos) << r.err;
}

// The limits also stop work between search nodes: a Lisp helper that loops or recurses
// (shallowly) for ever, one precondition whose join is astronomically long, a helper that
// conses without end. Each
// must end with exit code 3 and the limit's message (timeout 60 turns a hang into a failure).
class ShopLimits : public testing::TestWithParam<std::tuple<const char*, const char*, const char*, const char*>> {};

TEST_P(ShopLimits, StopWorkBetweenNodes) {
  const auto [name, precondition, limit, message] = GetParam();
  const auto dir = scratch_dir("shopchimp-limits-test");
  const fs::path file = dir / (std::string(name) + ".lisp");
  std::string state;
  for (int i = 0; i < 300; ++i) state += "(p " + std::to_string(i) + ") ";
  std::ofstream(file) << "(defdomain d ((:operator (!a) (" << precondition << ") () ())))\n"
                      << "(defproblem p d (" << state << ") ((!a)))\n";
  std::string flag = limit;
  const std::string value = flag.substr(flag.find(' ') + 1);
  flag = flag.substr(0, flag.find(' '));
  const Result r = run_tool("shop", {file.string(), flag, value}, " 2>&1 >/dev/null", "timeout 60 ");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Limits, ShopLimits,
    testing::Values(
        std::make_tuple("looping_helper", "(eval (do () (nil)))", "--time-limit 1", "time limit of 1 s reached"),
        std::make_tuple("exponential_recursion",
                        "(eval (labels ((fib (n) (if (< n 2) n (+ (fib (- n 1)) (fib (- n 2)))))) (fib 90)))",
                        "--time-limit 1", "time limit of 1 s reached"),
        std::make_tuple("long_join", "(p ?a) (p ?b) (p ?c) (p ?d) (q ?a ?b ?c ?d)", "--time-limit 1",
                        "time limit of 1 s reached"),
        std::make_tuple("consing_helper", "(eval (let ((l nil)) (loop (push 1 l))))", "--memory-limit 200",
                        "memory limit of 200 MB reached")),
    [](const auto& param_info) { return std::string(std::get<0>(param_info.param)); });

}  // namespace
