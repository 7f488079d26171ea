// Two threads plan on one shared compiled domain whose methods and operators hold Lisp forms
// (RACE: (eval (member ...)) and (assign ?name (intern (format nil ...))); the bundled
// restaurant domain: the same and (call <= ...)). The domain is compiled once through the
// loader's interpreter; each thread plans through a fork of that evaluator (its own value
// stack, globals and dynamic bindings) and conses in a heap of its own. Every threaded plan
// must equal the serial plan, and the serial plans equal SHOP3's first plans (RACE, oracle
// files) and the bundled expected plans (restaurant). ThreadSanitizer: docs/library.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/compiled.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/loader.hpp"

namespace sc::shop::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kRounds = 40;

std::string first_plan(Planner& planner, const Problem& problem) {
  const PlanResult r = planner.plan(problem, {});
  if (r.plans.empty()) return "no plan";
  std::string s;
  for (const PlanStep& step : r.plans[0].steps) s += lisp::print(step.action) + "\n";
  return s;
}

// The actions of a plan file, one per line: "(ACTION ...)" with an optional cost after it;
// lines starting with ';' are comments.
std::string expected_actions(const fs::path& file) {
  std::ifstream in(file);
  std::string line, s;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ';') continue;
    s += line.substr(0, line.rfind(')') + 1) + "\n";
  }
  return s;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Loads `files`, checks the serial first plans against `expected_dir`/<problem>.plan, then
// plans every problem kRounds times round robin on each of two threads sharing the domain.
void two_threads_plan_as_serial(const std::vector<fs::path>& files, const fs::path& expected_dir) {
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

TEST(LispDomainThreads, RestaurantOnTwoThreadsPlansAsSerialAndAsExpected) {
  const fs::path dir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/shop2/restaurant";
  std::vector<fs::path> files{dir / "restaurant.lisp", dir / "world.lisp"};
  std::vector<fs::path> problems;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".lisp" && name != "restaurant.lisp" && name != "world.lisp")
      problems.push_back(entry.path());
  }
  std::sort(problems.begin(), problems.end());
  files.insert(files.end(), problems.begin(), problems.end());
  two_threads_plan_as_serial(files, dir / "expected");
}

}  // namespace
}  // namespace sc::shop::testing
