// Reproducers of crashes, hangs and accepted bad input found by adversarial use (issue 9),
// each run through the real binary: the exit code and the message are the contract.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using sc::cli_test::Result;
using sc::cli_test::run_shop;
using sc::cli_test::run_tool;
using sc::cli_test::scratch_dir;

const fs::path kRestaurant = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
const fs::path kChimp = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/chimp/restaurant";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

fs::path write(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  return file;
}

// (m n) recurses n levels: one !a step per level, the last level an empty task list (!!INOP).
fs::path recursion_domain(int depth) {
  return write(scratch_dir("shopchimp-reliability") / ("recursion" + std::to_string(depth) + ".lisp"),
               "(defdomain d ((:method (m ?n) ((call > ?n 0)) ((!a ?n) (m (call - ?n 1))))\n"
               "  (:method (m ?n) ((call = ?n 0)) ())\n"
               "  (:operator (!a ?n) () () ())))\n"
               "(defproblem p d () ((m " + std::to_string(depth) + ")))\n");
}

TEST(Reliability, DeepDecompositionTreePrintsInLinearSpace) {
  const fs::path file = recursion_domain(20000);
  const Result r = run_tool("shop", {file.string(), "--tree"}, " 2>&1", "timeout 120 ");
  ASSERT_EQ(r.code, 0) << r.err.substr(0, 2000);
  // (m k) sits at depth 20001 - k: indentation stops at 40 levels, deeper lines name their level.
  EXPECT_TRUE(contains(r.err, "\n; " + std::string(80, ' ') + "@20001 (M 0)")) << r.err.substr(r.err.size() - 500);
  EXPECT_TRUE(contains(r.err, "\n; " + std::string(80, ' ') + "(M 19961)")) << r.err.substr(0, 2000);
  // 40001 tree lines of at most ~130 bytes and 20000 plan lines; indenting every level
  // would need over 400 MB.
  EXPECT_LT(r.err.size(), size_t{8} << 20);
}

TEST(Reliability, IpcFormatWritesPlansWithEmptyTaskListsAndGeneratedMethodNames) {
  const fs::path file = recursion_domain(2);
  const Result r = run_tool("shop", {file.string(), "--format", "ipc"}, " 2>&1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(contains(r.err, "INOP")) << r.err;
  EXPECT_FALSE(contains(r.err, "#:")) << r.err;
  // Two steps, three compound tasks (m 2), (m 1), (m 0); the last has no children.
  EXPECT_TRUE(contains(r.err, "==>\n0 A 2\n1 A 1\nroot 2\n2 M 2 -> METH-M")) << r.err;
  EXPECT_TRUE(contains(r.err, "4 M 0 -> METH-M")) << r.err;
}

TEST(Reliability, JsonForSeveralPlansIsOneDocument) {
  const fs::path file = write(scratch_dir("shopchimp-reliability") / "two_plans.lisp",
                              "(defdomain d ((:method (m) ((p ?x)) ((!a ?x))) (:operator (!a ?x) () () ())))\n"
                              "(defproblem p d ((p 1) (p 2)) ((m)))\n");
  const Result all = run_tool("shop", {file.string(), "--which", "all", "--format", "json"}, " 2>/dev/null");
  ASSERT_EQ(all.code, 0) << all.err;
  EXPECT_EQ(all.err.rfind("[\n{", 0), 0u) << all.err;
  EXPECT_TRUE(contains(all.err, "},\n{")) << all.err;
  EXPECT_EQ(all.err.substr(all.err.size() - 4), "}\n]\n") << all.err;
  const Result first = run_tool("shop", {file.string(), "--format", "json"}, " 2>/dev/null");
  ASSERT_EQ(first.code, 0) << first.err;
  EXPECT_EQ(first.err.rfind("{", 0), 0u) << first.err;
}

// A failed write to standard output is exit code 2 with a message, for every subcommand.
class StdoutFailure : public testing::TestWithParam<const char*> {};

TEST_P(StdoutFailure, IsBadOutputNotSuccess) {
  const std::string redirect = GetParam();
  const std::string shop_problem = (kRestaurant / "serve-coffee-1.lisp").string();
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {"shop", {(kRestaurant / "restaurant.lisp").string(), (kRestaurant / "world.lisp").string(), shop_problem}},
      {"shop",
       {(kRestaurant / "restaurant.lisp").string(), (kRestaurant / "world.lisp").string(), shop_problem, "--format", "json"}},
      {"chimp", {(kChimp / "restaurant.ddl").string(), (kChimp / "serve_coffee.pdl").string()}},
      {"--version", {}},
  };
  for (const auto& [sub, args] : runs) {
    const Result r = run_tool(sub, args, " 2>&1" + redirect);
    EXPECT_EQ(r.code, 2) << sub << redirect << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "cannot write")) << sub << redirect << ": " << r.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Redirects, StdoutFailure, testing::Values(" >/dev/full", " >&-"),
                         [](const auto& param_info) { return std::string(param_info.index == 0 ? "DevFull" : "Closed"); });

