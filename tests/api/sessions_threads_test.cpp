// Two library sessions used on two threads at once: each thread loads the bundled restaurant
// domain, its world and all its problems into a session of its own while the other does the
// same, then plans every problem again and again; every plan is the expected one
// (domains/shop2/restaurant/expected). Each session conses in a heap of its own; the symbol
// table and the source texts are shared and locked. Run under ThreadSanitizer with the
// library built that way (docs/library.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <thread>

#include "shopchimp/shopchimp.hpp"
#include "read_text.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRestaurant = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
constexpr int kRounds = 20;

using shopchimp_test::read_text;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Loads the restaurant files into a new session and plans each problem kRounds times; the
// problems whose plan differed from the expected one, as "NAME round N".
std::vector<std::string> plan_restaurant() {
  shopchimp::ShopSession session;
  session.load_file((kRestaurant / "restaurant.lisp").string());
  session.load_file((kRestaurant / "world.lisp").string());
  std::vector<fs::path> problems;
  for (const auto& entry : fs::directory_iterator(kRestaurant)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".lisp" && name != "restaurant.lisp" && name != "world.lisp")
      problems.push_back(entry.path());
  }
  std::sort(problems.begin(), problems.end());
  for (const fs::path& p : problems) session.load_file(p.string());
  std::vector<std::string> wrong;
  const std::vector<std::string> names = session.problems();
  if (names.size() != problems.size()) wrong.push_back("problems: " + std::to_string(names.size()));
  for (int round = 0; round < kRounds; ++round) {
    for (const std::string& name : names) {
      const shopchimp::ShopPlans result = session.plan(name);
      const std::string expected = read_text(kRestaurant / "expected" / (lower(name) + ".plan"));
      if (expected.empty() || result.plans.size() != 1 || shopchimp::plan_to_text(result.plans[0]) != expected)
        wrong.push_back(name + " round " + std::to_string(round));
    }
  }
  return wrong;
}

TEST(ApiSessionsThreads, TwoSessionsOnTwoThreadsLoadAndPlanAsExpected) {
  std::array<std::vector<std::string>, 2> wrong;
  std::array<std::string, 2> errors;
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      try {
        wrong[t] = plan_restaurant();
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  }
  for (std::thread& th : threads) th.join();
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(wrong[t], std::vector<std::string>{}) << "thread " << t;
  }
  // A session on this thread afterwards plans as well.
  EXPECT_EQ(plan_restaurant(), std::vector<std::string>{});
}

}  // namespace
