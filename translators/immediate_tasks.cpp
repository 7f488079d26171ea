#include "translators/immediate_tasks.hpp"

#include <set>
#include <string>

#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::Value;

namespace {

bool is_group(Value list) { return head_is(list, ":ORDERED") || head_is(list, ":UNORDERED"); }

// One task form (:task [:immediate] name args), (:immediate name args) or (name args).
bool is_task(Value list) { return list.is_cons() && lisp::car(list).is_symbol() && !is_group(list); }

Value task_of(Value form) {
  while (head_is(form, ":TASK") || head_is(form, ":IMMEDIATE")) form = lisp::cdr(form);
  return form;
}

bool is_immediate(Value form) {
  for (; head_is(form, ":TASK") || head_is(form, ":IMMEDIATE"); form = lisp::cdr(form))
    if (head_is(form, ":IMMEDIATE")) return true;
  return false;
}

Value elements(Value list) { return is_group(list) ? lisp::cdr(list) : list; }

void task_names(Value list, std::set<std::string>& out) {
  if (is_task(list)) {
    out.insert(predicate_text(task_of(list)));
    return;
  }
  for (Value x = elements(list); x.is_cons(); x = lisp::cdr(x)) task_names(lisp::car(x), out);
}

// The tasks of every :unordered list that holds two or more tasks run beside each other.
void beside(Value list, std::set<std::string>& out) {
  if (!list.is_cons() || is_task(list)) return;
  size_t members = 0;
  for (Value x = elements(list); x.is_cons(); x = lisp::cdr(x)) {
    std::set<std::string> names;
    task_names(lisp::car(x), names);
    members += names.empty() ? 0 : 1;
  }
  if (head_is(list, ":UNORDERED") && members >= 2) task_names(list, out);
  for (Value x = elements(list); x.is_cons(); x = lisp::cdr(x)) beside(lisp::car(x), out);
}

// The task form an ordered list starts with (NIL when an unordered list may start otherwise).
Value first_task(Value list) {
  if (!list.is_cons() || is_task(list)) return list;
  if (head_is(list, ":UNORDERED")) return lisp::NIL;
  return first_task(lisp::car(elements(list)));
}

// The :immediate forms of a task list but `exempt`.
void immediate_forms(Value list, Value exempt, std::vector<ImmediateTask>& out, SourceLoc loc) {
  if (!list.is_cons()) return;
  if (is_task(list)) {
    if (is_immediate(list) && list != exempt) out.push_back({task_of(list), loc});
    return;
  }
  for (Value x = elements(list); x.is_cons(); x = lisp::cdr(x)) immediate_forms(lisp::car(x), exempt, out, lisp::loc_of(x));
}

}  // namespace

std::vector<ImmediateTask> interleaved_immediate_tasks(const shop::Domain& domain, const shop::Problem& problem) {
  std::set<std::string> running_beside;
  beside(problem.tasks, running_beside);
  for (const shop::Method& m : domain.methods)
    for (const shop::Branch& br : m.branches) beside(br.task_list, running_beside);
  // What a task that runs beside another decomposes into runs beside it too.
  for (bool grew = true; grew;) {
    grew = false;
    for (const shop::Method& m : domain.methods) {
      if (!running_beside.count(predicate_text(m.head))) continue;
      const size_t before = running_beside.size();
      for (const shop::Branch& br : m.branches) task_names(br.task_list, running_beside);
      grew |= running_beside.size() != before;
    }
  }
  std::vector<ImmediateTask> out;
  std::vector<ImmediateTask> top;
  immediate_forms(problem.tasks, lisp::NIL, top, problem.tasks_loc.known() ? problem.tasks_loc : problem.loc);
  for (const ImmediateTask& t : top)
    if (running_beside.count(predicate_text(t.task))) out.push_back(t);
  for (const shop::Method& m : domain.methods)
    if (running_beside.count(predicate_text(m.head)))
      for (size_t k = 0; k < m.branches.size(); ++k) {
        // The first task of a first branch that reads no state follows a reduction that
        // reads nothing: CHIMP's placing it later is SHOP2's reducing the method later.
        const shop::Branch& br = m.branches[k];
        Value exempt = k == 0 && br.precondition.is_nil() ? first_task(br.task_list) : lisp::NIL;
        immediate_forms(br.task_list, exempt, out, br.loc.known() ? br.loc : m.loc);
      }
  return out;
}

}  // namespace sc::translators
