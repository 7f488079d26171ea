#pragma once
// What the tests that plan whole suites in one process share: the bundled restaurant suite's
// files, the plan files' actions, a first plan printed the same way, and a generated domain
// whose every name carries a round number (for tests of what loading leaves behind).
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lisp/printer.hpp"
#include "shop/engine/planner.hpp"

namespace sc::shop::testing {

inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The actions of a plan file, one per line: "(ACTION ...)" with an optional cost after it;
// lines starting with ';' are comments.
inline std::string expected_actions(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line, s;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == ';') continue;
    s += line.substr(0, line.rfind(')') + 1) + "\n";
  }
  return s;
}

// The first plan's actions, one per line, or "no plan".
inline std::string first_plan(Planner& planner, const Problem& problem) {
  const PlanResult r = planner.plan(problem, {});
  if (r.plans.empty()) return "no plan";
  std::string s;
  for (const PlanStep& step : r.plans[0].steps) s += lisp::print(step.action) + "\n";
  return s;
}

// domains/shop2/restaurant: the domain, world.lisp, then the problem files in name order.
inline std::vector<std::filesystem::path> restaurant_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> files{dir / "restaurant.lisp", dir / "world.lisp"};
  std::vector<std::filesystem::path> problems;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".lisp" && name != "restaurant.lisp" && name != "world.lisp")
      problems.push_back(entry.path());
  }
  std::sort(problems.begin(), problems.end());
  files.insert(files.end(), problems.begin(), problems.end());
  return files;
}

// A domain with `steps` operators !STEP-R-K that each turn (AT-R-K ?x) into (DONE-R-K ?x), one
// unnamed method for (GO-R ?x) that does them in order, and a problem PROB-R with every AT atom
// (R = round); its plan is the `steps` steps in order.
inline std::string generated_domain(long round, int steps) {
  std::string ops, subtasks, atoms;
  for (int k = 0; k < steps; ++k) {
    ops += fmt::format("  (:operator (!step-{0}-{1} ?x) ((at-{0}-{1} ?x)) ((at-{0}-{1} ?x)) ((done-{0}-{1} ?x)))\n",
                       round, k);
    subtasks += fmt::format(" (!step-{}-{} ?x)", round, k);
    atoms += fmt::format(" (at-{}-{} obj-{})", round, k, round);
  }
  return fmt::format("(defdomain gen-{0} (\n{1}  (:method (go-{0} ?x) () (:ordered{2}))))\n"
                     "(defproblem prob-{0} gen-{0} ({3}) ((go-{0} obj-{0})))\n",
                     round, ops, subtasks, atoms);
}

}  // namespace sc::shop::testing
