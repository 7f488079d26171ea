// The post-pass on the bundled restaurant domain (`compare`: tests/evaluation/). The expected
// numbers are the hand-derived ones of domains/shop2/restaurant/README.md (serve-coffee-1:
// 18 steps, 165 s serially, 138 s after the resource post-pass with restaurant.model).
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::plan {
namespace {

class CompareCli : public test::CliTest {
 protected:
  const std::string shop_dir = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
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

}  // namespace
}  // namespace sc::plan
