#pragma once
// Paths of the oracle data and the bundled inputs, and a helper for writing variants.
#include <filesystem>
#include <functional>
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
  std::vector<std::string> check_problems;  // of the independent plan check (--check); empty: passes
};
Outcome solve(const std::string& ddl, const std::string& pdl, chimp::search::PlannerOptions options);

// Plans a problem twice, with a search technique on and off (`set(options, on)` switches it),
// to compare what it changes. Both runs backtrack chronologically unless `backjump`, and
// restart never unless `set` turns restarts on, so that
// the technique alone differs (backjumping's jumps follow the explanations, which a pruning
// technique changes). Every plan found must pass the independent plan check.
struct OnOff {
  Outcome on;
  Outcome off;
};
OnOff solve_on_off(const std::string& ddl, const std::string& pdl, chimp::search::PlannerOptions options,
                   const std::function<void(chimp::search::PlannerOptions&, bool)>& set, bool backjump = false);
// Operators of the token domains (forward check, fixed tasks first): !use(?k) consumes a
// token(?k), !make(?k) makes one; 10 ms each.
inline constexpr const char* kUseAndMakeOperators = R"((:operator
 (Head !use(?k))
 (Pre p0 token(?k))
 (Del p0)
 (Constraint Duration[10,10](task)))
(:operator
 (Head !make(?k))
 (Add e0 token(?k))
 (Constraint Duration[10,10](task)))
)";
// Methods of the keys domains: look(?k) reads a mark of ?k; wait() lasts 50 ms during a key.
inline constexpr const char* kLookAndWaitMethods = R"((:method
 (Head look(?k))
 (Pre p0 mark(?k ?x)))
(:method
 (Head wait())
 (Pre p0 key(?k))
 (Constraint Duration[50,50](task))
 (Constraint During(task,p0)))
)";
// The keys problem of the memo and backjumping tests: symbols k1 k2 long, `marks` marks
// mark(k1 xi) and mark(k2 xi), `keys` keys key(si) lasting 10 ms each, then `tasks` (Task lines).
std::string keys_problem(int keys, int marks, const std::string& tasks);
// A generated RACE problem (generate race --seed --goals) written to a temporary file; its path.
std::string race_problem_file(uint64_t seed, int goals);

}  // namespace sc::test
