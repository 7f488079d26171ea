#pragma once
// The rows of ../shared/oracle/shop3/results.tsv and how to run one of them with shopchimp:
// domain_file "A + b + c" is domain A plus helper files b and c beside it (or, for the SHOP3
// Rovers helpers that ../shared does not ship, in $SHOPCHIMP_FETCHED_DIR/rovers), then
// problem_file, then --problem from the problem column.
#include <optional>
#include <string>
#include <vector>

namespace sc::test {

struct OracleRow {
  std::string suite, domain_file, problem_file, status, plan_length, plan_cost, plans_found, problem, plan_file, note;
};

std::vector<OracleRow> read_oracle_rows(const std::string& tsv_path);
// The suites of results.tsv in first-row order, or {"absent"} when the file is not there
// (the parameter of a test that then skips).
std::vector<std::string> oracle_suites(const std::string& tsv_path);
// A suite name as a GoogleTest parameter name (letters and digits, others '_').
std::string test_param_name(const std::string& suite);

// $SHOPCHIMP_FETCHED_DIR (default /work/fetched): published files that ../shared does not
// ship (the Rovers helpers in rovers/, openstacks' PDDL domain in openstacks-adl/).
std::string fetched_dir();
// A row's files in load order under `oracle_dir` (the results.tsv folder): the domain, its
// helpers (beside it, else in fetched_dir()/rovers), the problem. Empty when a helper is not
// available here; then `missing` names it.
std::vector<std::string> row_files(const OracleRow& row, const std::string& oracle_dir, std::string* missing = nullptr);

// One step of a .plan file: the action as printed and its cost.
struct PlanStep {
  std::string action;
  std::string cost;
};
std::vector<PlanStep> read_oracle_plan(const std::string& path);

struct RunOutput {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs a command line through /bin/sh, capturing stdout and stderr.
RunOutput run_command(const std::string& command);
std::string shell_quote(const std::string& s);

// What shopchimp printed in its default text format for one problem.
struct ShopText {
  std::vector<std::vector<std::string>> plans;  // actions of each plan
  std::vector<std::string> costs;               // total cost of each plan
  std::optional<size_t> plans_reported;         // from the --stats line
};
ShopText parse_shop_text(const std::string& out);

std::string lowercase(std::string s);

}  // namespace sc::test
