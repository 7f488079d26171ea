// The post-pass on the bundled restaurant domain (`compare`: tests/evaluation/). The expected
// numbers are the hand-derived ones of domains/shop2/restaurant/README.md (serve-coffee-1:
// 18 steps, 165 s serially, 138 s after the post-pass with resources.tsv).
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

class CompareCli : public test::CliTest {
 protected:
  const std::string shop_dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
};

TEST_F(CompareCli, PostpassOfTheExpectedServeCoffeePlan) {
  ASSERT_EQ(run("parallelize " + shop_dir + "/expected/serve-coffee-1.plan --resources " + shop_dir +
                "/resources.tsv"),
            0)
      << err_;
  EXPECT_NE(out_.find("actions: 18\nserial makespan: 165\nparallel makespan: 138\n"), std::string::npos) << out_;
  // Listing 6.3's parallelism: torso beside tuck_arms, the two arms beside each other.
  EXPECT_NE(out_.find("      30     40  (!MOVE_TORSO TORSOUPPOSTURE)  TORSO\n"
                      "      30     36  (!TUCK_ARMS ARMUNTUCKEDPOSTURE ARMUNTUCKEDPOSTURE)  LEFTARM1,RIGHTARM1\n"
                      "      36     40  (!MOVE_ARM_TO_SIDE LEFTARM1)  LEFTARM1\n"
                      "      36     40  (!MOVE_ARM_TO_SIDE RIGHTARM1)  RIGHTARM1\n"),
            std::string::npos)
      << out_;
}

}  // namespace
}  // namespace sc::plan
