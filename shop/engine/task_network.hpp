#pragma once
// The task network of SHOP3's search (docs/shop3-semantics.md §2): a persistent tree of :ordered /
// :unordered nodes and task instances plus the agenda (top-tasks). Trees are immutable and
// path-copied; every array is an arena truncated when the search backtracks. Single-child
// containers are collapsed, which is invisible to SHOP3's find-next / delete / replace rules
// and keeps the tree shallow for long recursive plans.
#include <cstdint>
#include <vector>

#include "lisp/value.hpp"
#include "shop/engine/bindings.hpp"
#include "support/source.hpp"

namespace sc::shop::engine {

using lisp::SymbolId;
using lisp::Value;

struct TaskInst {
  SymbolId name;
  uint32_t args;   // into TaskNetwork::args
  uint32_t nargs;
  bool immediate;
  uint32_t parent;  // task instance whose reduction created this one (~0u: problem task)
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

  struct Mark {
    size_t tasks, args, nodes, kids, agenda;
  };
  [[nodiscard]] Mark mark() const { return {tasks.size(), args.size(), nodes.size(), kids.size(), agenda.size()}; }
  void release(const Mark& m) {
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
  // SHOP3 replace-task-top-list / replace-task-main-list for a method reduction.
  uint32_t replace(uint32_t root, uint32_t task_node, uint32_t reduction, Slice agenda, Slice& new_agenda);
  // SHOP3 delete-task-top-list for an executed primitive.
  uint32_t remove(uint32_t root, uint32_t task_node, Slice agenda, Slice& new_agenda);

  [[nodiscard]] bool same_task(uint32_t node_a, uint32_t node_b) const;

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
  bool find_path(uint32_t node, uint32_t task_node, std::vector<Step>& path) const;
  uint32_t with_child(uint32_t node, uint32_t child, uint32_t replacement);
  Slice agenda_without(Slice agenda, uint32_t task_node);
  std::vector<Step> path_;           // scratch of replace / remove
  std::vector<uint32_t> children_;   // scratch of with_child
};

}  // namespace sc::shop::engine
