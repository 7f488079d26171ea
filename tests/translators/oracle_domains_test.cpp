// One problem of every domain file in ../shared/oracle/shop3/results.tsv (its first one that
// SHOP3 solved): the translation ends in a CHIMP domain or a clear refusal, never a crash;
// and when it calls itself exact, any plan CHIMP finds is a decomposition that replays in
// the SHOP engine. Each domain prints one line of docs/translation.md's table. Skipped when
// the oracle data is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "tests/shop_oracle/oracle_rows.hpp"
#include "tests/translators/translation_harness.hpp"

namespace {

const std::string kOracle = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3";
// Enough for the small problems; the table in docs/translation.md says which hit it.
constexpr double kChimpSeconds = 3;

// The first SHOP3-solved row of each domain file, in results.tsv order.
std::vector<sc::test::OracleRow> first_rows() {
  if (!std::filesystem::exists(kOracle + "/results.tsv")) return {};
  std::vector<sc::test::OracleRow> rows;
  std::map<std::string, bool> seen;
  for (const auto& row : sc::test::read_oracle_rows(kOracle + "/results.tsv"))
    if (row.status == "ok" && !seen[row.domain_file]) {
      seen[row.domain_file] = true;
      rows.push_back(row);
    }
  return rows;
}

std::vector<std::string> domain_names() {
  std::vector<std::string> names;
  for (const auto& row : first_rows()) names.push_back(row.domain_file);
  if (names.empty()) names.push_back("absent");
  return names;
}

// "negations 3/0, Lisp calls 0/2": approximated / dropped findings per construct kind.
std::string blocking(const sc::translators::TranslationReport& report) {
  std::map<std::string, std::pair<int, int>> counts;
  for (const auto& f : report.findings()) {
    if (f.outcome == sc::translators::Outcome::Exact) continue;
    auto& c = counts[sc::translators::TranslationReport::construct_name(f.construct)];
    (f.outcome == sc::translators::Outcome::Approximated ? c.first : c.second)++;
  }
  std::string out;
  for (const auto& [name, c] : counts) out += fmt::format("{}{} {}/{}", out.empty() ? "" : ", ", name, c.first, c.second);
  return out;
}

class OracleDomainTranslation : public ::testing::TestWithParam<std::string> {};

TEST_P(OracleDomainTranslation, TranslatesOrRefusesAndExactPlansAreDecompositions) {
  if (GetParam() == "absent") GTEST_SKIP() << "no oracle data at " << kOracle;
  sc::test::OracleRow row;
  for (const auto& r : first_rows())
    if (r.domain_file == GetParam()) row = r;
  std::string missing;
  const auto files = sc::test::row_files(row, kOracle, &missing);
  if (files.empty()) GTEST_SKIP() << "helper file not available here: " << missing;
  sc::testing::Translated t;
  try {
    sc::testing::translate_files(t, files, row.problem);
  } catch (const std::exception& e) {
    // A refusal must say why, in a message that names what it could not read.
    EXPECT_FALSE(std::string(e.what()).empty());
    fmt::print("| {} | {} | refused: {} |\n", row.domain_file, row.problem, e.what());
    return;
  }
  const bool exact = t.result.report.exact();
  std::optional<sc::plan::Plan> plan;
  std::string search = "no plan";
  try {
    plan = sc::testing::chimp_plan(t, kChimpSeconds, true);
  } catch (const std::exception& e) {  // a limit: the search ends with its message
    search = e.what();
  }
  std::string replay;
  try {
    if (plan) replay = sc::testing::shop_replay_orders(t, *plan, 0, 1);  // the earliest-start order
  } catch (const std::exception& e) {  // e.g. an argument CHIMP left unbound, read back as a name
    replay = fmt::format("replay stopped: {}", e.what());
  }
  fmt::print("| {} | {} | {} | {} | {} | {} | {} |\n", row.domain_file, row.problem, row.plan_length,
             exact ? "exact" : "approximated", blocking(t.result.report),
             plan ? fmt::format("plan, {} steps", plan->actions.size()) : search,
             plan ? (replay.empty() ? "replays" : "**does not replay**: " + replay) : "");
  if (exact && plan) {
    EXPECT_EQ(replay, "") << "an exact translation gave a plan SHOP2 rejects";
  }
}

std::string param_name(const ::testing::TestParamInfo<std::string>& info) {
  return sc::test::test_param_name(info.param);
}

INSTANTIATE_TEST_SUITE_P(Shop3, OracleDomainTranslation, ::testing::ValuesIn(domain_names()), param_name);

}  // namespace
