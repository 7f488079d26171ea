// On the IPC 2020 total-order problems of ../shared/oracle/ipc (skipped when absent): the
// first problem of each of the 17 domains that shopchimp solves (all but Freecell) is
// planned and its IPC plan, written in the HDDL vocabulary, is accepted by our own
// decomposition check, and by pandaPIparser's verifier (the IPC's) when the environment
// variable PANDAPIPARSER names its executable (built from source outside the repository,
// docs/hddl.md; skipped otherwise).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

int run(const std::string& args, const fs::path& out) {
  const int status = std::system((std::string(SHOPCHIMP_BINARY) + " " + args + " >" + out.string() + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class IpcFirstProblems : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(IpcFirstProblems, PlanIsAcceptedByOurVerifier) {
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc" / GetParam().first / "hddl";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const fs::path out = fs::temp_directory_path() / ("shopchimp-hddl-ipc-" + std::to_string(::getpid()) + ".plan");
  const std::string files = (dir / "domain.hddl").string() + " " + (dir / GetParam().second).string();
  ASSERT_EQ(run("shop " + files + " --format ipc --time-limit 20 --memory-limit 1024", out), 0);
  const fs::path verdict = out.string() + ".verdict";
  EXPECT_EQ(run("validate " + files + " " + out.string() + " --time-limit 60", verdict), 0);
  std::ifstream in(verdict);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str().rfind("valid: a decomposition", 0), 0u) << s.str();
  fs::remove(out);
  fs::remove(verdict);
}

TEST_P(IpcFirstProblems, PlanIsAcceptedByPandaPiParser) {
  const char* verifier = std::getenv("PANDAPIPARSER");
  if (verifier == nullptr || !fs::exists(verifier)) GTEST_SKIP() << "PANDAPIPARSER does not name pandaPIparser";
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc" / GetParam().first / "hddl";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const fs::path out = fs::temp_directory_path() / ("shopchimp-hddl-panda-" + std::to_string(::getpid()) + ".plan");
  const std::string files = (dir / "domain.hddl").string() + " " + (dir / GetParam().second).string();
  ASSERT_EQ(run("shop " + files + " --format ipc --time-limit 20 --memory-limit 1024", out), 0);
  // Strict mode (no -l): the plan uses the HDDL files' own names and spelling.
  const fs::path verdict = out.string() + ".verdict";
  const std::string command = std::string(verifier) + " -v " + files + " " + out.string() + " >" + verdict.string() + " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(verdict);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << s.str();
  const size_t verdict_at = s.str().find("Plan verification result: ");  // then "true", coloured
  ASSERT_NE(verdict_at, std::string::npos) << s.str();
  EXPECT_NE(s.str().find("true", verdict_at), std::string::npos) << s.str();
  fs::remove(out);
  fs::remove(verdict);
}

// Runs `shopchimp ARGS` with its standard output in `out` and returns the peak resident size
// of that process, in MB, as the kernel accounts it (wait4's ru_maxrss): the search, the
// plan's conversion and its writing all count, not only what --memory-limit polls. -1 when
// the process did not exit with 0.
long peak_resident_mb(const std::vector<std::string>& args, const fs::path& out) {
  std::vector<std::string> argv{SHOPCHIMP_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> ptrs;
  for (auto& a : argv) ptrs.push_back(a.data());
  ptrs.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (std::freopen(out.c_str(), "w", stdout) == nullptr || std::freopen("/dev/null", "w", stderr) == nullptr) ::_exit(127);
    ::execv(ptrs[0], ptrs.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return usage.ru_maxrss / 1024;
}

// The number of actions of an IPC plan file (the lines between "==>" and "root").
size_t ipc_actions(const fs::path& plan) {
  std::ifstream in(plan);
  size_t actions = 0;
  bool in_plan = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("==>", 0) == 0) in_plan = true;
    else if (line.rfind("root", 0) == 0) in_plan = false;
    else if (in_plan && !line.empty()) ++actions;
  }
  return actions;
}

// The deep Towers plans: a first plan found at depth d holds d levels of the recursive search
// (C++ frames and the search's arrays) and is then converted and written. Towers pfile_15:
// 32 767 actions, 131 103 nested expansions, peak 235 MB before the frames and checkpoints
// were made smaller, about 135 MB now (its peak is the plan's conversion after the search).
// Towers pfile_18: 262 143 actions, 1 048 613 expansions, peak 1 004 MiB (just under the
// benchmark's 1 GB limit) before the first plan was built after the recursion's return, a
// forced primitive stayed in its node's frame and an applied operator's bindings were
// dropped; about 680 MiB now.
// Plans Towers PROBLEM under the memory limit given and expects its whole process to peak
// below `bound_mb` with a plan of `actions` actions.
void expect_towers_plan_within(const std::string& problem, const std::string& memory_limit, long bound_mb, size_t actions) {
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc/Towers/hddl";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const fs::path out = fs::temp_directory_path() / ("shopchimp-ipc-" + problem + "-" + std::to_string(::getpid()) + ".plan");
  const long peak = peak_resident_mb({"shop", (dir / "domain.hddl").string(), (dir / (problem + ".hddl")).string(), "--format",
                                      "ipc", "--time-limit", "300", "--memory-limit", memory_limit},
                                     out);
  ASSERT_GT(peak, 0) << "the planner failed";
  EXPECT_LT(peak, bound_mb);
  EXPECT_EQ(ipc_actions(out), actions);
  fs::remove(out);
}

// The resident size under AddressSanitizer holds its shadow memory and quarantine too, which
// the planner does not own (the 200 MB limit was reached within 1.4 s): bounds of the
// optimised build only.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

TEST(IpcDeepPlan, TowersPfile15PlansWithinTwoHundredMegabytes) {
  if (kSanitized) GTEST_SKIP() << "a memory bound of the optimised build";
  expect_towers_plan_within("pfile_15", "200", 200, 32767);
}

TEST(IpcDeepPlan, TowersPfile18PlansWithinEightHundredMegabytes) {
  if (kSanitized) GTEST_SKIP() << "a memory bound of the optimised build";
  expect_towers_plan_within("pfile_18", "4096", 800, 262143);
}

INSTANTIATE_TEST_SUITE_P(Oracle, IpcFirstProblems,
                         ::testing::Values(std::pair{"Transport", "pfile01.hddl"}, std::pair{"Rover-GTOHP", "p01.hddl"},
                                           std::pair{"Barman-BDI", "pfile01.hddl"}, std::pair{"Towers", "pfile_01.hddl"},
                                           std::pair{"Minecraft-Regular", "p-003-003-003-003.hddl"},
                                           std::pair{"Depots", "p01.hddl"}, std::pair{"Blocksworld-GTOHP", "p01.hddl"},
                                           std::pair{"Blocksworld-HPDDL", "pfile_005.hddl"}, std::pair{"Childsnack", "p01.hddl"},
                                           std::pair{"Elevator-Learned-ECAI-16", "s01-0.hddl"},
                                           std::pair{"Factories-simple", "pfile01.hddl"}, std::pair{"Hiking", "p01.hddl"},
                                           std::pair{"Logistics-Learned-ECAI-16", "probLOGISTICS-04-0.hddl"},
                                           std::pair{"Robot", "pfile_01_001.hddl"}, std::pair{"Satellite-GTOHP", "p01.hddl"},
                                           std::pair{"Snake", "pb01.snake.hddl"}, std::pair{"Woodworking", "00--p01-variant.hddl"}),
                         [](const auto& param_info) {
                           std::string name = std::string(param_info.param.first) + "_" + param_info.param.second;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace

// CHIMP on the translation of an IPC problem (shopchimp translate reads HDDL): the plan passes
// our decomposition check against the HDDL files. Depots p26's 643-step plan had been rejected
// while the verifier bound variables passed on to subtasks only there (deferred binding).
class IpcChimpPlans : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(IpcChimpPlans, TranslatedPlanIsADecompositionOfTheHddlProblem) {
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc" / GetParam().first / "hddl";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const fs::path base = fs::temp_directory_path() / ("shopchimp-ipc-chimp-" + std::to_string(::getpid()));
  const std::string files = (dir / "domain.hddl").string() + " " + (dir / GetParam().second).string();
  ASSERT_EQ(run("translate " + files + " -o " + base.string() + " --strict --quiet", base.string() + ".log"), 0);
  const fs::path plan = base.string() + ".json";
  ASSERT_EQ(run("chimp " + base.string() + ".ddl " + base.string() + ".pdl --check --format json --time-limit 300", plan), 0);
  const fs::path verdict = base.string() + ".verdict";
  EXPECT_EQ(run("validate " + files + " " + plan.string() + " --time-limit 120", verdict), 0);
  std::ifstream in(verdict);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str().rfind("valid: a decomposition", 0), 0u) << s.str();
  for (const char* ext : {".ddl", ".pdl", ".json", ".log", ".verdict"}) fs::remove(base.string() + ext);
}

INSTANTIATE_TEST_SUITE_P(Oracle, IpcChimpPlans,
                         ::testing::Values(std::pair{"Depots", "p26.hddl"}, std::pair{"Transport", "pfile01.hddl"},
                                           std::pair{"Childsnack", "p01.hddl"}));

// bench/ipc/ipc_bench.sh on a one-problem oracle folder made here: HyperTensioN runs in the
// same run when HYPERTENSION names a checkout (here a stand-in Hype.rb that prints a fixed
// IPC plan for `run` and writes a C++ program printing it for `cpp`, so only the bench's
// handling is tested, not HyperTensioN), and is skipped without it.
class IpcBenchScript : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::system("command -v bash timeout >/dev/null 2>&1") != 0) GTEST_SKIP() << "no bash or timeout";
    root_ = fs::temp_directory_path() / ("shopchimp-ipc-bench-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "oracle/Tiny/hddl");
    write(root_ / "oracle/Tiny/hddl/domain.hddl",
          "(define (domain tiny) (:requirements :typing :hierarchy)\n"
          " (:predicates (done ?x)) (:task top :parameters ())\n"
          " (:method m :parameters (?x) :task (top) :ordered-subtasks (and (t1 (step ?x))))\n"
          " (:action step :parameters (?x) :precondition () :effect (done ?x)))\n");
    write(root_ / "oracle/Tiny/hddl/p1.hddl",
          "(define (problem p1) (:domain tiny) (:objects a)\n"
          " (:htn :parameters () :ordered-subtasks (and (t0 (top)))) (:init) (:goal (done a)))\n");
    write(root_ / "oracle/results.tsv", "domain\tproblem\tplanner\tstatus\tplan_length\tmedian_ms\tverified\n");
  }
  void TearDown() override { fs::remove_all(root_); }
  static void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  int bench(const std::string& env) const {
    const std::string command = "cd " + root_.string() + " && env -u HYPERTENSION -u PANDAPIPARSER " + env + " TIME_LIMIT=5 bash " +
                                SHOPCHIMP_SOURCE_DIR + "/bench/ipc/ipc_bench.sh " + SHOPCHIMP_BINARY + " " +
                                (root_ / "oracle").string() + " out >bench.log 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  fs::path root_;
};

TEST_F(IpcBenchScript, WithoutACheckoutOnlyShopchimpRuns) {
  ASSERT_EQ(bench(""), 0) << read(root_ / "bench.log");
  EXPECT_NE(read(root_ / "out/results.tsv").find("Tiny\tp1\tok\t1\t"), std::string::npos) << read(root_ / "bench.log");
  EXPECT_NE(read(root_ / "out/results.tsv").find("\tna\n"), std::string::npos) << read(root_ / "out/results.tsv");
  EXPECT_FALSE(fs::exists(root_ / "out/hyper.tsv"));
  EXPECT_EQ(read(root_ / "out/table.md").find("rb run"), std::string::npos);
  EXPECT_EQ(read(root_ / "out/table.md").find("pandaPIparser"), std::string::npos);
}

// PANDAPIPARSER names the verifier: here a stand-in that checks how it is called (strict
// mode, no colour, domain, problem, then an IPC plan file) and answers "true" when the plan
// has the step it expects, "false" (exit 1) otherwise, as pandaPIparser does.
TEST_F(IpcBenchScript, RecordsPandaPiParserVerdictsWhenAVerifierIsGiven) {
  const fs::path verifier = root_ / "pandaPIparser";
  auto stand_in = [&](const std::string& wanted_step) {
    write(verifier,
          "#!/bin/sh\n"
          "[ \"$1 $2\" = \"-C -v\" ] && [ -f \"$3\" ] && [ -f \"$4\" ] && head -1 \"$5\" | grep -qx '==>' || exit 2\n"
          "if grep -qx '" + wanted_step + "' \"$5\"; then echo 'Plan verification result: true'; exit 0; fi\n"
          "echo 'Plan verification result: false'; exit 1\n");
    fs::permissions(verifier, fs::perms::owner_all);
  };
  stand_in("0 step a");
  ASSERT_EQ(bench("PANDAPIPARSER=" + verifier.string()), 0) << read(root_ / "bench.log");
  EXPECT_NE(read(root_ / "out/results.tsv").find("Tiny\tp1\tok\t1\t"), std::string::npos);
  EXPECT_NE(read(root_ / "out/results.tsv").find("\tyes\n"), std::string::npos) << read(root_ / "out/results.tsv");
  std::string table = read(root_ / "out/table.md");
  EXPECT_NE(table.find("pandaPIparser |"), std::string::npos) << table;
  EXPECT_NE(table.find("| total | 1 | 1/1 | 0/0 | 0/0 | 0/0 | 0/0 | 1 |"), std::string::npos) << table;
  EXPECT_EQ(table.find("did not verify"), std::string::npos) << table;

  stand_in("0 step b");
  ASSERT_EQ(bench("PANDAPIPARSER=" + verifier.string()), 0) << read(root_ / "bench.log");
  EXPECT_NE(read(root_ / "out/results.tsv").find("\tno\n"), std::string::npos) << read(root_ / "out/results.tsv");
  table = read(root_ / "out/table.md");
  EXPECT_NE(table.find("| total | 1 | 1/1 | 0/0 | 0/0 | 0/0 | 0/0 | 0 |"), std::string::npos) << table;
  EXPECT_NE(table.find("plans pandaPIparser did not verify (no: rejected, limit: no verdict in time, error: no verdict):\n"
                       "- Tiny p1: no\n"),
            std::string::npos)
      << table;
}

TEST_F(IpcBenchScript, RunsHyperTensioNInTheSameRunWhenACheckoutIsGiven) {
  if (std::system("command -v ruby >/dev/null 2>&1") != 0) GTEST_SKIP() << "no ruby";
  const bool cxx = std::system("command -v g++ >/dev/null 2>&1") == 0;
  fs::create_directories(root_ / "hyper");
  write(root_ / "hyper/Hype.rb",
        "# stand-in for HyperTensioN's Hype.rb in the bench test\n"
        "plan = ['==>', '0 step a', 'root 1', '1 top -> m 0', '<==']\n"
        "domain, _problem, *rest = ARGV\n"
        "if rest.last == 'cpp'\n"
        "  body = plan.map { |l| \"std::puts(\\\"#{l}\\\");\" }.join\n"
        "  File.write(domain + '.cpp', \"#include <cstdio>\\nint main() { std::puts(\\\"Planning\\\"); #{body} }\\n\")\n"
        "else\n"
        "  puts 'Time: 0.0001s', *plan, 'Total time: 0.002s'\n"
        "end\n");
  ASSERT_EQ(bench("HYPERTENSION=" + (root_ / "hyper").string()), 0) << read(root_ / "bench.log");
  const std::string rows = read(root_ / "out/hyper.tsv");
  EXPECT_NE(rows.find("Tiny\tp1\thyper-rb\tok\t1\t"), std::string::npos) << rows << read(root_ / "bench.log");
  if (cxx) {
    EXPECT_NE(rows.find("Tiny\tp1\thyper-cpp\tok\t1\t"), std::string::npos) << rows;
  }
  const std::string table = read(root_ / "out/table.md");
  EXPECT_NE(table.find("rb run"), std::string::npos) << table;
  EXPECT_NE(table.find("shopchimp/hyper-rb (same run)"), std::string::npos) << table;
}
