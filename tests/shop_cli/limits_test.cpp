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

// `command` with the limit flags after it.
Measured run_with(std::vector<std::string> command, const std::vector<std::string>& limit) {
  command.insert(command.end(), limit.begin(), limit.end());
  return run_measured(command);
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
  Measured chimp(const std::vector<std::string>& limit) { return run_with({"chimp", domain_, problem_}, limit); }
  std::string domain_;
  std::string problem_;
};

// A search stopped by `--time-limit seconds` (run `r`): exit 3, the message, and a stop at most
// `slack` seconds late. The limit counts from the start of the search; the process start and
// the loading before it are measured by `start`, a run that stops at its first node.
void expect_time_stop(const Measured& start, const Measured& r, int seconds, double slack) {
  ASSERT_EQ(start.code, 3) << start.err;
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: time limit of " + std::to_string(seconds) + " s reached")) << r.err;
  EXPECT_GE(r.seconds, seconds);
  EXPECT_LE(r.seconds - start.seconds, seconds + slack) << "start " << start.seconds << " s";
}

TEST_F(LoopingChimp, TimeLimitHolds) {
  expect_time_stop(chimp({"--node-limit", "1"}), chimp({"--time-limit", "1"}), 1, 0.15);
}

// A search stopped by `--memory-limit mb`: exit 3, the message, a peak within 10 %.
void expect_memory_stop(const Measured& r, long mb) {
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: memory limit of " + std::to_string(mb) + " MB reached")) << r.err;
#if !defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer the process's resident size also holds shadow memory and the
  // quarantine of freed blocks (95 MB seen at CHIMP's 60 MB stop), which the planner does
  // not own.
  EXPECT_LE(r.peak_kib, mb * 1024 * 11 / 10);
#endif
}

TEST_F(LoopingChimp, MemoryLimitHolds) { expect_memory_stop(chimp({"--memory-limit", "60"}), 60); }

// Satellite p01 of the IPC set in its SHOP conversion: do-switching, do-calibration and
// do-prepare call each other without end, so the depth-first search only goes deeper. Its
// memory must grow with the depth, not with the depth's square (a path-copied task network
// held 411 MB after 10000 nodes and 1.6 GB after 20000).
class DeepSatellite : public testing::Test {
 protected:
  void SetUp() override {
    const fs::path dir = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/ipc/Satellite-GTOHP/shop";
    domain_ = (dir / "p01-domain.lisp").string();
    problem_ = (dir / "p01-problem.lisp").string();
    if (!fs::exists(domain_) || !fs::exists(problem_)) GTEST_SKIP() << "oracle data absent";
  }
  Measured shop(const std::vector<std::string>& limit) { return run_with({"shop", domain_, problem_}, limit); }
  std::string domain_;
  std::string problem_;
};

TEST_F(DeepSatellite, MemoryGrowsLinearlyWithTheDepth) {
#if defined(__SANITIZE_ADDRESS__)
  // Under ASan the resident size holds shadow memory and the quarantine, so the ratio says
  // nothing.
  GTEST_SKIP() << "resident-size ratio is measured without AddressSanitizer";
#endif
  const Measured start = shop({"--node-limit", "1"});
  const Measured shallow = shop({"--node-limit", "10000"});
  const Measured deep = shop({"--node-limit", "40000"});
  ASSERT_EQ(start.code, 3) << start.err;
  ASSERT_EQ(shallow.code, 3) << shallow.err;
  ASSERT_EQ(deep.code, 3) << deep.err;
  EXPECT_TRUE(contains(deep.err, "node limit of 40000 reached")) << deep.err;
  const long grown_shallow = shallow.peak_kib - start.peak_kib;
  const long grown_deep = deep.peak_kib - start.peak_kib;
  // Four times the depth: four times the memory (a square would be sixteen), with slack
  // for a vector's doubling and the resident set's page granularity.
  EXPECT_LE(grown_deep, 6 * grown_shallow + 4096) << "start " << start.peak_kib << " KiB";
}

// It stopped at 337 MB when asked for 200 (each of the last nodes before the check copied
// a long path).
TEST_F(DeepSatellite, MemoryLimitHolds) { expect_memory_stop(shop({"--memory-limit", "50"}), 50); }

