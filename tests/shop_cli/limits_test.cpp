// Limits measured from outside: the wall time and the peak resident set of the real binary
// on searches that never end by themselves (issue 9's reproducers).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Measured {
  int code = -1;
  double seconds = 0;
  long peak_kib = 0;  // the child's own maximal resident set (wait4)
  std::string err;
};

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// One folder per test process: ctest runs this file's tests as parallel processes, and a
// shared stderr file let one test read another's messages.
fs::path scratch() {
  const fs::path dir = fs::temp_directory_path() / ("shopchimp-limits-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

Measured run_measured(const std::vector<std::string>& args) {
  const fs::path err_file = scratch() / "stderr.txt";
  std::vector<std::string> words{SHOPCHIMP_BINARY};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    if (err < 0 || null < 0 || ::dup2(err, 2) < 0 || ::dup2(null, 1) < 0) ::_exit(126);
    ::alarm(120);  // a hang fails the test instead of holding the suite
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  Measured m;
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return m;
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  m.peak_kib = usage.ru_maxrss;
  m.err = read(err_file);
  return m;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// TransTerrA with one head argument removed: the search never ends and keeps growing.
class LoopingChimp : public testing::Test {
 protected:
  void SetUp() override {
    const fs::path inputs = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/chimp/inputs";
    problem_ = (inputs / "problems/transterra_problems_v1/scenario1.pdl").string();
    const fs::path domain = inputs / "domains/transterra_v1.ddl";
    if (!fs::exists(domain) || !fs::exists(problem_)) GTEST_SKIP() << "oracle data absent";
    std::string text = read(domain);
    const std::string head = "(Head rendezvous_exchange_samples(?robot1 ?robot2))";
    const size_t at = text.find(head);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, head.size(), "(Head rendezvous_exchange_samples( ?robot2))");
    domain_ = (scratch() / "transterra_one_argument_less.ddl").string();
    std::ofstream(domain_) << text;
  }
  Measured chimp(const std::vector<std::string>& limit) {
    std::vector<std::string> args{"chimp", domain_, problem_};
    args.insert(args.end(), limit.begin(), limit.end());
    return run_measured(args);
  }
  std::string domain_;
  std::string problem_;
};

// The limit counts from the start of the search; the process start and the loading before
// it are measured by a run that stops at its first node.
TEST_F(LoopingChimp, TimeLimitHolds) {
  const Measured start = chimp({"--node-limit", "1"});
  ASSERT_EQ(start.code, 3) << start.err;
  const Measured r = chimp({"--time-limit", "1"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: time limit of 1 s reached")) << r.err;
  EXPECT_GE(r.seconds, 1.0);
  EXPECT_LT(r.seconds - start.seconds, 1.0 + 0.15) << "start " << start.seconds << " s";
}

TEST_F(LoopingChimp, MemoryLimitHolds) {
  const Measured r = chimp({"--memory-limit", "60"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: memory limit of 60 MB reached")) << r.err;
#if !defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer the process's resident size also holds shadow memory and the
  // quarantine of freed blocks (95 MB seen at this stop), which the planner does not own.
  EXPECT_LE(r.peak_kib, 60 * 1024 * 11 / 10);
#endif
}

}  // namespace
