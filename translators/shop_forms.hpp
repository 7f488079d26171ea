#pragma once
// Reading SHOP's task-list forms into the shapes the CHIMP writer needs.
#include <string>
#include <vector>

#include "lisp/value.hpp"
#include "support/source.hpp"

namespace sc::translators {

// A task network: ordered or unordered groups of tasks, as SHOP's task lists nest them.
struct TaskTree {
  enum class Kind { Task, Ordered, Unordered } kind = Kind::Ordered;
  lisp::Value task;  // (name args...) for Kind::Task
  SourceLoc loc;
  std::vector<TaskTree> children;
};
TaskTree read_task_list(lisp::Value task_list, SourceLoc loc);

// The tasks of a tree in left-to-right order, and the precedences an ordered group implies
// between them (indices into that order): every last task of element i before every first
// task of element i+1.
struct FlatTasks {
  std::vector<lisp::Value> tasks;
  std::vector<std::pair<size_t, size_t>> precedences;
};
FlatTasks flatten(const TaskTree& tree);

}  // namespace sc::translators