TEST(Reliability, LimitValuesMustBeFiniteAndNonNegative) {
  const std::string file = recursion_domain(2).string();
  for (const auto& [flag, value] : std::vector<std::pair<std::string, std::string>>{
           {"--time-limit", "nan"}, {"--time-limit", "-1"}, {"--time-limit", "inf"}, {"--node-limit", "-1"},
           {"--memory-limit", "-1"}}) {
    const Result r = run_shop({file, flag, value});
    EXPECT_EQ(r.code, 2) << flag << " " << value << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "expected a finite number >= 0 but found '" + value + "'")) << r.err;
  }
  const Result chimp = run_tool("chimp", {(kChimp / "restaurant.ddl").string(), (kChimp / "serve_coffee.pdl").string(),
                                          "--time-limit", "nan"},
                                " 2>&1 >/dev/null");
  EXPECT_EQ(chimp.code, 2) << chimp.err;
}

TEST(Reliability, TranslateRejectsAnEmptyOutputPath) {
  const Result r = run_tool("translate", {recursion_domain(2).string(), "-o", ""}, " 2>&1 >/dev/null");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "expected a file path")) << r.err;
}

TEST(Reliability, DirectoriesAndMissingFilesNameTheArgument) {
  const std::string dir = scratch_dir("shopchimp-reliability").string() + "/";
  const std::string file = recursion_domain(2).string();
  const Result shop = run_shop({dir});
  EXPECT_EQ(shop.code, 2) << shop.err;
  EXPECT_TRUE(contains(shop.err, "files: File is actually a directory")) << shop.err;
  const Result missing = run_tool("chimp", {"nosuch.ddl", (kChimp / "serve_coffee.pdl").string()}, " 2>&1 >/dev/null");
  EXPECT_EQ(missing.code, 2) << missing.err;
  EXPECT_TRUE(contains(missing.err, "DOMAIN: File does not exist: nosuch.ddl")) << missing.err;
  const Result table = run_tool("chimp", {(kChimp / "restaurant.ddl").string(), (kChimp / "serve_coffee.pdl").string(),
                                          "--move-durations", dir},
                                " 2>&1 >/dev/null");
  EXPECT_EQ(table.code, 2) << table.err;
  EXPECT_TRUE(contains(table.err, "--move-durations: File is actually a directory")) << table.err;
  // Commands reading through the shared file reader say so too.
  const Result validate = run_tool("validate", {file, file, dir}, " 2>&1 >/dev/null");
  EXPECT_EQ(validate.code, 2) << validate.err;
  EXPECT_TRUE(contains(validate.err, dir + ": is a directory, expected a file")) << validate.err;
  const Result parallelize = run_tool("parallelize", {dir, "--model", (kRestaurant / "restaurant.model").string()},
                                      " 2>&1 >/dev/null");
  EXPECT_EQ(parallelize.code, 2) << parallelize.err;
  EXPECT_TRUE(contains(parallelize.err, "is a directory")) << parallelize.err;
}

TEST(Reliability, EndlessInputFileStopsAtTheSizeGuard) {
  const Result r = run_tool("shop", {"/dev/zero"}, " 2>&1 >/dev/null", "timeout 60 ");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "/dev/zero: larger than 64 MiB")) << r.err;
}

