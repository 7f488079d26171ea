#pragma once
// The rows of the oracle's results.tsv (Java CHIMP runs), read as data.
#include <optional>
#include <string>
#include <vector>

namespace sc::bench {

struct OracleRow {
  std::string domain;   // relative to oracle/chimp/inputs
  std::string problem;  // relative to oracle/chimp/inputs
  std::string config;   // cli, test, evaldwr
  std::string status;   // plan, no_plan, timeout, error, aborted
  std::optional<long> ops;
  std::optional<long> makespan;
  std::optional<double> median_ms;
};

// Empty if the file is missing.
std::vector<OracleRow> read_oracle_rows(const std::string& results_tsv);

}  // namespace sc::bench
