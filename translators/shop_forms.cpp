#include "translators/shop_forms.hpp"

#include "lisp/printer.hpp"
#include "support/diagnostic.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

bool head_is(Value form, std::string_view name) {
  return form.is_cons() && lisp::car(form).is_symbol() && lisp::symbol_name(lisp::car(form)) == name;
}

void collect(Value goal, Conjunction& out) {
  if (goal.is_nil()) return;
  if (!goal.is_cons()) {
    out.dropped.push_back(lisp::print(goal));
    return;
  }
  Value head = lisp::car(goal);
  if (head.is_cons()) {  // implicit conjunction ((p ?x) (q ?y))
    for (Value g : ListRange(goal)) collect(g, out);
    return;
  }
  if (head_is(goal, "AND")) {
    for (Value g : ListRange(lisp::cdr(goal))) collect(g, out);
    return;
  }
  if (head_is(goal, ":FIRST")) {  // binding choice only: the goals themselves still hold
    for (Value g : ListRange(lisp::cdr(goal))) collect(g, out);
    return;
  }
  if (head_is(goal, ":SORT-BY")) {  // (:sort-by key [pred] goals)
    Value rest = lisp::cdr(lisp::cdr(goal));
    if (lisp::length(rest) == 2) rest = lisp::cdr(rest);
    collect(lisp::car(rest), out);
    return;
  }
  static constexpr std::string_view kLogical[] = {"OR", "NOT", "IMPLY", "FORALL", "EXISTS", "EVAL",
                                                  "CALL", "ASSIGN", "ASSIGN*", "SETOF", "BAGOF", "ENFORCE"};
  for (auto name : kLogical) {
    if (head_is(goal, name)) {
      out.dropped.push_back(lisp::print(goal));
      return;
    }
  }
  out.atoms.push_back(goal);
}

bool is_task_keyword(Value v, std::string_view name) { return v.is_symbol() && lisp::symbol_name(v) == name; }

}  // namespace

static void read_children(Value elements, TaskTree& tree) {
  ListRange range(elements);
  for (auto it = range.begin(); it != range.end(); ++it)
    tree.children.push_back(read_task_list(*it, lisp::loc_of(it.cell())));
}

Conjunction read_conjunction(Value precondition) {
  Conjunction out;
  collect(precondition, out);
  return out;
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
