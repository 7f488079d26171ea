#include "tests/verify/race_cases.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

#include "plan/linearize.hpp"
#include "tests/verify/verify_cli.hpp"

namespace sc::test {

const std::string kRace = std::string(SHOPCHIMP_SHARED_DIR) + "/oracle/shop3/race";

RaceCase race_case(int goals, int seed) {
  const std::string model = std::string(SHOPCHIMP_SOURCE_DIR) + "/examples/race/pr2.model";
  RaceCase c;
  c.dir = test_dir();
  const std::string name = "race-g" + std::to_string(goals) + "-s" + std::to_string(seed);
  EXPECT_EQ(run_shopchimp("generate", {"race", "--seed", std::to_string(seed), "--goals", std::to_string(goals),
                                       "--out-dir", c.dir.string()})
                .code,
            0);
  c.problem = (c.dir / (name + ".lisp")).string();
  const std::string out = (c.dir / "tr").string();
  EXPECT_EQ(run_shopchimp("translate", {kRace + "/shop2_domain.lisp", c.problem, "--model", model, "--quiet", "-o", out}).code, 0);
  // The plan on stdout, the loader's warnings on stderr (dropped).
  const std::string cmd = std::string("timeout 120 '") + SHOPCHIMP_BINARY + "' chimp '" + out + ".ddl' '" + out +
                          ".pdl' --htn-unification --guess-ordering --move-durations '" + SHOPCHIMP_SHARED_DIR +
                          "/oracle/chimp/move_duration_lookup.tsv' --format json > '" + out + ".json' 2>/dev/null";
  EXPECT_EQ(std::system(cmd.c_str()), 0);
  c.plan = out + ".json";
  return c;
}

std::vector<int> real_steps(const plan::Plan& p) {
  std::vector<int> out;
  for (int i : plan::earliest_start_order(p))
    if (p.actions[static_cast<size_t>(i)].name.rfind("!!", 0) != 0) out.push_back(i);
  return out;
}

}  // namespace sc::test
