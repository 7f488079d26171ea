#include "plan/ipc_writer.hpp"

#include <fmt/format.h>

#include <cctype>
#include <string_view>
#include <vector>

#include "plan/check.hpp"
#include "plan/plan_text.hpp"
#include "support/diagnostic.hpp"

namespace sc::plan {

namespace {

bool is_internal(const Action& action) { return action.name.rfind("!!", 0) == 0; }

class IpcWriter {
 public:
  IpcWriter(const Plan& plan, const IpcOptions& options)
      : plan_(plan), options_(options), action_id_(plan.actions.size(), -1),
        task_id_(plan.tree.size(), -1) {}

  std::string write() {
    int next = 0;
    for (size_t i = 0; i < plan_.actions.size(); ++i)
      if (!(options_.drop_internal_operators && is_internal(plan_.actions[i]))) action_id_[i] = next++;
    std::vector<int> roots;
    for (size_t i = 0; i < plan_.tree.size(); ++i)
      if (plan_.tree[i].parent == -1) roots.push_back(static_cast<int>(i));
    for (int root : roots) number_compounds(root, next);

    std::string out = "==>\n";
    for (size_t i = 0; i < plan_.actions.size(); ++i) {
      if (action_id_[i] < 0) continue;
      const Action& action = plan_.actions[i];
      out += fmt::format("{} {}\n", action_id_[i], spell(call_text(bare_name(action.name), action.args)));
    }
    out += "root" + id_list(roots) + "\n";
    for (int node : compound_order_) {
      const TaskNode& task = plan_.tree[node];
      if (task.method.empty())
        throw Error(fmt::format("compound task {} ({}) has no method name, which the IPC plan format needs",
                                node, call_text(task.name, task.args)));
      out += fmt::format("{} {} -> {}{}\n", task_id_[node], spell(call_text(task.name, task.args)),
                         spell(task.method), id_list(task.children));
    }
    out += "<==\n";
    return out;
  }

 private:
  static std::string_view bare_name(std::string_view name) {
    while (!name.empty() && name.front() == '!') name.remove_prefix(1);
    return name;
  }

  [[nodiscard]] std::string spell(std::string text) const {
    if (options_.lowercase)
      for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
  }

  // Pre-order numbering of compound tasks (iterative: trees of deep recursions exist).
  void number_compounds(int root, int& next) {
    std::vector<int> stack{root};
    while (!stack.empty()) {
      int node = stack.back();
      stack.pop_back();
      const TaskNode& task = plan_.tree[node];
      if (task.action >= 0) continue;
      task_id_[node] = next++;
      compound_order_.push_back(node);
      for (auto it = task.children.rbegin(); it != task.children.rend(); ++it) stack.push_back(*it);
    }
  }

  // " id id ..." of tree nodes; dropped internal actions are left out.
  [[nodiscard]] std::string id_list(const std::vector<int>& nodes) const {
    std::string out;
    for (int node : nodes) {
      int action = plan_.tree[node].action;
      int id = action >= 0 ? action_id_[action] : task_id_[node];
      if (id < 0) continue;
      out += ' ';
      out += std::to_string(id);
    }
    return out;
  }

  const Plan& plan_;
  const IpcOptions& options_;
  std::vector<int> action_id_;
  std::vector<int> task_id_;
  std::vector<int> compound_order_;
};

}  // namespace

std::string ipc_plan(const Plan& plan, const IpcOptions& options) {
  check_plan(plan);
  return IpcWriter(plan, options).write();
}

}  // namespace sc::plan
