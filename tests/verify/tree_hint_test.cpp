// The plan's decomposition tree as the verifier's hint (docs/validate.md, "The plan's tree as
// a hint"): it only orders the search's choices, so a plan checks in few nodes where the
// unhinted search takes many, and any tree (CHIMP's own, one that lies about which goal a
// step serves, none at all) gives the verdict of the check without a hint.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "plan/json_writer.hpp"
#include "plan/plan_file.hpp"
#include "tests/verify/race_cases.hpp"
#include "tests/verify/verify_cli.hpp"

namespace sc::test {
namespace {

namespace fs = std::filesystem;

bool has(const ToolRun& r, const std::string& text) { return r.out.find(text) != std::string::npos; }

// The search nodes `--stats` printed, -1 if none. Read by hand, not with std::regex: GCC 12's
// regex trips -Wmaybe-uninitialized (an error here) in the ASan+UBSan build.
long nodes_of(const ToolRun& r) {
  const std::string label = "search nodes: ";
  const size_t at = r.out.find(label);
  if (at == std::string::npos) return -1;
  const size_t digits = at + label.size();
  size_t end = digits;
  while (end < r.out.size() && r.out[end] >= '0' && r.out[end] <= '9') ++end;
  return end == digits ? -1 : std::stol(r.out.substr(digits, end - digits));
}

ToolRun validate(const RaceCase& c, const std::string& plan, const std::string& node_limit, bool hint) {
  std::vector<std::string> args{kRace + "/shop2_domain.lisp", c.problem, plan, "--node-limit", node_limit, "--stats"};
  if (!hint) args.push_back("--no-hint");
  return run_shopchimp("validate", args);
}

// race-g8-s3's 149-step plan: about two nodes a step with CHIMP's tree; without it the
// assignments of the generic steps (postures, empty drives) to the eight open goals are
// still undecided after 30 s (docs/validate.md), far past 100 000 nodes.
TEST(TreeHint, GeneratedEightGoalPlanChecksInFewNodes) {
  if (!fs::exists(kRace + "/shop2_domain.lisp")) GTEST_SKIP() << "no " << kRace;
  const RaceCase c = race_case(8, 3);
  const ToolRun hinted = validate(c, c.plan, "2000", true);
  EXPECT_EQ(hinted.code, 0) << hinted.out;
  EXPECT_TRUE(has(hinted, "valid: a decomposition of the problem's tasks, 149 steps")) << hinted.out;
  EXPECT_LT(nodes_of(hinted), 2000) << hinted.out;
  const ToolRun unhinted = validate(c, c.plan, "100000", false);
  EXPECT_EQ(unhinted.code, 3) << unhinted.out;  // the node limit
}

// Trees that lie: each goal's subtree claims the next goal's object, or every step claims
// the branch of a step seven places on.
plan::Plan rotated_goals(plan::Plan p) {
  std::vector<int> roots;
  for (size_t i = 0; i < p.tree.size(); ++i)
    if (p.tree[i].parent < 0) roots.push_back(static_cast<int>(i));
  std::vector<std::vector<std::string>> args;
  for (int r : roots) args.push_back(p.tree[static_cast<size_t>(r)].args);
  std::rotate(args.begin(), args.begin() + 1, args.end());
  for (size_t k = 0; k < roots.size(); ++k) p.tree[static_cast<size_t>(roots[k])].args = args[k];
  return p;
}

plan::Plan shifted_branches(plan::Plan p) {
  std::vector<int> tasks;
  for (const plan::Action& a : p.actions) tasks.push_back(a.task);
  for (size_t i = 0; i < p.actions.size(); ++i) {
    p.actions[i].task = tasks[(i + 7) % tasks.size()];
    if (p.actions[i].task >= 0) p.tree[static_cast<size_t>(p.actions[i].task)].action = static_cast<int>(i);
  }
  return p;
}

plan::Plan without_tree(plan::Plan p) {
  p.tree.clear();
  for (plan::Action& a : p.actions) a.task = -1;
  return p;
}

TEST(TreeHint, AnyTreeGivesTheVerdictOfTheUnhintedCheck) {
  if (!fs::exists(kRace + "/shop2_domain.lisp")) GTEST_SKIP() << "no " << kRace;
  const RaceCase c = race_case(6, 1);
  const plan::Plan original = plan::load_plan_file(c.plan);
  const std::vector<int> steps = real_steps(original);
  ASSERT_GT(steps.size(), 60u);

  struct Mutation {
    std::string name;
    plan::Plan plan;
    int expected;  // exit code of the unhinted check
  };
  std::vector<Mutation> plans{{"valid", original, 0}};
  {
    plan::Plan p = original;  // the last step dropped: the tasks need it
    p.actions.erase(p.actions.begin() + steps.back());
    for (plan::TaskNode& n : p.tree)
      if (n.action > steps.back()) --n.action;
      else if (n.action == steps.back()) n.action = -1;
    for (auto& [a, b] : p.precedences) {
      if (a == steps.back() || b == steps.back()) a = b = -1;
      a -= a > steps.back() ? 1 : 0;
      b -= b > steps.back() ? 1 : 0;
    }
    std::erase_if(p.precedences, [](const auto& e) { return e.first < 0; });
    plans.push_back({"truncated", p, 1});
  }
  {
    plan::Plan p = original;  // two neighbouring steps of different operators swapped
    size_t k = steps.size() / 2;
    while (p.actions[static_cast<size_t>(steps[k])].name == p.actions[static_cast<size_t>(steps[k + 1])].name) ++k;
    plan::Action& a = p.actions[static_cast<size_t>(steps[k])];
    plan::Action& b = p.actions[static_cast<size_t>(steps[k + 1])];
    std::swap(a.name, b.name);
    std::swap(a.args, b.args);
    plans.push_back({"reordered", p, 1});
  }
  {
    plan::Plan p = original;  // a drive to another area the problem names
    auto it = std::find_if(steps.begin() + static_cast<long>(steps.size() / 2), steps.end(),
                           [&](int i) { return p.actions[static_cast<size_t>(i)].name == "!MOVE_BASE"; });
    ASSERT_NE(it, steps.end());
    std::string& area = p.actions[static_cast<size_t>(*it)].args.at(0);
    area = area == "PREMANIPULATIONAREAEASTTABLE2" ? "PREMANIPULATIONAREAWESTTABLE2" : "PREMANIPULATIONAREAEASTTABLE2";
    plans.push_back({"wrong argument", p, 1});
  }
  for (const Mutation& m : plans) {
    const std::string base = m.name.substr(0, m.name.find(' '));
    const ToolRun plain = validate(c, write_file(c.dir, base + ".json", plan::plan_json(m.plan)), "300000", false);
    EXPECT_EQ(plain.code, m.expected) << m.name << "\n" << plain.out;
    const std::vector<std::pair<std::string, plan::Plan>> trees{
        {"own", m.plan}, {"rotated", rotated_goals(m.plan)}, {"shifted", shifted_branches(m.plan)}, {"none", without_tree(m.plan)}};
    for (const auto& [tree, p] : trees) {
      const ToolRun r = validate(c, write_file(c.dir, base + "-" + tree + ".json", plan::plan_json(p)), "300000", true);
      EXPECT_EQ(r.code, plain.code) << m.name << " plan, " << tree << " tree\n" << r.out;
      // Without a tree there is nothing to order by: the very same search.
      if (tree == "none") {
        EXPECT_EQ(nodes_of(r), nodes_of(plain)) << m.name << "\n" << r.out;
      }
    }
  }
}

// Without ../shared: eight interchangeable ticks (tests/verify/race_verify_test.cpp's
// VerifyMemo), a tree that assigns the steps to the ticks backwards and puts an extra step
// under tick 3. The valid plan stays valid; the one with the extra step is rejected with the
// unhinted check's reason.
TEST(TreeHint, ALyingTreeOnInterchangeableTasks) {
  const int n = 8;
  std::string tasks = "(:unordered";
  plan::Plan p;
  for (int i = 1; i <= n; ++i) {
    tasks += " (tick " + std::to_string(i) + ")";
    plan::TaskNode tick;
    tick.name = "tick";
    tick.args = {std::to_string(n + 1 - i)};
    tick.method = "method 1";
    tick.children = {2 * (i - 1) + 1};
    plan::TaskNode say;
    say.name = "!say";
    say.args = {"x"};
    say.parent = 2 * (i - 1);
    say.action = i - 1;
    p.tree.push_back(tick);
    p.tree.push_back(say);
    plan::Action a;
    a.name = "!say";
    a.args = {"x"};
    a.task = 2 * (i - 1) + 1;
    p.actions.push_back(a);
  }
  tasks += ")";
  const auto dir = test_dir();
  const std::string domain = write_file(dir, "d.lisp", R"((defdomain ticks (
  (:operator (!say ?w) () () ())
  (:method (tick ?i) () ((!say x))))))");
  const std::string problem = write_file(dir, "p.lisp", "(defproblem p ticks () (" + tasks + "))\n");
  auto check = [&](const plan::Plan& plan, const std::string& file, bool hint) {
    std::vector<std::string> args{domain, problem, write_file(dir, file, plan::plan_json(plan)), "--stats", "--node-limit", "5000"};
    if (!hint) args.push_back("--no-hint");
    return run_shopchimp("validate", args);
  };
  for (bool hint : {true, false}) {
    const ToolRun ok = check(p, "ok.json", hint);
    EXPECT_EQ(ok.code, 0) << ok.out;
    EXPECT_EQ(nodes_of(ok), 2 * n + 1) << ok.out;  // a reduction and a step per tick, and the plan
  }
  plan::Plan extra = p;
  plan::Action y;
  y.name = "!say";
  y.args = {"y"};
  y.task = static_cast<int>(extra.tree.size());
  extra.actions.push_back(y);
  plan::TaskNode lie;
  lie.name = "!say";
  lie.args = {"y"};
  lie.parent = 4;  // tick 6's node claims it
  lie.action = n;
  extra.tree[4].children.push_back(y.task);
  extra.tree.push_back(lie);
  for (bool hint : {true, false}) {
    const ToolRun bad = check(extra, "bad.json", hint);
    EXPECT_EQ(bad.code, 1) << bad.out;
    EXPECT_TRUE(has(bad, "the decomposition is complete after 8 steps, before step 9 (!SAY Y)")) << bad.out;
  }
}

}  // namespace
}  // namespace sc::test
