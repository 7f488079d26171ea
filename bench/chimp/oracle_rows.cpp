#include "bench/chimp/oracle_rows.hpp"

#include <fstream>
#include <map>
#include <sstream>

namespace sc::bench {
namespace {

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, '\t')) out.push_back(field);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

std::optional<long> as_long(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return std::stol(s);
}

}  // namespace

std::vector<OracleRow> read_oracle_rows(const std::string& results_tsv) {
  std::ifstream in(results_tsv);
  std::vector<OracleRow> rows;
  std::string line;
  if (!std::getline(in, line)) return rows;
  std::vector<std::string> header = split_tabs(line);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  while (std::getline(in, line)) {
    std::vector<std::string> f = split_tabs(line);
    f.resize(header.size());
    OracleRow row;
    row.domain = f[column["domain"]];
    row.problem = f[column["problem"]];
    row.config = f[column["config"]];
    row.status = f[column["status"]];
    row.ops = as_long(f[column["ops"]]);
    row.makespan = as_long(f[column["makespan"]]);
    if (!f[column["median_ms"]].empty()) row.median_ms = std::stod(f[column["median_ms"]]);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace sc::bench
