#include "shop/loader/checks.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "shop/loader/forms.hpp"

namespace sc::shop {
namespace {

using loader::fail;
using loader::is_symbol_named;
using loader::is_variable;

class TaskChecker {
 public:
  // Problems in method bodies are warnings: SHOP3 only signals them when such a task is
  // expanded, and real domains (IPC-2002 stdepots) carry them in branches never taken.
  TaskChecker(const Domain& d, bool strict) : strict_(strict) {
    for (const auto& m : d.methods) arities_[m.name()].insert(lisp::length(m.head) - 1);
    for (const auto& op : d.operators) arities_[op.name()].insert(lisp::length(op.head) - 1);
  }

  // A task list as SHOP3's process-task-list reads it.
  void task_list(Value tasks, SourceLoc loc, std::string_view context) {
    if (!tasks.is_cons()) return;  // NIL: the no-op task
    Value head = lisp::car(tasks);
    SourceLoc at = loc.known() ? loc : loader::loc_or(tasks, loc);
    if (is_symbol_named(head, ":ORDERED") || is_symbol_named(head, ":UNORDERED")) {
      for (Value cell = lisp::cdr(tasks); cell.is_cons(); cell = lisp::cdr(cell))
        task_list(lisp::car(cell), loader::loc_or(cell, at), context);
      return;
    }
    if (is_symbol_named(head, ":TASK")) return task(lisp::cdr(tasks), at, context);
    if (head.is_symbol()) {
      if (head.as_symbol() == lisp::S::QUOTE || head.as_symbol() == lisp::S::QUASIQUOTE) return;  // computed task lists
      return task(tasks, at, context);
    }
    if (head.is_cons()) {
      for (Value cell = tasks; cell.is_cons(); cell = lisp::cdr(cell)) task_list(lisp::car(cell), loader::loc_or(cell, at), context);
      return;
    }
    fail(at, fmt::format("expected a task (name args...) or a task list in {} but found {}", context, lisp::brief(tasks)));
  }

 private:
  void task(Value t, SourceLoc at, std::string_view context) {
    if (is_symbol_named(lisp::car(t), ":IMMEDIATE")) t = lisp::cdr(t);
    Value name = lisp::car(t);
    if (!name.is_symbol() || name.is_nil())
      fail(at, fmt::format("expected a task name in {} but found {}", context, lisp::brief(t)));
    if (is_variable(name)) return;  // second-order task: known only at planning time
    const size_t arity = lisp::length(lisp::cdr(t));
    auto it = arities_.find(name.as_symbol());
    if (it == arities_.end()) {
      if (lisp::symbol_info(name).primitive)
        return report(at, fmt::format("undefined task {} in {}: no operator named {}", lisp::brief(t), context, lisp::symbol_name(name)));
      return report(at, fmt::format("undefined task {} in {}: no method for task {}", lisp::brief(t), context, lisp::symbol_name(name)));
    }
    if (it->second.count(arity) == 0) {
      std::string expected;
      for (size_t a : it->second) expected += (expected.empty() ? "" : " or ") + std::to_string(a);
      report(at, fmt::format("wrong number of arguments for task {} in {}: expected {} but found {}", lisp::brief(t), context,
                             expected, arity));
    }
  }

  void report(SourceLoc at, std::string message) const {
    if (strict_) fail(at, std::move(message));
    warn(at, message);
  }

  bool strict_;

  std::map<lisp::SymbolId, std::set<size_t>> arities_;
};

void collect(Value tree, std::set<lisp::SymbolId>& out) {
  std::vector<lisp::SymbolId> vars;
  loader::collect_variables(tree, vars);
  out.insert(vars.begin(), vars.end());
}

void check_effect_item(const Operator& op, Value item, SourceLoc at, std::set<lisp::SymbolId> bound, std::string_view which) {
  if (item.is_cons() && is_symbol_named(lisp::car(item), "FORALL")) {
    collect(loader::second(item), bound);
    collect(loader::third(item), bound);
    Value atoms = lisp::car(lisp::cdr(lisp::cdr(lisp::cdr(item))));
    if (is_variable(atoms)) return check_effect_item(op, atoms, at, bound, which);
    for (Value cell = atoms; cell.is_cons(); cell = lisp::cdr(cell))
      check_effect_item(op, lisp::car(cell), loader::loc_or(cell, at), bound, which);
    return;
  }
  std::vector<lisp::SymbolId> vars;
  loader::collect_variables(item, vars);
  for (auto v : vars) {
    if (bound.count(v) != 0 || lisp::SymbolTable::global().info(v).anonymous) continue;
    fail(at, fmt::format("unbound variable {} in the {} list of operator {}: it is bound neither by the head nor by the "
                         "precondition",
                         lisp::SymbolTable::global().name(v), which, lisp::symbol_name(lisp::car(op.head))));
  }
}

void check_effects(const Operator& op) {
  if (op.pddl_action) return;
  std::set<lisp::SymbolId> bound;
  collect(op.head, bound);
  collect(op.precondition, bound);
  auto check_list = [&](Value list, std::string_view which) {
    if (is_variable(list)) return check_effect_item(op, list, op.loc, bound, which);
    for (Value cell = list; cell.is_cons(); cell = lisp::cdr(cell))
      check_effect_item(op, lisp::car(cell), loader::loc_or(cell, op.loc), bound, which);
  };
  check_list(op.delete_list, "delete");
  check_list(op.add_list, "add");
}

}  // namespace

void check_domain(const Domain& domain) {
  for (const auto& op : domain.operators) check_effects(op);
  TaskChecker tasks(domain, false);
  for (const auto& m : domain.methods)
    for (const auto& b : m.branches)
      tasks.task_list(b.task_list, loader::loc_or(b.task_list, b.loc), fmt::format("method {}", lisp::symbol_name(lisp::car(m.head))));
}

void check_problem(const Domain& domain, const Problem& problem) {
  TaskChecker tasks(domain, true);
  tasks.task_list(problem.tasks, problem.tasks_loc.known() ? problem.tasks_loc : problem.loc,
                  fmt::format("problem {}", lisp::SymbolTable::global().name(problem.name)));
}

}  // namespace sc::shop
