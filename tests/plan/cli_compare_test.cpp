// The post-pass and `shopchimp compare` on the bundled restaurant domain. The expected
// numbers are the hand-derived ones of domains/shop2/restaurant/README.md (serve-coffee-1:
// 18 steps, 165 s serially, 138 s after the resource post-pass with restaurant.model, which
// carries resources.tsv's numbers).
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

class CompareCli : public test::CliTest {
 protected:
  const std::string shop_dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
  const std::string chimp_dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/chimp/restaurant";
};

TEST_F(CompareCli, PostpassOfTheExpectedServeCoffeePlan) {
  ASSERT_EQ(run("parallelize " + shop_dir + "/expected/serve-coffee-1.plan --model " + shop_dir +
                "/restaurant.model"),
            0)
      << err_;
  EXPECT_NE(out_.find("actions: 18\nserial makespan: 165 s\nparallel makespan: 138 s\n"), std::string::npos) << out_;
  // Listing 6.3's parallelism: torso beside tuck_arms, the two arms beside each other.
  EXPECT_NE(out_.find("      30     40  (!MOVE_TORSO TORSOUPPOSTURE)  torso\n"
                      "      30     36  (!TUCK_ARMS ARMUNTUCKEDPOSTURE ARMUNTUCKEDPOSTURE)  leftArm1,rightArm1\n"
                      "      36     40  (!MOVE_ARM_TO_SIDE LEFTARM1)  leftArm1\n"
                      "      36     40  (!MOVE_ARM_TO_SIDE RIGHTARM1)  rightArm1\n"),
            std::string::npos)
      << out_;
}

TEST_F(CompareCli, ShopSerialPostpassAndChimpSideBySide) {
  std::string svg = (dir_ / "compare.svg").string();
  int code = run("compare --shop-domain " + shop_dir + "/restaurant.lisp --shop-problem " + shop_dir +
                 "/serve-coffee-1.lisp --resources " + shop_dir + "/resources.tsv --shop-ms-per-unit 1000" +
                 " --chimp-domain " + chimp_dir + "/restaurant.ddl --chimp-problem " + chimp_dir +
                 "/serve_coffee.pdl --format markdown --gantt " + svg);
  ASSERT_EQ(code, 0) << out_ << err_;
  EXPECT_NE(out_.find("| shop | 18 | 165000 ms | 5 | 1 | 18.0 |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| shop+postpass | 18 | 138000 ms | 5 | 3 | 18.0 |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("| chimp | "), std::string::npos) << out_;
  std::string picture = test::read_file(svg);
  EXPECT_EQ(test::xml_syntax_error(picture), "");
  EXPECT_EQ(test::count(picture, "<g class=\"plan\">"), 3u);
}

TEST_F(CompareCli, NeedsSomethingToCompare) {
  EXPECT_EQ(run("compare"), 2);
  EXPECT_NE(err_.find("nothing to compare"), std::string::npos) << err_;
  EXPECT_EQ(run("compare --shop-domain " + shop_dir + "/restaurant.lisp --shop-problem " + shop_dir +
                "/serve-coffee-1.lisp"),
            2);
  EXPECT_NE(err_.find("SHOP needs --resources"), std::string::npos) << err_;
}

}  // namespace
}  // namespace sc::plan
