// The plan's decomposition tree as a hint for the verifier's choices (docs/validate.md, "The
// plan's tree as a hint"). Every function here only picks which alternative of a choice
// point is tried first; none of them removes one, so the search's verdict is unchanged.
#include <algorithm>

#include "shop/engine/search.hpp"

namespace sc::shop::engine {

bool Search::hint_arg_matches(Value got, Value want) const {
  if (got.is_symbol() && lisp::symbol_info(got).variable) return true;  // not bound yet
  // A new object's name in the plan is the other planner's: any new object may be it.
  if (new_object(got) || new_object(want)) return true;
  return lisp::equal(got, want);
}

int Search::hint_depth(uint32_t task) const {
  const std::vector<Value>* branch = step_hint();
  if (branch == nullptr) return -1;
  const TaskInst& inst = net_.tasks[task];
  for (size_t k = branch->size(); k-- > 0;) {
    Value hint = (*branch)[k];
    if (lisp::car(hint) != Value::symbol(inst.name)) continue;
    Value want = lisp::cdr(hint);
    bool same = true;
    for (uint32_t i = 0; i < inst.nargs && same; ++i, want = lisp::cdr(want))
      same = want.is_cons() && hint_arg_matches(prover_.terms().value_of(net_.args[inst.args + i]), lisp::car(want));
    if (same && want.is_nil()) return static_cast<int>(k);
  }
  return -1;
}

Value Search::hint_next(uint32_t task) const {
  const int k = hint_depth(task);
  const std::vector<Value>* branch = step_hint();
  if (k < 0 || static_cast<size_t>(k) + 1 >= branch->size()) return lisp::NIL;
  return (*branch)[static_cast<size_t>(k) + 1];
}

bool Search::hint_in_template(uint32_t templ, uint32_t base, Value hint) const {
  const TaskTemplate& t = arrays_.task_templates[templ];
  if (t.kind != TaskTemplate::Task)
    return std::any_of(t.children.begin(), t.children.end(), [&](uint32_t c) { return hint_in_template(c, base, hint); });
  if (lisp::car(hint) != Value::symbol(t.name)) return false;
  Value want = lisp::cdr(hint);
  for (uint32_t i = 0; i < t.args.count; ++i, want = lisp::cdr(want)) {
    if (!want.is_cons()) return false;
    if (t.arg_form(i) != 0) continue;
    if (!hint_arg_matches(prover_.terms().materialize(arrays_.terms[t.args.first + i], base), lisp::car(want))) return false;
  }
  return want.is_nil();
}

bool Search::hint_names_method(const CompiledMethod& m, Value hint) const {
  const Value name = lisp::car(hint);
  auto names = [&](auto& self, uint32_t templ) -> bool {
    const TaskTemplate& t = arrays_.task_templates[templ];
    if (t.kind == TaskTemplate::Task) return Value::symbol(t.name) == name;
    return std::any_of(t.children.begin(), t.children.end(), [&](uint32_t c) { return self(self, c); });
  };
  return std::any_of(m.branches.begin(), m.branches.end(), [&](const CompiledBranch& br) { return names(names, br.tasks); });
}

// seek_agenda's loop, the tasks ordered by how deep on the next step's hinted branch they
// are (deepest first: the step's own task, then its parent, ...; ties and unhinted tasks in
// agenda order).
bool Search::seek_agenda_hinted(const Node& n) {
  const size_t at = hint_order_.size();
  for (uint32_t i = 0; i < n.agenda.n; ++i)
    hint_order_.emplace_back(hint_depth(net_.nodes[net_.agenda[n.agenda.at + i]].task), i);
  std::stable_sort(hint_order_.begin() + static_cast<long>(at), hint_order_.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  bool found = false;
  for (size_t k = at; k < at + n.agenda.n; ++k) {
    // Indexed, not by reference: the calls below push and pop above `at`.
    if (seek_task_out_of_line(n, net_.agenda[n.agenda.at + hint_order_[k].second])) {
      found = true;
      break;
    }
    if (run_.stopped) break;
  }
  hint_order_.resize(at);
  return found;
}

}  // namespace sc::shop::engine
