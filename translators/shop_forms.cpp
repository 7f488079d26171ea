#include "translators/shop_forms.hpp"

#include "lisp/printer.hpp"
#include "support/diagnostic.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

bool is_task_keyword(Value v, std::string_view name) { return v.is_symbol() && lisp::symbol_name(v) == name; }

}  // namespace

static void read_children(Value elements, TaskTree& tree) {
  ListRange range(elements);
  for (auto it = range.begin(); it != range.end(); ++it)
    tree.children.push_back(read_task_list(*it, lisp::loc_of(it.cell())));
}

TaskTree read_task_list(Value list, SourceLoc loc) {
  TaskTree tree;
  tree.loc = loc;
  if (list.is_nil()) return tree;  // empty ordered list
  if (!list.is_cons()) throw Error(fmt::format("expected a task list but found {}", lisp::print(list)), loc);
  Value head = lisp::car(list);
  if (head.is_symbol()) {
    if (is_task_keyword(head, ":ORDERED") || is_task_keyword(head, ":UNORDERED")) {
      tree.kind = is_task_keyword(head, ":ORDERED") ? TaskTree::Kind::Ordered : TaskTree::Kind::Unordered;
      read_children(lisp::cdr(list), tree);
      return tree;
    }
    tree.kind = TaskTree::Kind::Task;
    // (:task name args) and (:task :immediate name args) name the task after the keywords.
    Value task = list;
    while (lisp::car(task).is_symbol() &&
           (is_task_keyword(lisp::car(task), ":TASK") || is_task_keyword(lisp::car(task), ":IMMEDIATE")))
      task = lisp::cdr(task);
    if (!lisp::car(task).is_symbol()) throw Error(fmt::format("expected a task name in {}", lisp::print(list)), loc);
    tree.task = task;
    return tree;
  }
  read_children(list, tree);
  return tree;
}

namespace {

// Appends the tasks of `tree`, returning the indices of its first and last tasks.
struct Ends {
  std::vector<size_t> first;
  std::vector<size_t> last;
};

Ends flatten_into(const TaskTree& tree, FlatTasks& out) {
  if (tree.kind == TaskTree::Kind::Task) {
    out.tasks.push_back(tree.task);
    size_t i = out.tasks.size() - 1;
    return {{i}, {i}};
  }
  Ends ends;
  std::vector<Ends> parts;
  for (const TaskTree& child : tree.children) {
    Ends e = flatten_into(child, out);
    if (!e.first.empty()) parts.push_back(std::move(e));
  }
  if (parts.empty()) return ends;
  if (tree.kind == TaskTree::Kind::Unordered) {
    for (const Ends& p : parts) {
      ends.first.insert(ends.first.end(), p.first.begin(), p.first.end());
      ends.last.insert(ends.last.end(), p.last.begin(), p.last.end());
    }
    return ends;
  }
  for (size_t k = 0; k + 1 < parts.size(); ++k)
    for (size_t a : parts[k].last)
      for (size_t b : parts[k + 1].first) out.precedences.emplace_back(a, b);
  return {parts.front().first, parts.back().last};
}

}  // namespace

FlatTasks flatten(const TaskTree& tree) {
  FlatTasks out;
  flatten_into(tree, out);
  return out;
}

}  // namespace sc::translators
