#pragma once
// Runs the real SHOP3 (Lisp) through bench/shop3/shop3-driver.lisp and reads its report. Used
// by the same-run benchmark (bench/shop3) and the differential test (tests/shop3_diff). SHOP3
// is optional: find_shop3() says why it cannot be used when SBCL or $SHOP3_DIR is missing.
#include <optional>
#include <string>
#include <vector>

#include "tests/shop_oracle/oracle_rows.hpp"

namespace sc::test {

struct Shop3Setup {
  std::string sbcl;    // the sbcl executable found on PATH
  std::string driver;  // bench/shop3/shop3-driver.lisp
};

// SHOP3 is usable when $SHOP3_DIR holds shop3/shop3.asd and sbcl is on PATH; otherwise
// nullopt and `why` says what is missing.
std::optional<Shop3Setup> find_shop3(std::string& why);

// One problem's report.
struct Shop3Report {
  std::string problem;
  std::string status;  // ok | noplan | error | timeout
  std::vector<PlanStep> steps;
  std::string cost;
  double cpu_ms = 0;        // reported CPU time of find-plans (median of repeats)
  double first_cpu_ms = 0;  // the first call
  int reps = 0;
  std::string error;
};

struct Shop3Run {
  int exit_code = -1;
  std::string sbcl_version;
  std::string error;  // load failure (whole run)
  std::vector<Shop3Report> reports;  // in the order of the problems asked for
  std::string raw;                   // all output, for diagnostics
};

struct Shop3Request {
  std::vector<std::string> files;     // loaded in order
  std::vector<std::string> problems;  // planned in order
  double budget_seconds = 1.0;        // repeat budget per problem (0 = first call only)
  std::string include_dir;            // for read-time file references (openstacks)
  int timeout_seconds = 600;          // whole SBCL process
  int problem_timeout_seconds = 0;    // per problem, wall clock (status "timeout"); 0 = none
};

Shop3Run run_shop3(const Shop3Setup& setup, const Shop3Request& request);

// Parses the driver's @-lines (exposed for tests).
Shop3Run parse_shop3_output(const std::string& out);

}  // namespace sc::test
