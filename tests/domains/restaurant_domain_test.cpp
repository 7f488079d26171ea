// The bundled restaurant domain (domains/shop2/restaurant): every problem loads and passes
// the static checks, the domain has exactly the operators the thesis lists (3.4.3), the
// execution model covers them, every expected plan replays step by step, the engine finds
// exactly the expected first plans, and the post-pass gives the parallelism the thesis
// reports for the PR2 (Listing 6.3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "plan/plan_reader.hpp"
#include "plan/postpass.hpp"
#include "plan/execution_model.hpp"
#include "shop/engine/planner.hpp"
#include "shop/loader/checks.hpp"
#include "shop/loader/loader.hpp"

namespace sc {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(SHOPCHIMP_SOURCE_DIR) / "domains" / "shop2" / "restaurant";

// Problem files in name order (the domain and the shared world excluded).
std::vector<fs::path> problem_files() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kDir))
    if (entry.path().extension() == ".lisp" && entry.path().filename() != "restaurant.lisp" &&
        entry.path().filename() != "world.lisp")
      out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string name(lisp::SymbolId id) { return lisp::SymbolTable::global().name(id); }

// The loader runs every form in the interpreter, so make-problem's arguments
// ((append *restaurant-world* '(...)) after world.lisp) are evaluated as in SHOP3.
struct Loaded {
  lisp::Interpreter interpreter;
  shop::Loader loader{&interpreter};
  const shop::Problem* problem = nullptr;
  const shop::Domain* domain = nullptr;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path expected_plan(const fs::path& problem_file) {
  return kDir / "expected" / (problem_file.stem().string() + ".plan");
}

void load(Loaded& l, const fs::path& problem_file) {
  l.loader.load_file((kDir / "restaurant.lisp").string());
  l.loader.load_file((kDir / "world.lisp").string());  // *restaurant-world*
  l.loader.load_file(problem_file.string());
  ASSERT_EQ(l.loader.problems().size(), 1u) << problem_file;
  l.problem = &l.loader.problems().front();
  l.domain = &l.loader.domain_for(*l.problem);
}

TEST(RestaurantDomain, EightProblemsEachWithAnExpectedPlan) {
  const auto files = problem_files();
  EXPECT_EQ(files.size(), 8u);
  for (const auto& f : files) {
    Loaded l;
    ASSERT_NO_FATAL_FAILURE(load(l, f));
    EXPECT_EQ(name(l.domain->name), "RESTAURANT");
    std::string stem = f.stem().string();
    for (char& c : stem) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(name(l.problem->name), stem);  // each problem is named after its file
    EXPECT_NO_THROW(shop::check_domain(*l.domain));
    EXPECT_NO_THROW(shop::check_problem(*l.domain, *l.problem)) << f;
    EXPECT_TRUE(fs::exists(expected_plan(f))) << f;
  }
}

// The 13 physical operators and the 4 for the executive/planner named in thesis 3.4.3
// (with the tray operator under its SHOP name !place_on_tray).
const std::set<std::string> kThesisOperators = {
    "!TUCK_ARMS",         "!MOVE_ARM_TO_SIDE",  "!MOVE_ARMS_TO_CARRYPOSTURE",
    "!MOVE_BASE",         "!MOVE_BASE_BLIND",   "!MOVE_TORSO",
    "!PICK_UP_OBJECT",    "!PLACE_OBJECT",      "!PLACE_ON_TRAY",
    "!PICK_FROM_TRAY",    "!OBSERVE_OBJECTS_ON_AREA", "!WAIT_UNTIL_UNBLOCKED",
    "!POINT_HEAD",        "!REPLAN",            "!IMAGINE",
    "!CREATE_LIFTED_MUG", "!LIFT_MUG"};

// serve-coffee-1.lisp is the self-contained defproblem; it stands for the domain here.
const fs::path kPlainProblem = kDir / "serve-coffee-1.lisp";

TEST(RestaurantDomain, HasExactlyTheThesisOperators) {
  Loaded l;
  ASSERT_NO_FATAL_FAILURE(load(l, kPlainProblem));
  std::set<std::string> defined;
  for (const auto& op : l.domain->operators)
    if (name(op.name()) != "!!INOP") defined.insert(name(op.name()));
  EXPECT_EQ(defined, kThesisOperators);
}

// Every operator, with any arguments of its arity, gets a duration from restaurant.model
// (grounding throws for an operator no rule of that arity describes).
TEST(RestaurantDomain, ModelCoversEveryOperatorWithItsArity) {
  Loaded l;
  ASSERT_NO_FATAL_FAILURE(load(l, kPlainProblem));
  const auto model = plan::ExecutionModel::load((kDir / "restaurant.model").string());
  for (const auto& op : l.domain->operators) {
    if (name(op.name()) == "!!INOP") continue;
    plan::Plan one;
    plan::Action action;
    action.name = name(op.name());
    for (lisp::Value cell = lisp::cdr(op.head); cell.is_cons(); cell = lisp::cdr(cell))
      action.args.push_back("ARG" + std::to_string(action.args.size() + 1));
    one.actions.push_back(action);
    EXPECT_NO_THROW((void)model.ground(one)) << action.name;
  }
}

// Runs `body` with a planner for each problem.
void for_each_problem(const std::function<void(const fs::path&, const Loaded&, shop::Planner&)>& body) {
  for (const auto& f : problem_files()) {
    Loaded l;
    ASSERT_NO_FATAL_FAILURE(load(l, f));
    shop::Planner planner(*l.domain, l.interpreter);
    body(f, l, planner);
  }
}

TEST(RestaurantDomain, EveryExpectedPlanReplaysAgainstTheDomain) {
  for_each_problem([](const fs::path& f, const Loaded& l, shop::Planner& planner) {
    std::vector<lisp::Value> actions;
    for (const auto& form : parsers::read_lisp_file(expected_plan(f).string())) actions.push_back(form.value);
    ASSERT_FALSE(actions.empty()) << f;
    const shop::ReplayResult r = planner.replay(*l.problem, actions);
    EXPECT_TRUE(r.ok) << f.stem() << ": step " << r.failed_step + 1 << " "
                      << (r.ok ? "" : lisp::print(actions[r.failed_step])) << ": " << r.reason;
  });
}

// The expected plans follow SHOP3's rules (see domains/shop2/restaurant/expected/README.md);
// the engine must find exactly them first.
TEST(RestaurantDomain, EngineFindsTheExpectedFirstPlans) {
  for_each_problem([](const fs::path& f, const Loaded& l, shop::Planner& planner) {
    shop::PlanOptions options;
    options.limits.nodes = 1000000;  // the bundled problems need well under 1000 expansions
    const shop::PlanResult result = planner.plan(*l.problem, options);
    ASSERT_EQ(result.plans.size(), 1u) << f.stem();
    std::string found;
    for (const auto& step : result.plans[0].steps) found += lisp::print(step.action) + "\n";
    EXPECT_EQ(found, read_text(expected_plan(f))) << f.stem();
  });
}

TEST(RestaurantDomain, PostPassRunsTorsoBesideArmsButKeepsDrivesAndGraspsInOrder) {
  const auto model = plan::ExecutionModel::load((kDir / "restaurant.model").string());
  const plan::Plan serial = plan::load_shop_plan((kDir / "expected" / "serve-coffee-1.plan").string());
  ASSERT_EQ(serial.actions.size(), 18u);
  const plan::PostpassResult r = plan::parallelize(serial, model);
  const auto start = [&](size_t i) { return r.plan.actions.at(i).time->earliest_start; };
  // Steps (0-based): 0 move_base, 1 move_torso up, 2 tuck_arms, 3/4 arm to side, 5 blind in,
  // 6 observe, 7 pick, ..., 16 place, 17 point_head.
  EXPECT_EQ(start(1), start(2));  // torso beside tucking (thesis 3.4.4)
  EXPECT_EQ(start(3), start(4));  // the two arms beside each other (Listing 6.3)
  EXPECT_GE(start(5), start(1) + 10);  // the blind approach waits for the torso (10 s)
  EXPECT_GE(start(7), start(6) + 4);   // grasp after the observation (4 s)
  EXPECT_GE(start(17), start(16) + 12);  // look at the guest after placing (12 s)
  // Serial: 30+10+6+4+4+5+4+15+5+5+10+30+10+4+4+5+12+2 = 165 s. Parallel critical path:
  // 30, max(10, 6+4) -> 40, +5 +4 +15 +5 -> 69, max(5, 10) -> 79, +30 -> 109,
  // max(10, 4) -> 119, +5 +12 +2 -> 138 s.
  EXPECT_EQ(r.serial_makespan, 165);
  EXPECT_EQ(r.makespan, 138);
}

}  // namespace
}  // namespace sc
