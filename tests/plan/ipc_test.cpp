#include <gtest/gtest.h>

#include <filesystem>

#include "plan/ipc_reader.hpp"
#include "plan/ipc_writer.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"
#include "test_support.hpp"

namespace sc::plan {
namespace {

// The hierarchy as nested text, independent of how tasks are numbered. Iterative: some
// oracle trees (Towers) are thousands of levels deep.
std::string subtree_text(const Plan& plan, int root) {
  std::string text;
  std::vector<std::pair<int, size_t>> stack{{root, 0}};  // node, next child
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    const TaskNode& task = plan.tree[node];
    if (task.action >= 0) {
      text += " " + call_text(plan.actions[task.action].name, plan.actions[task.action].args);
      stack.pop_back();
      continue;
    }
    if (next == 0) text += " (" + call_text(task.name, task.args) + " -> " + task.method;
    if (next < task.children.size()) {
      int child = task.children[next++];
      stack.emplace_back(child, 0);
    } else {
      text += ")";
      stack.pop_back();
    }
  }
  return text.substr(1);
}

std::string canonical(const Plan& plan) {
  std::string text;
  for (const auto& action : plan.actions) text += call_text(action.name, action.args) + "\n";
  for (size_t i = 0; i < plan.tree.size(); ++i)
    if (plan.tree[i].parent == -1) text += "root " + subtree_text(plan, static_cast<int>(i)) + "\n";
  return text;
}

Plan shop_like_plan() {
  // deliver(PKG) -> m-deliver: !!mark, !PICK PKG, carry(PKG) -> m-carry: !MOVE A B
  Plan plan;
  plan.actions = {test::make_action("!!MARK"), test::make_action("!PICK", {"PKG"}),
                  test::make_action("!MOVE", {"A", "B"})};
  plan.tree = {TaskNode{"DELIVER", {"PKG"}, "M-DELIVER", -1, {1, 2, 3}, -1},
               TaskNode{"!!MARK", {}, "", 0, {}, 0},
               TaskNode{"!PICK", {"PKG"}, "", 0, {}, 1},
               TaskNode{"CARRY", {"PKG"}, "M-CARRY", 0, {4}, -1},
               TaskNode{"!MOVE", {"A", "B"}, "", 3, {}, 2}};
  for (size_t i = 0; i < plan.tree.size(); ++i)
    if (plan.tree[i].action >= 0) plan.actions[plan.tree[i].action].task = static_cast<int>(i);
  return plan;
}

TEST(IpcWriter, WritesNumberedActionsRootAndMethods) {
  EXPECT_EQ(ipc_plan(shop_like_plan()),
            "==>\n"
            "0 PICK PKG\n"
            "1 MOVE A B\n"
            "root 2\n"
            "2 DELIVER PKG -> M-DELIVER 0 3\n"
            "3 CARRY PKG -> M-CARRY 1\n"
            "<==\n");
  IpcOptions keep;
  keep.drop_internal_operators = false;
  keep.lowercase = true;
  EXPECT_EQ(ipc_plan(shop_like_plan(), keep),
            "==>\n"
            "0 mark\n"
            "1 pick pkg\n"
            "2 move a b\n"
            "root 3\n"
            "3 deliver pkg -> m-deliver 0 1 4\n"
            "4 carry pkg -> m-carry 2\n"
            "<==\n");
}

TEST(IpcWriter, NeedsMethodNames) {
  Plan plan = shop_like_plan();
  plan.tree[3].method.clear();
  EXPECT_THROW(ipc_plan(plan), Error);
}

TEST(IpcReader, ReadsTheVerifiedDepotsPlan) {
  std::string path = test::shared_dir() + "/oracle/ipc/Depots/plans/p01.shop3.plan";
  if (!test::exists(path)) GTEST_SKIP() << "no oracle data at " << path;
  Plan plan = load_ipc_plan(path);
  ASSERT_EQ(plan.actions.size(), 15u);
  EXPECT_EQ(call_text(plan.actions[0].name, plan.actions[0].args), "drive truck0 distributor1 depot0");
  EXPECT_EQ(canonical(plan).substr(canonical(plan).find("root")),
            "root (do_put_on crate1 pallet1 -> m3_do_put_on"
            " (do_load_truck crate1 pallet0 depot0 truck0 -> m10_do_load_truck"
            " (do_get_truck truck0 depot0 -> m7_do_get_truck drive truck0 distributor1 depot0)"
            " (do_clear crate1 depot0 -> m4_do_clear nop)"
            " lift hoist0 crate1 pallet0 depot0 load hoist0 crate1 truck0 depot0)"
            " drive truck0 depot0 distributor0"
            " (do_unload_truck crate1 pallet1 distributor0 truck0 -> m11_do_unload_truck"
            " (do_clear pallet1 distributor0 -> m5_do_clear (do_clear crate0 distributor0 -> m4_do_clear nop)"
            " lift hoist1 crate0 pallet1 distributor0"
            " (do_get_truck truck0 distributor0 -> m6_do_get_truck nop)"
            " load hoist1 crate0 truck0 distributor0)"
            " unload hoist1 crate1 truck0 distributor0 drop hoist1 crate1 pallet1 distributor0))\n"
            "root (do_put_on crate0 pallet2 -> m2_do_put_on"
            " (do_get_truck truck0 distributor1 -> m7_do_get_truck drive truck0 distributor0 distributor1)"
            " (do_clear pallet2 distributor1 -> m4_do_clear nop)"
            " unload hoist2 crate0 truck0 distributor1 drop hoist2 crate0 pallet2 distributor1)\n");
}

// Every verified IPC plan of the oracle survives writing and reading back unchanged in
// structure, and the written text has one line per action and per compound task.
TEST(IpcWriter, RoundTripsEveryOraclePlan) {
  std::string root = test::shared_dir() + "/oracle/ipc";
  if (!test::exists(root)) GTEST_SKIP() << "no oracle data at " << root;
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.path().extension() == ".plan") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_GT(paths.size(), 100u);
  IpcOptions verbatim;
  verbatim.drop_internal_operators = false;
  for (const auto& path : paths) {
    Plan original = load_ipc_plan(path);
    std::string written = ipc_plan(original, verbatim);
    Plan again = read_ipc_plan(test::add_source(path + " (rewritten)", written));
    ASSERT_EQ(canonical(again), canonical(original)) << path;
    size_t compounds = 0;
    for (const auto& node : original.tree) compounds += node.action < 0 ? 1 : 0;
    EXPECT_EQ(test::count(written, "\n"), original.actions.size() + compounds + 3) << path;
  }
}

