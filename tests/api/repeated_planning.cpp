// api_repeated_planning CLI ROOT SHARED RESTAURANT_PLANS RACE_PLANS: a robot's use of the
// library, replanning in one process. One ShopSession holds the bundled restaurant domain and
// its eight problems, another the RACE domain and its six problems (SHARED/oracle/shop3/race;
// skipped when absent). The restaurant problems are planned RESTAURANT_PLANS times in all
// (round robin), each RACE problem RACE_PLANS times. Every plan must equal the plan the `shop`
// subcommand of CLI prints for that problem, and memory must not grow: the resident set is
// printed after the first round, at the middle and at the end, and over the second half it
// may grow by at most kMaxGrowthPerPlan bytes a plan (docs/library.md has what grew before).
// Exit 0 when both hold, 1 otherwise, 2 for bad arguments.
#include <shopchimp/shopchimp.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace {

// Page-sized noise over a few thousand plans stays far below it; each leak found so far was
// 150 bytes a plan or more.
constexpr double kMaxGrowthPerPlan = 64;

// Under AddressSanitizer the resident set also holds the quarantine of freed blocks and the
// shadow of every heap region touched, which go on growing while the heap is reused (the
// fresh-clone run of 8ccdc38: 2504 bytes a plan over RACE's second half, flat in the
// optimised build). There the growth is printed, not judged; LeakSanitizer still fails the
// run on memory that is lost, and the optimised build judges the growth.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kJudgeGrowth = false;
#else
constexpr bool kJudgeGrowth = true;
#endif

std::string quoted(const std::string& s) { return "'" + s + "'"; }

// The steps the `shop` subcommand prints for each problem of `files`, by problem name (its
// "; problem NAME" header lines and plan headers left out).
std::map<std::string, std::string> cli_plans(const std::string& cli, const std::vector<std::string>& files) {
  std::string command = quoted(cli) + " shop";
  for (const auto& f : files) command += " " + quoted(f);
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::map<std::string, std::string> plans;
  std::string problem, line;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) {
    line = buffer;
    if (line.rfind("; problem ", 0) == 0) {
      problem = line.substr(10, line.size() - 11);
      plans[problem];
    } else if (!line.empty() && line[0] != ';' && !problem.empty()) {
      plans[problem] += line;
    }
  }
  if (pclose(pipe) != 0) return {};
  return plans;
}

struct Suite {
  std::string name;
  std::vector<std::string> files;  // loaded in order; the CLI is given the same
  long plans = 0;                  // round robin over the problems
  bool per_problem = false;        // plans of each problem, else in all
};

// Plans the suite's problems round robin through one session; false when a plan differs from
// the CLI's or the resident set grew.
bool run(const Suite& suite, const std::string& cli) {
  const auto expected = cli_plans(cli, suite.files);
  shopchimp::ShopSession session;
  for (const auto& f : suite.files) session.load_file(f);
  const std::vector<std::string> problems = session.problems();
  if (problems.empty() || expected.size() != problems.size()) {
    std::printf("%s: the CLI planned %zu problems, the session holds %zu\n", suite.name.c_str(), expected.size(),
                problems.size());
    return false;
  }
  const long total = suite.per_problem ? suite.plans * static_cast<long>(problems.size()) : suite.plans;
  long differing = 0, done = 0;
  long first_round_kib = 0, middle_kib = 0;
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < total; ++i) {
    const std::string& problem = problems[static_cast<size_t>(i) % problems.size()];
    const shopchimp::ShopPlans result = session.plan(problem);
    const std::string text = result.plans.empty() ? "no plan\n" : shopchimp::plan_to_text(result.plans.front());
    if (text != expected.at(problem)) {
      if (differing == 0) std::printf("%s: plan %ld of %s differs from the CLI's:\n%s", suite.name.c_str(), i, problem.c_str(), text.c_str());
      ++differing;
    }
    ++done;
    if (done == static_cast<long>(problems.size())) first_round_kib = shopchimp::resident_kib();
    if (done == total / 2) middle_kib = shopchimp::resident_kib();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long end_kib = shopchimp::resident_kib();
  const long second_half = total - total / 2;
  std::printf("%s: %ld plans of %zu problems in %.1f s (%.0f us a plan), %ld differ from the CLI's\n",
              suite.name.c_str(), done, problems.size(), seconds, 1e6 * seconds / static_cast<double>(done), differing);
  const double growth = 1024.0 * static_cast<double>(end_kib - middle_kib) / static_cast<double>(second_half);
  std::printf("%s: resident set after the first round %ld KiB, middle %ld KiB, end %ld KiB (%.0f bytes a plan over "
              "the second half%s)\n",
              suite.name.c_str(), first_round_kib, middle_kib, end_kib, growth,
              growth <= kMaxGrowthPerPlan ? "" : kJudgeGrowth ? ": grew" : ": not judged under AddressSanitizer");
  return differing == 0 && (!kJudgeGrowth || growth <= kMaxGrowthPerPlan);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: %s CLI ROOT SHARED RESTAURANT_PLANS RACE_PLANS\n", argv[0]);
    return 2;
  }
  const std::string cli = argv[1];
  const std::filesystem::path restaurant = std::filesystem::path(argv[2]) / "domains/shop2/restaurant";
  const std::filesystem::path race = std::filesystem::path(argv[3]) / "oracle/shop3/race";
  const long restaurant_plans = std::atol(argv[4]);
  const long race_plans = std::atol(argv[5]);

  Suite bundled{"restaurant", {(restaurant / "restaurant.lisp").string(), (restaurant / "world.lisp").string()},
                restaurant_plans, false};
  std::vector<std::string> problem_files;
  for (const auto& entry : std::filesystem::directory_iterator(restaurant)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".lisp" && name != "restaurant.lisp" && name != "world.lisp")
      problem_files.push_back(entry.path().string());
  }
  std::sort(problem_files.begin(), problem_files.end());
  bundled.files.insert(bundled.files.end(), problem_files.begin(), problem_files.end());
  std::vector<Suite> suites{bundled};
  if (std::filesystem::exists(race / "shop2_domain.lisp")) {
    suites.push_back({"race", {(race / "shop2_domain.lisp").string(), (race / "race_problems_expanded.lisp").string()},
                      race_plans, true});
  } else {
    std::printf("race: skipped (%s absent)\n", race.string().c_str());
  }
  std::printf("resident set at the start: %ld KiB\n", shopchimp::resident_kib());
  bool ok = true;
  try {
    for (const Suite& s : suites) ok = run(s, cli) && ok;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return ok ? 0 : 1;
}
