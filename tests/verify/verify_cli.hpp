#pragma once
// Running `shopchimp validate` (and the planner that writes the plans it checks) on small
// files the tests write into a scratch folder.
#include <filesystem>
#include <string>
#include <vector>

namespace sc::test {

struct ToolRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

// `shopchimp SUB ARGS...` under `timeout 120`, so that a hang fails instead of blocking.
ToolRun run_shopchimp(const std::string& sub, const std::vector<std::string>& args);

// A fresh folder under the system's temporary directory, named after the running test.
std::filesystem::path test_dir();
// Writes `text` to dir/name and returns the path.
std::string write_file(const std::filesystem::path& dir, const std::string& name, const std::string& text);

}  // namespace sc::test
