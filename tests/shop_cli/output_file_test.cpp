// Output files (-o, --gantt, --tree, translate's pair, campaign files) are written under a
// temporary name and renamed: a failed write leaves the old file and no temporary, exits
// with code 2 and names the file (support/output_file.hpp).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_run.hpp"

namespace {

namespace fs = std::filesystem;
using sc::cli_test::Result;
using sc::cli_test::run_tool;

const fs::path kRestaurant = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
const fs::path kChimp = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/chimp/restaurant";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory per test, so that "no file but the expected ones" can be checked.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "shopchimp-output-files" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::vector<std::string> kGenerate = {"race", "--seed", "1", "--goals", "3"};

std::vector<std::string> generate_to(const std::string& path) {
  auto args = kGenerate;
  args.insert(args.end(), {"-o", path});
  return args;
}

TEST(OutputFile, WriteFailingHalfwayKeepsTheOldFile) {
  const fs::path dir = fresh_dir("halfway");
  const fs::path out = dir / "p.pdl";
  std::ofstream(out) << "the old problem\n";
  // The problem is ~3 KB; the file size limit stops the write after the first KiB (the
  // write fails with EFBIG once SIGXFSZ is ignored).
  const Result r = run_tool("generate", generate_to(out.string()), " 2>&1", "trap '' XFSZ; ulimit -f 1; ");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "error: " + out.string() + ": cannot write: File too large")) << r.err;
  EXPECT_EQ(read(out), "the old problem\n");
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"p.pdl"});  // no temporary left behind
}

TEST(OutputFile, SuccessReplacesTheFileKeepingItsModeAndSymbolicLinks) {
  const fs::path dir = fresh_dir("replace");
  const Result expected = run_tool("generate", kGenerate, " 2>/dev/null");
  ASSERT_EQ(expected.code, 0);
  ASSERT_GT(expected.err.size(), 1000u);
  const fs::path out = dir / "p.pdl";
  std::ofstream(out) << "old";
  ::chmod(out.c_str(), 0640);
  fs::create_symlink("p.pdl", dir / "link.pdl");
  const Result r = run_tool("generate", generate_to((dir / "link.pdl").string()), " 2>&1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read(out), expected.err);
  EXPECT_TRUE(fs::is_symlink(dir / "link.pdl"));
  struct stat st {};
  ASSERT_EQ(::stat(out.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"link.pdl", "p.pdl"}));
}

TEST(OutputFile, DevicesAreWrittenInPlace) {
  const Result null = run_tool("generate", generate_to("/dev/null"), " 2>&1");
  EXPECT_EQ(null.code, 0) << null.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const Result full = run_tool("generate", generate_to("/dev/full"), " 2>&1");
  EXPECT_EQ(full.code, 2) << full.err;
  EXPECT_TRUE(contains(full.err, "error: /dev/full: cannot write: No space left on device")) << full.err;
}

// OUT.ddl and OUT.pdl appear together or not at all.
TEST(OutputFile, TranslationWritesBothFilesOrNeither) {
  const fs::path dir = fresh_dir("translate");
  fs::create_directory(dir / "t.pdl");  // cannot be replaced by a file
  const std::vector<std::string> args = {(kRestaurant / "restaurant.lisp").string(),
                                         (kRestaurant / "serve-coffee-1.lisp").string(), "--quiet", "-o",
                                         (dir / "t").string()};
  const Result r = run_tool("translate", args, " 2>&1");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "error: " + (dir / "t.pdl").string() + ": cannot write: Is a directory")) << r.err;
  EXPECT_EQ(names_in(dir), std::vector<std::string>{"t.pdl"});
  fs::remove(dir / "t.pdl");
  const Result ok = run_tool("translate", args, " 2>&1");
  ASSERT_EQ(ok.code, 0) << ok.err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"t.ddl", "t.pdl"}));
  EXPECT_TRUE(contains(read(dir / "t.ddl"), "(HybridHTNDomain RESTAURANT)")) << read(dir / "t.ddl").substr(0, 200);
}

// Every subcommand's output files go through the same writer.
TEST(OutputFile, GanttAndTreeFilesOfChimpAndParallelizeAndCompare) {
  const fs::path dir = fresh_dir("subcommands");
  const std::string ddl = (kChimp / "restaurant.ddl").string();
  const std::string pdl = (kChimp / "serve_coffee.pdl").string();
  const std::string plan = (kRestaurant / "expected/serve-coffee-1.plan").string();
  const std::string model = (kRestaurant / "restaurant.model").string();
  const std::string lisp = (kRestaurant / "restaurant.lisp").string();
  const std::string world = (kRestaurant / "world.lisp").string();
  const std::string problem = (kRestaurant / "serve-coffee-1.lisp").string();
  const std::string bad = (dir / "missing" / "x").string();
  struct Run {
    std::string sub;
    std::vector<std::string> args;
  };
  const std::vector<Run> runs = {
      {"chimp", {ddl, pdl, "--gantt", bad}},
      {"chimp", {ddl, pdl, "--tree", bad}},
      {"parallelize", {plan, "--model", model, "--gantt", bad}},
      {"compare", {lisp, world, problem, "--model", model, "--time-limit", "0.3",
                   "--gantt", bad}},
  };
  for (const auto& run : runs) {
    const Result r = run_tool(run.sub, run.args, " 2>&1 >/dev/null", "timeout 120 ");
    EXPECT_EQ(r.code, 2) << run.sub << ": " << r.err;
    EXPECT_TRUE(contains(r.err, bad + ": cannot write: No such file or directory")) << run.sub << ": " << r.err;
  }
}

}  // namespace
