// `shopchimp translate --model`: the CHIMP domain's Duration and ResourceUsage come from the
// execution model (expected lines read off examples/race/pr2.model and restaurant.model by
// hand), the approximated travel lookup is named at its model line, and `--resources` is gone.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_test.hpp"

namespace sc::evaluation {
namespace {

namespace fs = std::filesystem;
using plan::test::read_file;

class TranslateModelCli : public plan::test::CliTest {
 protected:
  // The schema of `op` in a .ddl: from its (Head line to the closing ")" line.
  static std::string schema(const std::string& ddl, const std::string& op) {
    size_t at = ddl.find("(Head " + op + "(");
    if (at == std::string::npos) return "";
    return ddl.substr(at, ddl.find("\n)\n", at) - at);
  }
};

TEST_F(TranslateModelCli, RaceDurationsAndResourcesFromPr2Model) {
  const fs::path race = fs::path(plan::test::shared_dir()) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << "no " << race;
  const std::string out = (dir_ / "race").string();
  ASSERT_EQ(run("translate " + (race / "shop2_domain.lisp").string() + " " +
                (race / "race_problems_expanded.lisp").string() + " --problem race-serve-coffee-1 --model " +
                SHOPCHIMP_SOURCE_DIR + "/examples/race/pr2.model --quiet -o " + out),
            0)
      << err_;
  const std::string ddl = read_file(out + ".ddl");
  for (const char* r : {"(Resource base 1)", "(Resource torso 1)", "(Resource leftArm1 1)", "(Resource head 1)"})
    EXPECT_NE(ddl.find(r), std::string::npos) << r;
  // !pick_up_object: at least 7000 ms (the writer pins the maximum of schemas with exclusion
  // usages to the minimum), the base always, an arm only when argument 2 names it.
  std::string pick = schema(ddl, "!PICK_UP_OBJECT");
  EXPECT_NE(pick.find("(Constraint Duration[7000,"), std::string::npos) << pick;
  EXPECT_NE(pick.find("(ResourceUsage (Usage base 1))"), std::string::npos) << pick;
  EXPECT_NE(pick.find("(ResourceUsage (Usage leftArm1 1) (Param 2 LEFTARM1))"), std::string::npos) << pick;
  EXPECT_NE(pick.find("(ResourceUsage (Usage rightArm1 1) (Param 2 RIGHTARM1))"), std::string::npos) << pick;
  // !move_base: the travel table's rows run from 2000 to 8000 ms, all unbounded above.
  std::string move = schema(ddl, "!MOVE_BASE");
  EXPECT_NE(move.find("(Constraint Duration[2000,INF](task))"), std::string::npos) << move;
  EXPECT_NE(err_.find("pr2.model:34:3: duration lookup travel of !MOVE_BASE becomes the bounds of all its rows, "
                      "Duration[2000,INF] ms"),
            std::string::npos)
      << err_;
}

TEST_F(TranslateModelCli, RestaurantSecondsBecomeMsAndTheOldOptionIsGone) {
  const std::string shop = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
  const std::string files = shop + "/restaurant.lisp " + shop + "/world.lisp " + shop + "/serve-coffee-1.lisp";
  const std::string out = (dir_ / "restaurant").string();
  ASSERT_EQ(run("translate " + files + " --model " + shop + "/restaurant.model --quiet -o " + out), 0) << err_;
  // restaurant.model: `!move_torso ?posture` duration 10 (s), uses torso.
  std::string torso = schema(read_file(out + ".ddl"), "!MOVE_TORSO");
  EXPECT_NE(torso.find("(Constraint Duration[10000,10000](task))"), std::string::npos) << torso;
  EXPECT_NE(torso.find("(ResourceUsage (Usage torso 1))"), std::string::npos) << torso;
  EXPECT_NE(run("translate " + files + " --resources " + shop + "/restaurant.model -o " + out), 0);
  // A malformed model is bad input at its file:line:col.
  std::string bad = write("bad.model", "unit s 1000\nresource base 0\n");
  EXPECT_EQ(run("translate " + files + " --model " + bad + " -o " + out), 2);
  EXPECT_NE(err_.find("bad.model:2:"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::evaluation
