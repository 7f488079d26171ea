#pragma once
// Running the shopchimp binary from the CLI tests: exit code and captured output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace sc::cli_test {

struct Result {
  int code = -1;    // exit code, or 128 + signal
  std::string err;  // what the redirection sent to the pipe
};

// `redirect` says what reaches the pipe (e.g. " 2>&1 >/dev/null"); `wrapper` goes before the
// program (e.g. "timeout 60 ", so that a hang fails the test).
inline Result run_tool(const std::string& sub, const std::vector<std::string>& args, const std::string& redirect,
                       const std::string& wrapper = "") {
  std::string cmd = wrapper + "'" + SHOPCHIMP_BINARY + "' " + sub;
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += redirect;
  Result r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.err.append(buf.data(), n);
  int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline Result run_shop(const std::vector<std::string>& args) { return run_tool("shop", args, " 2>&1 >/dev/null"); }

// A scratch directory for the tests' own input files.
inline std::filesystem::path scratch_dir(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sc::cli_test
