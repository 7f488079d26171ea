// Two threads plan on one shared compiled domain whose methods and operators hold Lisp forms
// (RACE: (eval (member ...)) and (assign ?name (intern (format nil ...))); the bundled
// restaurant domain: the same and (call <= ...)). The domain is compiled once through the
// loader's interpreter; each thread plans through a fork of that evaluator (its own value
// stack, globals and dynamic bindings) and conses in a heap of its own. Every threaded plan
// must equal the serial plan, and the serial plans equal SHOP3's first plans (RACE, oracle
// files) and the bundled expected plans (restaurant); the same in a planner context other than
// the default one (lisp/context.hpp). ThreadSanitizer: docs/library.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "lisp/context.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/compiled.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"
#include "tests/shop_engine/suite_files.hpp"

namespace sc::shop::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kRounds = 40;

// Loads `files`, checks the serial first plans against `expected_dir`/<problem>.plan, then
// plans every problem kRounds times round robin on each of two threads sharing the domain.
// With a `context`, all of it happens there (after 1000 other names, so that its ids differ
// from the default context's), each thread entering it with a heap of its own.
void two_threads_plan_as_serial(const std::vector<fs::path>& files, const fs::path& expected_dir,
                                lisp::Context* context = nullptr) {
  std::optional<lisp::ContextScope> in_context;
  if (context != nullptr) {
    in_context.emplace(*context);
    for (int i = 0; i < 1000; ++i) lisp::intern(fmt::format("UNRELATED-NAME-{}", i));
  }
  lisp::Interpreter interpreter;
  Loader loader(&interpreter);
  for (const fs::path& f : files) loader.load_file(f.string());
  const std::vector<Problem>& problems = loader.problems();
  ASSERT_GE(problems.size(), 2u);
  const std::unique_ptr<Evaluator> compiling = make_interpreter_evaluator(interpreter);
  const auto shared = Planner::compile(loader.domain_for(problems.front()), *compiling);

  std::vector<std::string> serial;
  Planner serial_planner(shared, *compiling);
  for (const Problem& p : problems) {
    serial.push_back(first_plan(serial_planner, p));
    const fs::path expected = expected_dir / (lower(lisp::symbol_name(Value::symbol(p.name))) + ".plan");
    ASSERT_TRUE(fs::exists(expected)) << expected;
    EXPECT_EQ(serial.back(), expected_actions(expected)) << expected;
  }

  std::array<std::vector<std::string>, 2> threaded;
  std::array<std::unique_ptr<Evaluator>, 2> forks{compiling->fork(), compiling->fork()};
  ASSERT_TRUE(forks[0] && forks[1]);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      lisp::Heap heap;
      lisp::HeapScope scope(heap);
      std::optional<lisp::ContextScope> thread_in_context;
      if (context != nullptr) thread_in_context.emplace(*context, heap);
      Planner planner(shared, *forks[t]);
      // The two threads start at different problems, so different forms run at once.
      for (size_t i = 0; i < kRounds * problems.size(); ++i)
        threaded[t].push_back(first_plan(planner, problems[(i + t * problems.size() / 2) % problems.size()]));
    });
  }
  for (std::thread& th : threads) th.join();
  for (size_t t = 0; t < 2; ++t) {
    ASSERT_EQ(threaded[t].size(), kRounds * problems.size());
    for (size_t i = 0; i < threaded[t].size(); ++i) {
      const size_t k = (i + t * problems.size() / 2) % problems.size();
      ASSERT_EQ(threaded[t][i], serial[k]) << "thread " << t << " plan " << i;
    }
  }
  // The serial planner still plans on the original evaluator after the threads.
  EXPECT_EQ(first_plan(serial_planner, problems.back()), serial.back());
}

TEST(LispDomainThreads, RaceOnTwoThreadsPlansAsSerialAndAsShop3) {
  const fs::path race = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << race << " absent";
  two_threads_plan_as_serial({race / "shop2_domain.lisp", race / "race_problems_expanded.lisp"}, race / "plans");
}

TEST(LispDomainThreads, RaceOnTwoThreadsInAContextOfItsOwnPlansAsSerialAndAsShop3) {
  const fs::path race = fs::path(SHOPCHIMP_SHARED_DIR) / "oracle/shop3/race";
  if (!fs::exists(race / "shop2_domain.lisp")) GTEST_SKIP() << race << " absent";
  lisp::Context context;
  two_threads_plan_as_serial({race / "shop2_domain.lisp", race / "race_problems_expanded.lisp"}, race / "plans", &context);
}

TEST(LispDomainThreads, RestaurantOnTwoThreadsInAContextOfItsOwnPlansAsSerialAndAsExpected) {
  const fs::path dir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  lisp::Context context;
  two_threads_plan_as_serial(restaurant_files(dir), dir / "expected", &context);
}

TEST(LispDomainThreads, RestaurantOnTwoThreadsPlansAsSerialAndAsExpected) {
  const fs::path dir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  const std::vector<fs::path> files = restaurant_files(dir);
  two_threads_plan_as_serial(files, dir / "expected");
}

}  // namespace
}  // namespace sc::shop::testing
