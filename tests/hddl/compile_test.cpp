// The HDDL front end: what the compiled SHOP model holds, and planning it with the engine.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "hddl_text.hpp"
#include "lisp/interpreter.hpp"
#include "lisp/printer.hpp"
#include "shop/engine/planner.hpp"
#include "shop/hddl/compile.hpp"
#include "shop/hddl/plan_vocabulary.hpp"
#include "shop/hddl/state_key.hpp"
#include "support/diagnostic.hpp"

namespace sc::parsers::hddl::test {
namespace {

struct Tiny {
  Domain d;
  Problem p;
  shop::hddl::Compiled model;
  explicit Tiny(const shop::hddl::CompileOptions& o = {}, const char* problem = kProblem) {
    static int n = 0;
    ++n;
    d = read_domain(add_text("compile-domain-" + std::to_string(n) + ".hddl", kDomain));
    p = read_problem(add_text("compile-problem-" + std::to_string(n) + ".hddl", problem), d);
    model = shop::hddl::compile(d, p, o);
  }
};

std::set<std::string> state_atoms(const shop::Problem& p) {
  std::set<std::string> out;
  for (auto a : p.state) out.insert(lisp::print(a));
  return out;
}

TEST(HddlCompile, TypesBecomeStaticAtomsWithAncestors) {
  Tiny t;
  const auto atoms = state_atoms(t.model.problem);
  // Truck is a vehicle, vehicles are Locatable, everything is an object; the constant too.
  EXPECT_TRUE(atoms.count("(%VEHICLE TRUCK)"));
  EXPECT_TRUE(atoms.count("(%LOCATABLE TRUCK)"));
  EXPECT_TRUE(atoms.count("(%OBJECT TRUCK)"));
  EXPECT_FALSE(atoms.count("(%LOCATION TRUCK)"));
  EXPECT_TRUE(atoms.count("(%LOCATION DEPOT)"));
  EXPECT_TRUE(atoms.count("(%LOCATABLE P2)"));
  EXPECT_TRUE(atoms.count("(ROAD DEPOT A)"));
  // 6 init atoms; types: p1, p2: 3 each; truck 3; a b c depot: 2 each.
  EXPECT_EQ(t.model.problem.state.size(), 6u + 9u + 8u);
}

TEST(HddlCompile, MethodsKeepDomainNamesAndOrder) {
  Tiny t;
  // The four HDDL methods in declaration order, then the synthetic root (no HDDL spelling).
  ASSERT_EQ(t.model.domain.methods.size(), 5u);
  std::vector<std::string> branches;
  for (size_t i = 0; i < 4; ++i) branches.push_back(t.model.spelling.at(t.model.domain.methods[i].branches[0].name.as_symbol()));
  EXPECT_EQ(branches[0], "m-deliver");
  EXPECT_EQ(branches[3], "m-drive-via");
  EXPECT_EQ(lisp::print(t.model.domain.methods[4].head), "(%ROOT)");
}

TEST(HddlCompile, PullUpAndTypeOrderInMethodPreconditions) {
  Tiny t;
  // m-drive's ?l1 is bound by the pulled-up (AT ?V ?L1) of drive before its type is checked;
  // the task's own variables are type-checked first.
  const std::string pre = lisp::print(t.model.domain.methods[2].branches[0].precondition);
  EXPECT_NE(pre.find("(%VEHICLE ?V) (%LOCATION ?L2) (AT ?V ?L1) (%LOCATION ?L1)"), std::string::npos) << pre;
  shop::hddl::CompileOptions plain;
  plain.pull_up = false;
  Tiny u(plain);
  const std::string bare = lisp::print(u.model.domain.methods[2].branches[0].precondition);
  EXPECT_EQ(bare.find("(AT ?V ?L1)"), std::string::npos) << bare;
  EXPECT_NE(bare.find("(%LOCATION ?L1)"), std::string::npos) << bare;
}

TEST(HddlCompile, InvariantPullUpTakesOnlyAtomsNoEarlierActionCanChange) {
  auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  Tiny t;
  // m-deliver: get-to, pick, get-to, drop. pick's (at ?p ?l) joins (as (AT ?P ?L1), beside
  // the method's own): before pick only drive runs, and drive moves vehicles, not packages.
  // pick's (at ?v ?l) does not (drive changes a vehicle's at), nor drop's (in ?p ?v) (pick
  // changes in), nor anything of the second get-to's actions.
  const std::string pre = lisp::print(t.model.domain.methods[0].branches[0].precondition);
  EXPECT_EQ(count(pre, "(AT ?P ?L1)"), 2u) << pre;
  EXPECT_EQ(count(pre, "(AT ?V ?L1)"), 0u) << pre;
  EXPECT_EQ(count(pre, "(IN "), 0u) << pre;
  shop::hddl::CompileOptions plain;
  plain.pull_up = false;
  Tiny u(plain);
  EXPECT_EQ(count(lisp::print(u.model.domain.methods[0].branches[0].precondition), "(AT ?P ?L1)"), 1u);
}

TEST(HddlCompile, CycleAvoidanceMarksRecursiveMethodsWithTheStateKey) {
  Tiny t;
  // get-to recurs through m-drive-via; the method keys the instance with the state's
  // fingerprint and brackets its subtasks with the path mark; as a left recursion it also
  // records the instance in the failure memo (method 3, the path's progress) and erases
  // the record when its subtasks are done.
  const std::string via = lisp::print(t.model.domain.methods[3].branches[0].task_list);
  EXPECT_EQ(via,
            "((!!%ENTER-GET-TO ?V ?L3 ?%KEY) (GET-TO ?V ?L2) (!DRIVE ?V ?L2 ?L3) (!!%LEAVE-GET-TO ?V ?L3 ?%KEY) "
            "(!!%DONE-GET-TO 3 ?V ?L3 ?%KEY ?%AT))");
  EXPECT_EQ(lisp::print(t.model.domain.methods[3].branches[0].precondition)
                .rfind("(AND (ASSIGN ?%KEY (%STATE-KEY)) (NOT (%ON-PATH-GET-TO ?V ?L3 ?%KEY)) (ASSIGN ?%AT (%PROGRESS)) "
                       "(CALL %VISIT 3 '?V '?L3 '?%KEY '?%AT)",
                       0),
            0u)
      << lisp::print(t.model.domain.methods[3].branches[0].precondition);
  shop::hddl::CompileOptions marks_only;
  marks_only.failure_memo = false;
  Tiny u(marks_only);
  EXPECT_EQ(lisp::print(u.model.domain.methods[3].branches[0].task_list),
            "((!!%ENTER-GET-TO ?V ?L3 ?%KEY) (GET-TO ?V ?L2) (!DRIVE ?V ?L2 ?L3) (!!%LEAVE-GET-TO ?V ?L3 ?%KEY))");
  // m-there and m-drive cannot lead back to get-to; deliver is not recursive.
  for (size_t i : {0, 1, 2}) {
    EXPECT_EQ(lisp::print(t.model.domain.methods[i].branches[0].precondition).find("%KEY"), std::string::npos) << i;
    EXPECT_EQ(lisp::print(t.model.domain.methods[i].branches[0].task_list).find("%"), std::string::npos) << i;
  }
}

// An independent replay of the tiny domain's actions (strings, not the engine).
struct TinyWorld {
  std::set<std::pair<std::string, std::string>> road, at, in;
  std::set<std::string> visited;
  bool apply(const plan::Action& a, std::string& why) {
    const auto& x = a.args;
    if (a.name == "drive") {
      if (!at.count({x[0], x[1]}) || !(road.count({x[1], x[2]}) || road.count({x[2], x[1]}))) return why = "drive", false;
      at.erase({x[0], x[1]});
      at.insert({x[0], x[2]});
      visited.insert(x[2]);
      return true;
    }
    if (a.name == "pick") {
      if (!at.count({x[0], x[1]}) || !at.count({x[2], x[1]})) return why = "pick", false;
      for (const auto& i : in)
        if (i.second == x[0]) return why = "pick: vehicle not empty", false;
      at.erase({x[2], x[1]});
      in.insert({x[2], x[0]});
      return true;
    }
    if (a.name == "drop") {
      if (!at.count({x[0], x[1]}) || !in.count({x[2], x[0]})) return why = "drop", false;
      in.erase({x[2], x[0]});
      at.insert({x[2], x[1]});
      return true;
    }
    return why = "unknown action " + a.name, false;
  }
};

TEST(HddlCompile, PlansTheTinyProblemValidly) {
  Tiny t;
  lisp::Interpreter interpreter;
  auto evaluator = shop::hddl::make_evaluator(interpreter);
  shop::Planner planner(t.model.domain, *evaluator);
  shop::PlanOptions options;
  options.record_tree = true;
  options.limits.nodes = 200000;
  const auto result = planner.plan(t.model.problem, options);
  ASSERT_EQ(result.plans.size(), 1u);
  const plan::Plan p = shop::hddl::hddl_plan(result.plans[0], t.model);
  TinyWorld w;
  w.road = {{"depot", "a"}, {"a", "b"}, {"b", "c"}};
  w.at = {{"p1", "a"}, {"p2", "b"}, {"Truck", "depot"}};
  std::string why;
  for (const auto& a : p.actions) ASSERT_TRUE(w.apply(a, why)) << why;
  EXPECT_TRUE(w.at.count({"p1", "c"}));
  EXPECT_FALSE(w.in.count({"p2", "Truck"}));
  // 9 actions is the shortest plan: 5 for p1 (depot-a, pick, a-b, b-c, drop), 4 for p2.
  EXPECT_GE(p.actions.size(), 9u);
  // The tree: two roots (the deliveries), method names as written, no synthetic parts.
  int roots = 0;
  for (const auto& n : p.tree) {
    if (n.parent == -1) {
      ++roots;
      EXPECT_EQ(n.name, "deliver");
      EXPECT_EQ(n.method, "m-deliver");
    }
    EXPECT_EQ(n.name.find('%'), std::string::npos);
    EXPECT_EQ(n.name.find('!'), std::string::npos);
  }
  EXPECT_EQ(roots, 2);
}

TEST(HddlCompile, WithoutCycleAvoidanceTheLeftRecursionLoops) {
  shop::hddl::CompileOptions plain;
  plain.cycle_avoidance = false;
  plain.pull_up = false;  // with it, the first choices happen to avoid the loop on this problem
  plain.deferred_binding = false;  // so does choosing the truck's target inside get-to
  Tiny t(plain);
  lisp::Interpreter interpreter;
  auto evaluator = shop::hddl::make_evaluator(interpreter);
  shop::Planner planner(t.model.domain, *evaluator);
  shop::PlanOptions options;
  // The descent never finishes a node, so the time and memory limits are what stop it.
  options.limits.time_seconds = 2;
  options.limits.memory_mb = 500;
  EXPECT_THROW((void)planner.plan(t.model.problem, options), LimitReached);
}

TEST(HddlCompile, UnreachableGoalMeansNoPlan) {
  // p2 must end in truck-free state at a, but the goal also wants p1 at a: deliver p1 c contradicts it.
  const char* problem = R"((define (problem tiny-2) (:domain tiny-transport)
  (:objects p1 p2 - package Truck - vehicle a b c - location)
  (:htn :ordered-subtasks (deliver p1 c))
  (:init (road depot a) (road a b) (road b c) (at p1 a) (at p2 b) (at truck depot))
  (:goal (at p1 a))))";
  Tiny t({}, problem);
  lisp::Interpreter interpreter;
  auto evaluator = shop::hddl::make_evaluator(interpreter);
  shop::Planner planner(t.model.domain, *evaluator);
  shop::PlanOptions options;
  options.limits.nodes = 200000;
  EXPECT_TRUE(planner.plan(t.model.problem, options).plans.empty());
}

}  // namespace
}  // namespace sc::parsers::hddl::test
