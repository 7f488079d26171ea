// The limit and format options are registered once (cli/common_options.hpp) for every
// planning subcommand: the same names, checks and help words everywhere, and each one
// reaches its search.
#include <gtest/gtest.h>

#include "cli_test.hpp"

namespace sc::evaluation {
namespace {

class CommonOptionsCli : public plan::test::CliTest {
 protected:
  const std::string shop = std::string(SHOPCHIMP_SOURCE_DIR) + "/domains/shop2/restaurant";
};

TEST_F(CommonOptionsCli, EveryPlanningSubcommandHasTheSameLimitOptions) {
  for (const char* command : {"shop", "chimp", "validate", "compare", "parallelize"}) {
    ASSERT_EQ(run(std::string(command) + " --help"), 0) << command;
    for (const char* option : {"--time-limit", "--node-limit", "--memory-limit"})
      EXPECT_NE(out_.find(option), std::string::npos) << command << " lacks " << option << "\n" << out_;
    EXPECT_NE(out_.find("(0 = half the machine's memory)"), std::string::npos) << command << "\n" << out_;
    // A negative limit is a usage error (exit 2) for every one of them, not "no limit".
    EXPECT_EQ(run(std::string(command) + " --node-limit -1"), 2) << command << "\n" << err_;
    EXPECT_NE(err_.find("expected a finite number >= 0 but found '-1'"), std::string::npos) << command << "\n" << err_;
  }
}

TEST_F(CommonOptionsCli, EveryFormatOptionRefusesAnUnknownFormat) {
  for (const char* command : {"shop", "chimp", "compare", "parallelize"}) {
    ASSERT_EQ(run(std::string(command) + " --help"), 0) << command;
    EXPECT_NE(out_.find("text | "), std::string::npos) << command << "\n" << out_;
    EXPECT_EQ(run(std::string(command) + " --format yaml"), 2) << command << "\n" << err_;
    EXPECT_NE(err_.find("yaml"), std::string::npos) << command << "\n" << err_;
  }
}

// compare had no --node-limit before: with one node SHOP2 stops at once, and the post-passes
// that build on its plan have none.
TEST_F(CommonOptionsCli, CompareNodeLimitStopsTheShopPipeline) {
  ASSERT_EQ(run("compare " + shop + "/restaurant.lisp " + shop + "/world.lisp " + shop +
                "/serve-coffee-1.lisp --model " + shop + "/restaurant.model --problem serve-coffee-1 --node-limit 1 "
                "--time-limit 1 --format markdown"),
            1)
      << err_;
  EXPECT_NE(out_.find("| shop | - | - |"), std::string::npos) << out_;
  EXPECT_NE(out_.find("limit: node limit of 1"), std::string::npos) << out_;
  EXPECT_NE(out_.find("no-plan: no SHOP2 plan to post-pass"), std::string::npos) << out_;
}

}  // namespace
}  // namespace sc::evaluation
