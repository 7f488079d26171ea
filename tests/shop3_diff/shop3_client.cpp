#include "tests/shop3_diff/shop3_client.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace sc::test {
namespace {

std::string after(const std::string& line, size_t prefix) { return line.size() > prefix ? line.substr(prefix) : ""; }

// "@step (!OP A B) 1.0": the operator is everything up to the last space.
PlanStep read_step(const std::string& text) {
  const size_t space = text.rfind(' ');
  if (space == std::string::npos) return {text, ""};
  return {text.substr(0, space), text.substr(space + 1)};
}

}  // namespace

std::optional<Shop3Setup> find_shop3(std::string& why) {
  const char* dir = std::getenv("SHOP3_DIR");
  if (dir == nullptr || *dir == '\0') {
    why = "SHOP3_DIR is not set (a SHOP3 source tree holding shop3/shop3.asd)";
    return std::nullopt;
  }
  if (!std::filesystem::exists(std::filesystem::path(dir) / "shop3" / "shop3.asd")) {
    why = std::string("SHOP3_DIR=") + dir + " has no shop3/shop3.asd";
    return std::nullopt;
  }
  const RunOutput found = run_command("command -v sbcl");
  if (found.exit_code != 0 || found.out.empty()) {
    why = "sbcl is not on PATH";
    return std::nullopt;
  }
  Shop3Setup setup;
  setup.sbcl = found.out.substr(0, found.out.find('\n'));
  setup.driver = std::string(SHOPCHIMP_SOURCE_DIR) + "/bench/shop3/shop3-driver.lisp";
  return setup;
}

Shop3Run parse_shop3_output(const std::string& out) {
  Shop3Run run;
  run.raw = out;
  std::istringstream in(out);
  std::string line;
  auto current = [&run]() -> Shop3Report& {
    if (run.reports.empty()) run.reports.emplace_back();
    return run.reports.back();
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '@') continue;
    const size_t space = line.find(' ');
    const std::string key = line.substr(1, space == std::string::npos ? std::string::npos : space - 1);
    const std::string value = space == std::string::npos ? "" : after(line, space + 1);
    if (key == "sbcl") run.sbcl_version = value;
    else if (key == "problem") {
      run.reports.emplace_back();
      run.reports.back().problem = value;
    }
    else if (key == "status") current().status = value;
    else if (key == "step") current().steps.push_back(read_step(value));
    else if (key == "cost") current().cost = value;
    else if (key == "cpu-ms") current().cpu_ms = std::stod(value);
    else if (key == "first-cpu-ms") current().first_cpu_ms = std::stod(value);
    else if (key == "reps") current().reps = std::stoi(value);
    else if (key == "error") {
      if (run.reports.empty()) run.error = value;
      else current().error = value;
    }
  }
  return run;
}

Shop3Run run_shop3(const Shop3Setup& setup, const Shop3Request& request) {
  std::ostringstream cmd;
  cmd << "timeout " << request.timeout_seconds << " " << shell_quote(setup.sbcl)
      << " --dynamic-space-size 6144 --control-stack-size 256 --script " << shell_quote(setup.driver) << " --budget "
      << request.budget_seconds;
  if (!request.include_dir.empty()) cmd << " --include-dir " << shell_quote(request.include_dir);
  if (request.problem_timeout_seconds > 0) cmd << " --problem-timeout " << request.problem_timeout_seconds;
  for (const auto& p : request.problems) cmd << " --problem " << shell_quote(p);
  for (const auto& f : request.files) cmd << " " << shell_quote(f);
  const RunOutput r = run_command(cmd.str());
  Shop3Run run = parse_shop3_output(r.out);
  run.exit_code = r.exit_code;
  if (r.exit_code == 124) run.error = "timeout after " + std::to_string(request.timeout_seconds) + " s";
  else if (run.error.empty() && r.exit_code != 0) run.error = "sbcl exit " + std::to_string(r.exit_code) + ": " + r.err.substr(0, 300);
  return run;
}

}  // namespace sc::test
