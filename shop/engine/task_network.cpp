#include "shop/engine/task_network.hpp"

namespace sc::shop::engine {

uint32_t TaskNetwork::add_task(TaskInst t) {
  tasks.push_back(t);
  return static_cast<uint32_t>(tasks.size() - 1);
}

uint32_t TaskNetwork::task_node(uint32_t task) {
  nodes.push_back(TaskNode{TaskNode::Task, 0, 0, task});
  return static_cast<uint32_t>(nodes.size() - 1);
}

uint32_t TaskNetwork::container(TaskNode::Kind kind, const uint32_t* children, uint32_t n) {
  if (n == 1) return children[0];
  auto at = static_cast<uint32_t>(kids.size());
  kids.insert(kids.end(), children, children + n);
  nodes.push_back(TaskNode{kind, at, n, 0});
  return static_cast<uint32_t>(nodes.size() - 1);
}

void TaskNetwork::top_tasks(uint32_t node, std::vector<uint32_t>& out) const {
  if (node == kEmpty) return;
  const TaskNode& n = nodes[node];
  switch (n.kind) {
    case TaskNode::Task:
      out.push_back(node);
      return;
    case TaskNode::Ordered:
      if (n.nkids > 0) top_tasks(kids[n.kids], out);
      return;
    case TaskNode::Unordered:
      for (uint32_t i = 0; i < n.nkids; ++i) top_tasks(kids[n.kids + i], out);
      return;
  }
}

bool TaskNetwork::same_task(uint32_t node_a, uint32_t node_b) const {
  if (node_a == node_b) return true;
  const TaskInst& a = tasks[nodes[node_a].task];
  const TaskInst& b = tasks[nodes[node_b].task];
  if (a.name != b.name || a.immediate != b.immediate || a.nargs != b.nargs) return false;
  for (uint32_t i = 0; i < a.nargs; ++i) {
    if (!same_datum(args[a.args + i], args[b.args + i])) return false;
  }
  return true;
}

// The first occurrence of the task, searching as SHOP3 does: every child of an :unordered
// node, only the first child of an :ordered node.
bool TaskNetwork::find_path(uint32_t node, uint32_t task_node, std::vector<Step>& path) const {
  const TaskNode& n = nodes[node];
  if (n.kind == TaskNode::Task) return same_task(node, task_node);
  uint32_t limit = n.kind == TaskNode::Ordered ? std::min<uint32_t>(n.nkids, 1) : n.nkids;
  for (uint32_t i = 0; i < limit; ++i) {
    path.push_back({node, i});
    if (find_path(kids[n.kids + i], task_node, path)) return true;
    path.pop_back();
  }
  return false;
}

uint32_t TaskNetwork::with_child(uint32_t node, uint32_t child, uint32_t replacement) {
  const TaskNode n = nodes[node];
  std::vector<uint32_t>& children = children_;
  children.clear();
  for (uint32_t i = 0; i < n.nkids; ++i) {
    if (i != child) children.push_back(kids[n.kids + i]);
    else if (replacement != kEmpty) children.push_back(replacement);
  }
  if (children.empty()) return kEmpty;
  return container(n.kind, children);
}

TaskNetwork::Slice TaskNetwork::agenda_without(Slice old, uint32_t task_node) {
  Slice out{static_cast<uint32_t>(agenda.size()), 0};
  bool removed = false;
  for (uint32_t i = 0; i < old.n; ++i) {
    uint32_t t = agenda[old.at + i];
    if (!removed && same_task(t, task_node)) {
      removed = true;
      continue;
    }
    agenda.push_back(t);
    ++out.n;
  }
  return out;
}

uint32_t TaskNetwork::replace(uint32_t root, uint32_t task_node, uint32_t reduction, Slice old, Slice& out) {
  out = agenda_without(old, task_node);
  size_t before = agenda.size();
  top_tasks(reduction, agenda);
  out.n += static_cast<uint32_t>(agenda.size() - before);
  std::vector<Step>& path = path_;
  path.clear();
  if (root == kEmpty || !find_path(root, task_node, path)) return root;
  uint32_t node = reduction;
  for (size_t i = path.size(); i-- > 0;) node = with_child(path[i].node, path[i].child, node);
  return node;
}

uint32_t TaskNetwork::remove(uint32_t root, uint32_t task_node, Slice old, Slice& out) {
  out = agenda_without(old, task_node);
  std::vector<Step>& path = path_;
  path.clear();
  if (root == kEmpty || !find_path(root, task_node, path)) return root;
  // find-next-main-list: climb while the container holds only the finished part; an
  // :ordered container with more elements enables the top tasks of its next element.
  size_t before = agenda.size();
  for (size_t i = path.size(); i-- > 0;) {
    const TaskNode& n = nodes[path[i].node];
    if (n.nkids <= 1) continue;
    if (n.kind == TaskNode::Ordered) top_tasks(kids[n.kids + 1], agenda);
    break;
  }
  out.n += static_cast<uint32_t>(agenda.size() - before);
  uint32_t node = kEmpty;
  for (size_t i = path.size(); i-- > 0;) node = with_child(path[i].node, path[i].child, node);
  return node;
}

}  // namespace sc::shop::engine
