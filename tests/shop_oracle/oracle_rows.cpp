#include "tests/shop_oracle/oracle_rows.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sc::test {
namespace {

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) out.push_back(cell);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string lowercase(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<OracleRow> read_oracle_rows(const std::string& tsv_path) {
  std::ifstream in(tsv_path);
  if (!in) throw std::runtime_error("cannot read " + tsv_path);
  std::string line;
  std::getline(in, line);
  const auto header = split_tabs(line);
  auto column = [&](const std::string& name) {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("results.tsv has no column " + name);
  };
  const size_t suite = column("suite"), dom = column("domain_file"), prob = column("problem_file"),
               status = column("status"), len = column("plan_length"), cost = column("plan_cost"),
               found = column("plans_found"), name = column("problem"), plan = column("plan_file"), note = column("note");
  std::vector<OracleRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    auto c = split_tabs(line);
    c.resize(header.size());
    rows.push_back({c[suite], c[dom], c[prob], c[status], c[len], c[cost], c[found], c[name], c[plan], c[note]});
  }
  return rows;
}

std::vector<PlanStep> read_oracle_plan(const std::string& path) {
  std::vector<PlanStep> steps;
  std::istringstream in(read_all(path));
  std::string line;
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line[0] == ';') continue;
    size_t close = line.rfind(')');
    if (close == std::string::npos) throw std::runtime_error("bad plan line in " + path + ": " + line);
    steps.push_back({line.substr(0, close + 1), trim(line.substr(close + 1))});
  }
  return steps;
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

RunOutput run_command(const std::string& command) {
  char err_path[] = "/tmp/shopchimp-oracle-XXXXXX";
  int fd = mkstemp(err_path);
  if (fd < 0) throw std::runtime_error("mkstemp failed");
  close(fd);
  RunOutput r;
  std::string full = command + " 2>" + shell_quote(err_path);
  FILE* pipe = popen(full.c_str(), "r");
  if (pipe == nullptr) throw std::runtime_error("popen failed");
  std::array<char, 65536> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  r.err = read_all(err_path);
  std::remove(err_path);
  return r;
}

ShopText parse_shop_text(const std::string& out) {
  ShopText t;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("; plan ", 0) == 0) {
      t.plans.emplace_back();
      size_t c = line.find(", cost ");
      t.costs.push_back(c == std::string::npos ? "" : trim(line.substr(c + 7)));
    } else if (line.rfind("; stats ", 0) == 0) {
      size_t p = line.find(": plans ");
      if (p != std::string::npos) t.plans_reported = std::stoul(line.substr(p + 8));
    } else if (!line.empty() && line[0] == '(' && !t.plans.empty()) {
      t.plans.back().push_back(trim(line));
    }
  }
  return t;
}

std::string fetched_dir() {
  const char* env = std::getenv("SHOPCHIMP_FETCHED_DIR");
  return env != nullptr ? env : "/work/fetched";
}

std::vector<std::string> oracle_suites(const std::string& tsv_path) {
  if (!std::filesystem::exists(tsv_path)) return {"absent"};
  std::vector<std::string> names;
  for (const auto& row : read_oracle_rows(tsv_path))
    if (std::find(names.begin(), names.end(), row.suite) == names.end()) names.push_back(row.suite);
  return names;
}

std::string test_param_name(const std::string& suite) {
  std::string n;
  for (char c : suite) n += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

std::vector<std::string> row_files(const OracleRow& row, const std::string& oracle_dir, std::string* missing) {
  std::vector<std::string> names;
  for (size_t start = 0;;) {
    const size_t plus = row.domain_file.find(" + ", start);
    names.push_back(row.domain_file.substr(start, plus == std::string::npos ? std::string::npos : plus - start));
    if (plus == std::string::npos) break;
    start = plus + 3;
  }
  const std::filesystem::path domain = std::filesystem::path(oracle_dir) / names.front();
  std::vector<std::string> files{domain.string()};
  for (auto it = names.begin() + 1; it != names.end(); ++it) {
    const std::filesystem::path beside = domain.parent_path() / *it, fetched = std::filesystem::path(fetched_dir()) / "rovers" / *it;
    if (std::filesystem::exists(beside)) {
      files.push_back(beside.string());
    } else if (std::filesystem::exists(fetched)) {
      files.push_back(fetched.string());
    } else {
      if (missing != nullptr) *missing = *it;
      return {};
    }
  }
  files.push_back(oracle_dir + "/" + row.problem_file);
  return files;
}

}  // namespace sc::test