// Top-level forms and #. run under the limits too; the stop comes within 50 ms of the limit.
TEST(Reliability, LoadingObeysTheTimeLimit) {
  const auto dir = scratch_dir("shopchimp-reliability");
  for (const char* text : {"(loop)\n", "(defparameter *x* #.(loop))\n"}) {
    const fs::path file = write(dir / "loops.lisp", text);
    const auto start = std::chrono::steady_clock::now();
    const Result r = run_tool("shop", {file.string(), "--time-limit", "0.5"}, " 2>&1 >/dev/null", "timeout 60 ");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.code, 3) << text << r.err;
    EXPECT_TRUE(contains(r.err, "time limit of 0.5 s reached")) << r.err;
    EXPECT_LT(seconds, 0.5 + 0.5) << text;  // generous for a loaded machine; measured ~0.51 s
  }
}

// validate loads the domain, its helpers and the problem under its own limits.
TEST(Reliability, ValidateLoadsUnderTheTimeLimit) {
  const auto dir = scratch_dir("shopchimp-reliability");
  const std::string domain = recursion_domain(2).string();
  const fs::path plan = write(dir / "validate.plan", "(!a 2)\n(!a 1)\n");
  for (const char* text : {"(loop)\n", "(defparameter *x* #.(loop))\n"}) {
    const fs::path helper = write(dir / "validate_loops.lisp", text);
    const auto start = std::chrono::steady_clock::now();
    const Result r = run_tool("validate", {domain, domain, plan.string(), "--load", helper.string(), "--time-limit", "1"},
                              " 2>&1 >/dev/null", "timeout 60 ");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.code, 3) << text << r.err;
    EXPECT_TRUE(contains(r.err, "time limit of 1 s reached")) << r.err;
    EXPECT_LT(seconds, 1 + 0.5) << text;
  }
  const Result valid = run_tool("validate", {domain, domain, plan.string(), "--time-limit", "1"}, " 2>&1");
  EXPECT_EQ(valid.code, 0) << valid.err;
}

TEST(Reliability, CircularListInAPreconditionIsAnError) {
  const fs::path file = write(scratch_dir("shopchimp-reliability") / "circular.lisp",
                              "(defdomain d ((:operator (!a) ((eval (let ((x (list 1))) (setf (cdr x) x) (length x)))) () ())))\n"
                              "(defproblem p d () ((!a)))\n");
  const Result r = run_tool("shop", {file.string(), "--time-limit", "1"}, " 2>&1 >/dev/null", "timeout 60 ");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "LENGTH: the list is circular")) << r.err;
}

TEST(Reliability, DeepDataInAStateAtomIsAnError) {
  const fs::path file = write(scratch_dir("shopchimp-reliability") / "deep_atom.lisp",
                              "(defun deep (n) (let ((x nil)) (dotimes (i n) (setq x (list x))) x))\n"
                              "(defdomain d ((:operator (!a ?x) () () ((holds ?x)))\n"
                              "  (:method (m) ((assign ?x (deep 1000000))) ((!a ?x)))))\n"
                              "(defproblem p d () ((m)))\n");
  const Result r = run_tool("shop", {file.string()}, " 2>&1 >/dev/null", "timeout 60 ");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "data nested too deeply for the stack")) << r.err;
}

// Durations are summed along the plan: one beyond the supported range is an error, not an
// overflow into a negative makespan.
TEST(Reliability, HugeDurationsAreRejected) {
  const auto dir = scratch_dir("shopchimp-reliability");
  const fs::path plan = write(dir / "two.plan", "(!a)\n(!a)\n");
  const fs::path model = write(dir / "huge.model", "unit ms\nresource r\noperator !a\n  duration 9223372036854775807\n  uses r\n");
  const Result r = run_tool("parallelize", {plan.string(), "--model", model.string()}, " 2>&1 >/dev/null");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, model.string() + ":4:12: error: a duration '9223372036854775807' is too large")) << r.err;
}

// *load-truename* is absolute: an include named relative to it is found from any directory.
TEST(Reliability, IncludesDoNotDependOnTheWorkingDirectory) {
  const fs::path shop3 = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/shop3";
  if (!fs::exists(shop3 / "openstacks-adl/p01.lisp")) GTEST_SKIP() << "oracle data absent";
  const Result r = run_tool("shop", {"openstacks-adl/domain.lisp", "openstacks-adl/p01.lisp"}, " 2>&1 >/dev/null",
                            "cd '" + shop3.string() + "' && ");
  EXPECT_EQ(r.code, 0) << r.err;
}

}  // namespace
