#pragma once
// Running the shopchimp program from tests: a scratch directory per test, files written
// into it, exit code and output captured.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "test_support.hpp"

namespace sc::plan::test {

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shopchimp-plan-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Runs shopchimp with `args`; returns the exit code, fills out_ and err_.
  int run(const std::string& args) {
    std::string out = (dir_ / "stdout").string();
    std::string err = (dir_ / "stderr").string();
    int status = std::system((std::string(SHOPCHIMP_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
    out_ = read_file(out);
    err_ = read_file(err);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::filesystem::path dir_;
  std::string out_;
  std::string err_;
};

}  // namespace sc::plan::test
