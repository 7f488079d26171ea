#include "shop/engine/task_network.hpp"

namespace sc::shop::engine {

uint32_t TaskNetwork::add_task(TaskInst t) {
  tasks.push_back(t);
  return static_cast<uint32_t>(tasks.size() - 1);
}

uint32_t TaskNetwork::task_node(uint32_t task) {
  nodes.push_back(TaskNode{TaskNode::Task, 0, 0, task});
  container_of_.push_back(kEmpty);
  return static_cast<uint32_t>(nodes.size() - 1);
}

uint32_t TaskNetwork::container(TaskNode::Kind kind, const uint32_t* children, uint32_t n) {
  if (n == 1) return children[0];
  auto at = static_cast<uint32_t>(kids.size());
  kids.insert(kids.end(), children, children + n);
  nodes.push_back(TaskNode{kind, at, n, 0});
  container_of_.push_back(kEmpty);
  const auto node = static_cast<uint32_t>(nodes.size() - 1);
  // The children are fresh (instantiate builds them bottom up), so no move is trailed.
  for (uint32_t i = 0; i < n; ++i) container_of_[children[i]] = node;
  return node;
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
uint32_t TaskNetwork::find_first(uint32_t node, uint32_t task_node) {
  if ((++visited_ & 1023u) == 0 && guard_ != nullptr) guard_->poll();
  const TaskNode& n = nodes[node];
  if (n.kind == TaskNode::Task) return same_task(node, task_node) ? node : kEmpty;
  uint32_t limit = n.kind == TaskNode::Ordered ? std::min<uint32_t>(n.nkids, 1) : n.nkids;
  for (uint32_t i = 0; i < limit; ++i) {
    const uint32_t found = find_first(kids[n.kids + i], task_node);
    if (found != kEmpty) return found;
  }
  return kEmpty;
}

TaskNetwork::Step TaskNetwork::step_of(uint32_t node) const {
  const uint32_t c = container_of_[node];
  if (c == kEmpty) return {kEmpty, 0};
  const TaskNode& n = nodes[c];
  uint32_t i = 0;
  while (kids[n.kids + i] != node) ++i;
  return {c, i};
}

void TaskNetwork::set_container(uint32_t node, uint32_t container) {
  moves_.push_back({node, container_of_[node]});
  container_of_[node] = container;
}

void TaskNetwork::place(uint32_t node, uint32_t child, uint32_t kid) {
  const uint32_t slot = nodes[node].kids + child;
  kid_edits_.push_back({slot, kids[slot]});
  kids[slot] = kid;
  set_container(kid, node);
}

void TaskNetwork::drop_child(uint32_t node, uint32_t child) {
  node_edits_.push_back({node, nodes[node]});
  TaskNode& n = nodes[node];
  if (child == 0) {
    ++n.kids;  // the usual case: an :ordered container's first element is done
  } else if (child + 1 < n.nkids) {
    // A middle child of an :unordered container: the others in a new slice, in order.
    auto at = static_cast<uint32_t>(kids.size());
    for (uint32_t i = 0; i < n.nkids; ++i) {
      if (i != child) kids.push_back(kids[n.kids + i]);
    }
    n.kids = at;
  }
  --n.nkids;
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
  const uint32_t task = root == kEmpty ? kEmpty : find_first(root, task_node);
  out = agenda_without(old, task_node);
  size_t before = agenda.size();
  top_tasks(reduction, agenda);
  out.n += static_cast<uint32_t>(agenda.size() - before);
  if (task == kEmpty) return root;
  // Every container keeps its number of children, so only the task's slot changes.
  const Step s = step_of(task);
  if (s.node == kEmpty) return reduction;
  place(s.node, s.child, reduction);
  return root;
}

uint32_t TaskNetwork::remove(uint32_t root, uint32_t task_node, Slice old, Slice& out) {
  const uint32_t task = root == kEmpty ? kEmpty : find_first(root, task_node);
  out = agenda_without(old, task_node);
  if (task == kEmpty) return root;
  // find-next-main-list: climb while the container holds only the finished part; an
  // :ordered container with more elements enables the top tasks of its next element.
  size_t before = agenda.size();
  for (uint32_t c = container_of_[task]; c != kEmpty; c = container_of_[c]) {
    const TaskNode& n = nodes[c];
    if (n.nkids <= 1) continue;
    if (n.kind == TaskNode::Ordered) top_tasks(kids[n.kids + 1], agenda);
    break;
  }
  out.n += static_cast<uint32_t>(agenda.size() - before);
  // Drop the task from its container, climbing while a container is left empty; a container
  // left with one child is replaced by that child in its own container's slot (collapse).
  for (uint32_t node = task;;) {
    const Step s = step_of(node);
    if (s.node == kEmpty) return kEmpty;  // the whole tree is done
    const TaskNode n = nodes[s.node];
    if (n.nkids > 2) {
      drop_child(s.node, s.child);
      return root;
    }
    if (n.nkids == 2) {
      const uint32_t other = kids[n.kids + (s.child == 0 ? 1 : 0)];
      const Step up = step_of(s.node);
      if (up.node == kEmpty) {
        set_container(other, kEmpty);
        return other;
      }
      place(up.node, up.child, other);
      return root;
    }
    node = s.node;
  }
}

}  // namespace sc::shop::engine
