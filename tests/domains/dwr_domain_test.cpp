// The SHOP2 DWR domain (domains/shop2/dwr, docs/dwr-domain.md): it loads and passes the
// static checks, navigate takes a shortest route between every two waypoints of the map
// (against breadth-first search), robot_bring uncovers and carries a container as worked out
// by hand, and the bundled and generated problems are solved, their plans replay and
// dwr.model gives every action a resource.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "generators/dwr_problem.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "plan/execution_model.hpp"
#include "plan/plan.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/checks.hpp"
#include "shop/loader/loader.hpp"
#include "support/ascii.hpp"

namespace sc {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains" / "shop2" / "dwr";

// The comp_problems roads (generators/dwr_problem.cpp writes the same).
const std::vector<std::pair<std::string, std::string>> kRoads = {{"w1", "w5"}, {"w2", "w5"}, {"w3", "w6"}, {"w4", "w6"},
                                                                 {"w5", "w6"}, {"w1", "w3"}, {"w2", "w4"}};

std::string road_atoms() {
  std::string out;
  for (const auto& [a, b] : kRoads) out += "(connected " + a + " " + b + ") (connected " + b + " " + a + ") ";
  return out;
}

struct Loaded {
  lisp::Interpreter interpreter;
  shop::Loader loader{&interpreter};
};

std::vector<std::string> first_plan(Loaded& l, const std::string& problem_text) {
  l.loader.load_file((kDir / "dwr.lisp").string());
  l.loader.load_text("problem.lisp", problem_text);
  const shop::Problem& problem = l.loader.problems().back();
  const shop::Domain& domain = l.loader.domain_for(problem);
  shop::Planner planner(domain, l.interpreter);
  shop::PlanOptions options;
  options.limits.nodes = 100000;
  shop::PlanResult result = planner.plan(problem, options);
  EXPECT_EQ(result.plans.size(), 1u);
  std::vector<std::string> steps;
  if (!result.plans.empty())
    for (const auto& s : result.plans[0].steps) steps.push_back(lisp::print(s.action));
  return steps;
}

// Breadth-first distances over the roads.
std::map<std::string, int> distances_from(const std::string& start) {
  std::map<std::string, int> d{{start, 0}};
  std::queue<std::string> todo;
  todo.push(start);
  while (!todo.empty()) {
    std::string at = todo.front();
    todo.pop();
    for (const auto& [a, b] : kRoads)
      for (const auto& [x, y] : {std::pair{a, b}, std::pair{b, a}})
        if (x == at && d.emplace(y, d[at] + 1).second) todo.push(y);
  }
  return d;
}

TEST(DwrDomain, NavigateTakesAShortestRouteBetweenEveryTwoWaypoints) {
  const std::vector<std::string> waypoints = {"w1", "w2", "w3", "w4", "w5", "w6"};
  for (const auto& from : waypoints) {
    std::map<std::string, int> d = distances_from(from);
    for (const auto& to : waypoints) {
      Loaded l;
      std::vector<std::string> steps =
          first_plan(l, "(defproblem nav dwr (" + road_atoms() + "(r_loc r1 " + from + ")) ((navigate r1 " + from + " " +
                            to + ")))");
      ASSERT_EQ(steps.size(), static_cast<size_t>(d.at(to))) << from << " -> " << to;
      std::string at = ascii_upper(from);
      for (const auto& s : steps) {
        // (!MOVE R1 A B): from where the robot is, along a road (SHOP prints upper case).
        ASSERT_EQ(s.find("(!MOVE R1 "), 0u) << s;
        std::string rest = s.substr(10, s.size() - 11);
        EXPECT_EQ(rest.substr(0, rest.find(' ')), at) << s;
        at = rest.substr(rest.find(' ') + 1);
      }
      EXPECT_EQ(at, ascii_upper(to)) << from << " -> " << to;
    }
  }
}

// One container under another on d1's pile p12, robot r1 on d3: to bring the lower one
// (c11) to p3, c12 goes onto p11 first. By hand: leave d3, w3 -> w1, enter d1, unstack c12,
// stack it on p11, unstack c11, put it on r1, leave d1, w1 -> w3, enter d3, take, stack.
TEST(DwrDomain, RobotBringUncoversAndCarriesTheContainer) {
  Loaded l;
  std::vector<std::string> steps = first_plan(
      l, "(defproblem bring dwr (" + road_atoms() +
             "(adjacent d1 w1) (adjacent d3 w3) (k_attached k1 d1) (k_attached k3 d3) (p_ondock p11 d1) "
             "(p_ondock p12 d1) (p_ondock p3 d3) (k_grip k1 empty) (k_grip k3 empty) (d_occupant d1 free) "
             "(d_occupant d3 r1) (r_loc r1 d3) (r_freight r1 empty) (c_on c11 empty) (c_in c11 p12) (c_on c12 c11) "
             "(c_in c12 p12) (p_top p11 empty) (p_top p12 c12) (p_top p3 empty)) ((robot_bring r1 c11 p3)))");
  const std::vector<std::string> expected = {
      "(!LEAVE R1 D3 W3)",  "(!MOVE R1 W3 W1)",     "(!ENTER R1 D1 W1)",    "(!UNSTACK K1 C12 P12)",
      "(!STACK K1 C12 P11)", "(!UNSTACK K1 C11 P12)", "(!PUT K1 C11 R1)",     "(!LEAVE R1 D1 W1)",
      "(!MOVE R1 W1 W3)",   "(!ENTER R1 D3 W3)",    "(!TAKE K3 C11 R1)",    "(!STACK K3 C11 P3)"};
  EXPECT_EQ(steps, expected);
}

// The bundled example and generated problems of 1 to 6 tasks (the generator's SHOP2 form).
TEST(DwrDomain, ProblemsAreSolvedReplayAndTheModelCoversThem) {
  const auto model = plan::ExecutionModel::load((kDir / "dwr.model").string());
  std::vector<std::pair<std::string, std::string>> problems;  // (name, text)
  std::ifstream bundled(kDir / "dwr-g4-s1.lisp");
  problems.emplace_back("dwr-g4-s1.lisp", std::string(std::istreambuf_iterator<char>(bundled), {}));
  for (int tasks = 1; tasks <= 6; ++tasks)
    for (uint64_t seed : {1, 7}) {
      const auto p = generators::generate_dwr(seed, tasks);
      problems.emplace_back(p.name, generators::dwr_shop2_problem(p));
    }
  for (const auto& [f, text] : problems) {
    Loaded l;
    l.loader.load_file((kDir / "dwr.lisp").string());
    l.loader.load_text(f, text);
    const shop::Problem& problem = l.loader.problems().back();
    const shop::Domain& domain = l.loader.domain_for(problem);
    EXPECT_NO_THROW(shop::check_domain(domain));
    EXPECT_NO_THROW(shop::check_problem(domain, problem)) << f;
    shop::Planner planner(domain, l.interpreter);
    shop::PlanOptions options;
    options.limits.nodes = 1000000;
    shop::PlanResult result = planner.plan(problem, options);
    ASSERT_EQ(result.plans.size(), 1u) << f;
    std::vector<lisp::Value> actions;
    plan::Plan p;
    for (const auto& s : result.plans[0].steps) {
      actions.push_back(s.action);
      plan::Action a;
      a.name = lisp::print(lisp::car(s.action));
      for (lisp::Value arg : lisp::ListRange(lisp::cdr(s.action))) a.args.push_back(lisp::print(arg));
      p.actions.push_back(a);
    }
    const shop::ReplayResult replay = planner.replay(problem, actions);
    EXPECT_TRUE(replay.ok) << f << ": " << replay.reason;
    std::vector<plan::ActionUsage> usage;
    EXPECT_NO_THROW(usage = model.ground(p)) << f;
    // Every step occupies its robot or its crane: nothing runs beside everything.
    for (size_t i = 0; i < usage.size(); ++i) EXPECT_FALSE(usage[i].uses.empty()) << f << " step " << i;
  }
}

}  // namespace
}  // namespace sc
