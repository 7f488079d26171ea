// What the program's start-up leaves out must not change what it does: a named subcommand
// sets up only its own options (cli/main.cpp), and the program is a static PIE where
// SHOPCHIMP_STATIC_PROGRAM is on (no dynamic loader runs at start).
#include <elf.h>
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/shop_cli/cli_run.hpp"

namespace sc::cli_test {
namespace {

const std::vector<std::string> kSubcommands = {"parallelize", "compare", "chimp", "shop", "validate", "translate", "generate"};

TEST(Startup, EverySubcommandSetsUpItsOwnHelp) {
  const Result all = run_tool("--help", {}, " 2>&1");
  ASSERT_EQ(all.code, 0) << all.err;
  for (const auto& name : kSubcommands) {
    EXPECT_NE(all.err.find("\n  " + name + " "), std::string::npos) << name << " is missing from --help:\n" << all.err;
    const Result one = run_tool(name, {"--help"}, " 2>&1");
    EXPECT_EQ(one.code, 0) << name << ": " << one.err;
    EXPECT_NE(one.err.find(std::string("Usage: ") + SHOPCHIMP_BINARY + " " + name), std::string::npos) << name << ":\n" << one.err;
  }
}

TEST(Startup, AnArgumentThatNamesNoSubcommandGetsTheWholeProgram) {
  // A prefix or another spelling of a subcommand's name is not a subcommand: every
  // subcommand is set up, and CLI11 asks for one as before.
  for (const std::string first : {"sho", "SHOP", "--bogus"}) {
    const Result r = run_tool(first, {"domain.lisp"}, " 2>&1");
    EXPECT_EQ(r.code, 2) << first << ": " << r.err;
    EXPECT_NE(r.err.find("A subcommand is required"), std::string::npos) << first << ": " << r.err;
  }
}

TEST(Startup, ProgramIsAStaticPie) {
#if !SHOPCHIMP_STATIC_PROGRAM_LINKED
  GTEST_SKIP() << "built without SHOPCHIMP_STATIC_PROGRAM (or with the sanitizers)";
#else
  std::ifstream in(SHOPCHIMP_BINARY, std::ios::binary);
  Elf64_Ehdr header{};
  ASSERT_TRUE(in.read(reinterpret_cast<char*>(&header), sizeof header));
  EXPECT_EQ(header.e_type, ET_DYN);  // position-independent
  bool interpreter = false, eh_frame = false;
  for (int i = 0; i < header.e_phnum; ++i) {
    Elf64_Phdr ph{};
    in.seekg(static_cast<std::streamoff>(header.e_phoff + static_cast<uint64_t>(i) * header.e_phentsize));
    ASSERT_TRUE(in.read(reinterpret_cast<char*>(&ph), sizeof ph));
    interpreter |= ph.p_type == PT_INTERP;
    eh_frame |= ph.p_type == PT_GNU_EH_FRAME;
  }
  EXPECT_FALSE(interpreter) << "the program asks for a dynamic loader";
  EXPECT_TRUE(eh_frame) << "without PT_GNU_EH_FRAME the first exception sorts every frame description";
#endif
}

}  // namespace
}  // namespace sc::cli_test
