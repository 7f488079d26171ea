#pragma once
// The task network of SHOP3's search (docs/shop3-semantics.md §2): a tree of :ordered /
// :unordered nodes and task instances plus the agenda (top-tasks). The search holds one tree
// and edits it in place: a reduction or an executed primitive changes one child slot or one
// container (plus the slots that collapse), and each change goes on a trail that release()
// undoes. Each node knows its container, so an edit climbs from the task only as far as it
// changes the tree. A step thus costs memory for what it changes, not for the path from the
// root: a path copy made memory grow with the square of the depth of a recursion that nests
// (Satellite's do-switching / do-calibration loop). Finding the task still walks down from
// the root (SHOP3 edits the first equal task, which need not be the agenda's entry). Every array is an arena
// truncated when the search backtracks. Single-child containers are collapsed, which is
// invisible to SHOP3's find-next / delete / replace rules and keeps the tree shallow.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "lisp/value.hpp"
#include "shop/engine/bindings.hpp"
#include "shop/engine/ids.hpp"
#include "support/limits.hpp"
#include "support/source.hpp"

namespace sc::shop::engine {

using lisp::SymbolId;
using lisp::Value;

struct TaskInst {
  SymbolId name;
  uint32_t args;   // into TaskNetwork::args
  uint32_t nargs;
  bool immediate;
  TaskId parent;    // task instance whose reduction created this one (none: problem task)
  SourceLoc loc;    // where the task was written (method branch or problem)
};

struct TaskNode {
  enum Kind : uint8_t { Ordered, Unordered, Task };
  Kind kind;
  uint32_t kids;   // into TaskNetwork::kids
  uint32_t nkids;
  uint32_t task;   // Task: index into tasks
};

class TaskNetwork {
 public:
  static constexpr uint32_t kEmpty = ~0u;

  // 32-bit sizes: the search keeps a mark in each level of its recursion (a million levels
  // on Towers pfile_18), and no array reaches 2^32 entries within a memory limit (the
  // search's checkpoint refuses one that does).
  struct Mark {
    uint32_t tasks, args, nodes, kids, agenda, kid_edits, node_edits, moves;
  };
  [[nodiscard]] Mark mark() const {
    return {static_cast<uint32_t>(tasks.size()),      static_cast<uint32_t>(args.size()),
            static_cast<uint32_t>(nodes.size()),      static_cast<uint32_t>(kids.size()),
            static_cast<uint32_t>(agenda.size()),     static_cast<uint32_t>(kid_edits_.size()),
            static_cast<uint32_t>(node_edits_.size()), static_cast<uint32_t>(moves_.size())};
  }
  // The largest array size a mark records (for that check).
  [[nodiscard]] size_t largest() const {
    return std::max({tasks.size(), args.size(), nodes.size(), kids.size(), agenda.size(), kid_edits_.size(),
                     node_edits_.size(), moves_.size()});
  }
  // Undoes the edits since the mark (newest first), then drops what was added.
  void release(const Mark& m) {
    while (kid_edits_.size() > m.kid_edits) {
      kids[kid_edits_.back().slot] = kid_edits_.back().old;
      kid_edits_.pop_back();
    }
    while (node_edits_.size() > m.node_edits) {
      nodes[node_edits_.back().node] = node_edits_.back().old;
      node_edits_.pop_back();
    }
    while (moves_.size() > m.moves) {
      container_of_[moves_.back().node] = moves_.back().old;
      moves_.pop_back();
    }
    truncate(container_of_, m.nodes);
    truncate(tasks, m.tasks);
    truncate(args, m.args);
    truncate(nodes, m.nodes);
    truncate(kids, m.kids);
    truncate(agenda, m.agenda);
  }

  void clear() { release(Mark{}); }
  uint32_t add_task(TaskInst t);
  uint32_t task_node(uint32_t task);
  // A container; returns the only child when there is one (collapse).
  uint32_t container(TaskNode::Kind kind, const uint32_t* children, uint32_t n);
  uint32_t container(TaskNode::Kind kind, const std::vector<uint32_t>& children) {
    return container(kind, children.data(), static_cast<uint32_t>(children.size()));
  }

  // The agenda lives in `agenda` as (offset, length) slices.
  struct Slice {
    uint32_t at = 0;
    uint32_t n = 0;
  };
  void top_tasks(uint32_t node, std::vector<uint32_t>& out) const;
  // SHOP3 replace-task-top-list / replace-task-main-list for a method reduction. Both edit
  // the tree whose root is `root` and return the new root.
  uint32_t replace(uint32_t root, uint32_t task_node, uint32_t reduction, Slice agenda, Slice& new_agenda);
  // SHOP3 delete-task-top-list for an executed primitive.
  uint32_t remove(uint32_t root, uint32_t task_node, Slice agenda, Slice& new_agenda);

  [[nodiscard]] bool same_task(uint32_t node_a, uint32_t node_b) const;

  // The search's limits, polled while finding a task walks down the tree: in a recursion
  // that nests (a left-recursive method) that walk grows with the depth, so one search node
  // can take longer than the guard's clock interval of nodes.
  void set_guard(LimitGuard* guard) { guard_ = guard; }

  std::vector<TaskInst> tasks;
  std::vector<Value> args;
  std::vector<TaskNode> nodes;
  std::vector<uint32_t> kids;
  std::vector<uint32_t> agenda;

 private:
  struct Step {
    uint32_t node;
    uint32_t child;
  };
  struct KidEdit {
    uint32_t slot;  // into kids
    uint32_t old;
  };
  struct NodeEdit {
    uint32_t node;
    TaskNode old;
  };
  struct Move {
    uint32_t node;
    uint32_t old;  // its container before
  };
  // The task SHOP3 edits for `task_node`: the first equal task in the tree's search order
  // (not always `task_node` itself).
  uint32_t find_first(uint32_t node, uint32_t task_node);
  // Where `node` sits: its container and its index there ({kEmpty, 0} for the root).
  [[nodiscard]] Step step_of(uint32_t node) const;
  // Puts `kid` into child `child` of container `node`.
  void place(uint32_t node, uint32_t child, uint32_t kid);
  void set_container(uint32_t node, uint32_t container);
  // Drops child `child` of container `node`, which keeps at least two.
  void drop_child(uint32_t node, uint32_t child);
  Slice agenda_without(Slice agenda, uint32_t task_node);
  std::vector<uint32_t> container_of_;  // per node: its container, kEmpty at the root or detached
  std::vector<KidEdit> kid_edits_;
  std::vector<NodeEdit> node_edits_;
  std::vector<Move> moves_;
  LimitGuard* guard_ = nullptr;
  uint32_t visited_ = 0;  // tree nodes find_first looked at, for polling the guard
};

}  // namespace sc::shop::engine
