// On the IPC 2020 total-order problems of ../shared/oracle/ipc (skipped when absent): the
// first problem of six domains that shopchimp solves is planned and its IPC plan, written in
// the HDDL vocabulary, is accepted by our own decomposition check, and by pandaPIparser's
// verifier (the IPC's) when the environment variable PANDAPIPARSER names its executable
// (built from source outside the repository; skipped otherwise).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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

// Towers pfile_15: 32 767 actions under 131 103 nested expansions. Its search used to peak
// at 235 MB resident (136-byte checkpoints and up to 760-byte frames per recursion level, a
// list per tree node); it now plans within a 200 MB memory limit (about 155 MB).
TEST(IpcDeepPlan, TowersPfile15PlansWithinTwoHundredMegabytes) {
#if defined(__SANITIZE_ADDRESS__)
  // The resident size under AddressSanitizer holds its shadow memory and quarantine too,
  // which the planner does not own: the 200 MB limit is reached within 1.4 s.
  GTEST_SKIP() << "a memory bound of the optimised build";
#endif
  const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc/Towers/hddl";
  if (!fs::exists(dir)) GTEST_SKIP() << dir << " is absent";
  const fs::path out = fs::temp_directory_path() / ("shopchimp-ipc-towers15-" + std::to_string(::getpid()) + ".plan");
  const std::string files = (dir / "domain.hddl").string() + " " + (dir / "pfile_15.hddl").string();
  ASSERT_EQ(run("shop " + files + " --format ipc --time-limit 120 --memory-limit 200", out), 0);
  std::ifstream in(out);
  size_t actions = 0;
  bool in_plan = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("==>", 0) == 0) in_plan = true;
    else if (line.rfind("root", 0) == 0) in_plan = false;
    else if (in_plan && !line.empty()) ++actions;
  }
  EXPECT_EQ(actions, 32767u);
  fs::remove(out);
}

INSTANTIATE_TEST_SUITE_P(Oracle, IpcFirstProblems,
                         ::testing::Values(std::pair{"Transport", "pfile01.hddl"}, std::pair{"Rover-GTOHP", "p01.hddl"},
                                           std::pair{"Barman-BDI", "pfile01.hddl"}, std::pair{"Towers", "pfile_01.hddl"},
                                           std::pair{"Minecraft-Regular", "p-003-003-003-003.hddl"},
                                           std::pair{"Depots", "p01.hddl"}),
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
