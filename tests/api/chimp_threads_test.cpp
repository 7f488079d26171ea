// CHIMP through the library on two threads at once, on one shared ChimpDomain: the bundled
// restaurant domain (domains/chimp/restaurant) is loaded once with its three problems, each problem
// is planned once on this thread (the serial plans), then two threads plan every problem again
// and again on the same domain and problem objects, and every plan must equal the serial one
// (as JSON: actions, time windows, tree). In the second test one thread plans while the other
// loads the problems again onto the shared domain, with every element label renamed, so that
// loading adds names to the domain's symbol table while the planning thread reads it. Run
// under ThreadSanitizer with the library built that way (docs/library.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <set>
#include <thread>

#include "shopchimp/shopchimp.hpp"
#include "read_text.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path kRestaurant = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains/chimp/restaurant";
constexpr int kRounds = 5;

using shopchimp_test::read_text;

struct Loaded {
  shopchimp::ChimpDomain domain = shopchimp::ChimpDomain::load_file((kRestaurant / "restaurant.ddl").string());
  std::vector<fs::path> paths;
  std::vector<shopchimp::ChimpProblem> problems;
  std::vector<std::string> serial;  // each problem's plan as JSON, planned on this thread

  Loaded() {
    for (const auto& entry : fs::directory_iterator(kRestaurant))
      // add_milk_task.pdl is the task an executive inserts into move_coffee's running plan; on
      // its own it has no plan
      if (entry.path().extension() == ".pdl" && entry.path().stem() != "add_milk_task") paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    for (const fs::path& p : paths) problems.push_back(shopchimp::ChimpProblem::load_file(p.string(), domain));
    for (const auto& problem : problems) serial.push_back(plan_json(problem));
  }

  static std::string plan_json(const shopchimp::ChimpProblem& problem) {
    const shopchimp::ChimpResult result = shopchimp::plan_chimp(problem, {}, {}, true);
    if (!result.found) return "no plan";
    if (!result.check_problems.empty()) return "check failed: " + result.check_problems.front();
    return shopchimp::plan_to_json(result.plan);
  }
};

// The problem text with every element label (the name after "(Fluent " or "(Task ") renamed
// to LABEL_SUFFIX wherever it occurs as a whole word: the same problem, with new names.
std::string relabel(const std::string& text, const std::string& suffix) {
  // Hand-written rather than std::regex: GCC 12's libstdc++ regex trips -Wmaybe-uninitialized
  // in the sanitizer build, where warnings are errors.
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; };
  std::set<std::string> labels;
  for (const std::string kind : {"(Fluent", "(Task"}) {
    for (size_t at = text.find(kind); at != std::string::npos; at = text.find(kind, at + 1)) {
      size_t begin = at + kind.size();
      if (begin >= text.size() || std::isspace(static_cast<unsigned char>(text[begin])) == 0) continue;
      while (begin < text.size() && std::isspace(static_cast<unsigned char>(text[begin])) != 0) ++begin;
      size_t end = begin;
      while (end < text.size() && word_char(text[end])) ++end;
      if (end > begin) labels.insert(text.substr(begin, end - begin));
    }
  }
  std::string out;
  for (size_t i = 0; i < text.size();) {
    if (!word_char(text[i])) {
      out += text[i++];
      continue;
    }
    size_t end = i;
    while (end < text.size() && word_char(text[end])) ++end;
    const std::string word = text.substr(i, end - i);
    out += labels.count(word) != 0 ? word + "_" + suffix : word;
    i = end;
  }
  return out;
}

// Runs `work` on two threads; what either threw, by thread.
template <typename Work>
std::array<std::string, 2> on_two_threads(Work work) {
  std::array<std::string, 2> errors;
  std::vector<std::thread> threads;
  for (size_t t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      try {
        work(t);
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  }
  for (std::thread& th : threads) th.join();
  return errors;
}

TEST(ApiChimpThreads, TwoThreadsOnOneSharedDomainPlanAsSerial) {
  const Loaded loaded;
  ASSERT_EQ(loaded.problems.size(), 3u);
  for (const std::string& plan : loaded.serial) ASSERT_EQ(plan.rfind("{", 0), 0u) << plan;
  std::array<std::vector<std::string>, 2> wrong;
  const auto errors = on_two_threads([&](size_t t) {
    for (int round = 0; round < kRounds; ++round)
      for (size_t i = 0; i < loaded.problems.size(); ++i)
        if (Loaded::plan_json(loaded.problems[i]) != loaded.serial[i])
          wrong[t].push_back(loaded.paths[i].filename().string() + " round " + std::to_string(round));
  });
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(wrong[t], std::vector<std::string>{}) << "thread " << t;
  }
}

TEST(ApiChimpThreads, LoadingOntoTheSharedDomainWhileAnotherThreadPlans) {
  const Loaded loaded;
  ASSERT_EQ(loaded.problems.size(), 3u);
  std::array<std::vector<std::string>, 2> wrong;
  const auto errors = on_two_threads([&](size_t t) {
    for (int round = 0; round < kRounds; ++round) {
      for (size_t i = 0; i < loaded.problems.size(); ++i) {
        const std::string name = loaded.paths[i].filename().string();
        std::string plan;
        if (t == 0) {
          plan = Loaded::plan_json(loaded.problems[i]);
        } else {
          const std::string text = relabel(read_text(loaded.paths[i]), "r" + std::to_string(round));
          if (text.find("_r" + std::to_string(round)) == std::string::npos) wrong[t].push_back(name + ": no label renamed");
          // named as load_file names it, so that the plan names the same problem
          plan = Loaded::plan_json(shopchimp::ChimpProblem::parse(loaded.paths[i].string(), text, loaded.domain));
        }
        if (plan != loaded.serial[i]) wrong[t].push_back(name + " round " + std::to_string(round));
      }
    }
  });
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(errors[t], "") << "thread " << t;
    EXPECT_EQ(wrong[t], std::vector<std::string>{}) << "thread " << t;
  }
}

}  // namespace
