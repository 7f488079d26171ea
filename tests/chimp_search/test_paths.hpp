#pragma once
// Paths of the oracle data and the bundled inputs, and a helper for writing variants.
#include <filesystem>
#include <string>
#include <vector>

#include "chimp/search/planner.hpp"

namespace sc::test {

inline const std::string kShared = SHOPCHIMP_SHARED_DIR;
inline const std::string kOracle = kShared + "/oracle/chimp";
inline const std::string kInputs = kOracle + "/inputs";
inline const std::string kListings = kShared + "/spec/thesis-listings";
inline const std::string kRestaurant = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant";

inline bool have_shared() { return std::filesystem::exists(kOracle + "/results.tsv"); }

std::string read_text(const std::string& path);
// Writes `text` to a fresh file in the test's temporary folder and returns its path.
std::string write_temp(const std::string& name, const std::string& text);
// `text` with the first occurrence of `from` replaced by `to` (fails the test if absent).
std::string replace_once(std::string text, const std::string& from, const std::string& to);
// The thesis's RACE configuration (unification, move-duration table; guess-ordering as
// given), with a 60 s limit.
chimp::search::PlannerOptions race_thesis_options(bool guess_ordering);

// A few oracle problems in their recorded configurations (coffee, get-object, DWR), for
// checking that a search technique leaves their plans unchanged; 60 s limit.
struct OracleSample {
  std::string domain;   // path
  std::string problem;  // path
  std::string name;
  chimp::search::PlannerOptions options;
};
std::vector<OracleSample> oracle_samples();

// One planning run: whether a plan was found, its actions with their flexible windows
// ("(!op args) [[est, lst], [eet, let]]", plan order) and the search's counters.
struct Outcome {
  bool found = false;
  std::vector<std::string> actions;
  chimp::search::SearchStats stats;
};
Outcome solve(const std::string& ddl, const std::string& pdl, chimp::search::PlannerOptions options);

}  // namespace sc::test