TEST(IpcReader, KeepsTheOrderOfTheRootLine) {
  Plan plan = read_ipc_plan(test::add_source("roots.ipc", "==>\n0 a\n1 b\nroot 3 2\n2 t -> m 0\n3 u -> n 1\n<==\n"));
  EXPECT_EQ(canonical(plan), "a\nb\nroot (u -> n b)\nroot (t -> m a)\n");
  EXPECT_EQ(ipc_plan(plan), "==>\n0 a\n1 b\nroot 2 3\n2 u -> n 1\n3 t -> m 0\n<==\n");
}

TEST(IpcReader, ReportsMalformedPlans) {
  auto error_of = [](const std::string& text) {
    try {
      read_ipc_plan(test::add_source("bad.ipc", text));
    } catch (const Error& e) {
      return e.render();
    }
    return std::string();
  };
  EXPECT_EQ(error_of("0 a\n"), "bad.ipc:1:1: error: expected an IPC plan starting with a line '==>'");
  EXPECT_EQ(error_of("==>\n0 a\nroot 0\n"), "bad.ipc:4:1: error: expected the line '<==' that ends the IPC plan");
  EXPECT_EQ(error_of("==>\nx a\nroot\n<==\n"),
            "bad.ipc:2:1: error: expected a task id (a non-negative integer), found 'x'");
  EXPECT_EQ(error_of("==>\n0 a\nroot 1\n1 t -> m 0 7\n<==\n"), "bad.ipc:4:12: error: task id 7 is not defined");
  EXPECT_EQ(error_of("==>\n0 a\n0 b\nroot\n<==\n"), "bad.ipc:3:1: error: task id 0 is used twice");
  EXPECT_EQ(error_of("==>\n0 a\nroot 1\n1 t m 0\n<==\n"),
            "bad.ipc:4:1: error: expected '<id> <task> <args> -> <method> <child ids>': no '->' on this line");
}

}  // namespace
}  // namespace sc::plan