// A left-recursive method: (m ?x) reduces to (m ?x) followed by (!a), so the depth-first
// search only descends. Every reduction is a search node, but finding the task to replace
// walks down the tree from the root (SHOP3's first equal task), so a node costs time in
// proportion to the depth: before the walk polled the limits, a 2 s time limit stopped
// 0.21-0.26 s late, after the last of the guard's 1024-node clock intervals, and the
// LimitReached exception then unwound through every level (another 0.1 s at 5 s).
class LeftRecursion : public testing::Test {
 protected:
  void SetUp() override {
    file_ = (scratch() / "left-recursion.lisp").string();
    std::ofstream(file_) << "(defdomain left ((:operator (!a) () () ()) (:method (m ?x) () ((m ?x) (!a)))))\n"
                            "(defproblem p left () ((m 1)))\n";
  }
  Measured shop(const std::vector<std::string>& limit) { return run_with({"shop", file_}, limit); }
  std::string file_;
};

TEST_F(LeftRecursion, NodeLimitHolds) {
  const Measured r = shop({"--node-limit", "5000"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: node limit of 5000 reached")) << r.err;
}

// Within max(5 %, 50 ms) of the time asked.
TEST_F(LeftRecursion, TimeLimitHolds) {
  expect_time_stop(shop({"--node-limit", "1"}), shop({"--time-limit", "2"}), 2, 0.1);
}

TEST_F(LeftRecursion, MemoryLimitHolds) { expect_memory_stop(shop({"--memory-limit", "25"}), 25); }

// A right-recursive method, (m) reduces to (!a) then (m): the search descends one level a
// node, and 60000 levels outgrow the main stack into the search's fresh stacks (about 3 KiB a
// level under ASan, 180 MB). The node-limit exception is thrown at the bottom. Under ASan,
// a throw more than 64 MiB below a thread's stack top leaves the unwound frames poisoned
// (sanitizers issue 189): ASan warns "False positive error reports may follow" and may then
// report a stack-buffer-overflow, exit 1. That was HddlTechniques' "no plan" under ASan.
// The fresh stacks of a sanitized build are 48 MiB each, chained, so no report is possible.
TEST(DeepRightRecursion, ALimitReachedFarDownTheStackStopsCleanly) {
  const std::string file = (scratch() / "right-recursion.lisp").string();
  std::ofstream(file) << "(defdomain right ((:operator (!a) () () ()) (:method (m) () ((!a) (m)))))\n"
                         "(defproblem p right () ((m)))\n";
  const Measured r = run_measured({"shop", file, "--node-limit", "60000"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(contains(r.err, "search stopped: node limit of 60000 reached")) << r.err;
  EXPECT_FALSE(contains(r.err, "AddressSanitizer")) << r.err;
  EXPECT_FALSE(contains(r.err, "False positive error reports may follow")) << r.err;
}

}  // namespace

// A generated domain whose translation takes seconds (3000 methods, each an if-then-else
// whose else-branch negates a join over 2400 static pairs: 8.6 s here, 1.2 ms a pair list
// per method): the limits hold while translating as they do in a search, and nothing is
// written. With 300 pairs the whole translation took 2 s here, so on a machine twice as fast
// it ended before a 1 s limit; the margin is now eight-fold.
class LargeTranslation : public testing::Test {
 protected:
  void SetUp() override {
    file_ = (scratch() / "large-translation.lisp").string();
    std::ofstream out(file_);
    out << "(defdomain big ((:operator (!ask) () () ((asked)))\n";
    for (int k = 0; k < 3000; ++k)
      out << "(:operator (!use" << k << " ?x ?y) ((linked" << k << " ?x ?y)) ((linked" << k
          << " ?x ?y)) ((used ?x ?y)))\n(:method (work" << k << " ?x) linked ((pair ?x ?y) (linked" << k
          << " ?x ?y)) ((!use" << k << " ?x ?y)) otherwise () ((!ask)))\n";
    out << "))\n(defproblem p big (";
    for (int x = 1; x <= 60; ++x)
      for (int y = 1; y <= 40; ++y) out << "(pair x" << x << " y" << y << ") ";
    out << ") ((work0 x1)))\n";
  }
  Measured translate(const std::vector<std::string>& limit) {
    fs::remove(output_ + ".ddl");
    return run_with({"translate", file_, "--quiet", "-o", output_}, limit);
  }
  std::string file_;
  std::string output_ = (scratch() / "large-translation").string();
};

TEST_F(LargeTranslation, TimeLimitHolds) {
  const Measured start = translate({"--time-limit", "0.001"});
  const Measured r = translate({"--time-limit", "1"});
  expect_time_stop(start, r, 1, 0.1);
  EXPECT_FALSE(fs::exists(output_ + ".ddl"));
}

TEST_F(LargeTranslation, MemoryLimitHolds) {
  const Measured r = translate({"--memory-limit", "60"});
  expect_memory_stop(r, 60);
  EXPECT_FALSE(fs::exists(output_ + ".ddl"));
}
