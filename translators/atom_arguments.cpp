#include "translators/atom_arguments.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

size_t AtomArgumentOperator::arity() const {
  size_t n = 0;
  for (const auto& p : parameters) n += p ? p->second : 1;
  return n;
}

namespace {

// (p t...) with p a plain symbol and every t a variable or a constant: an atom, not a
// quoted form, a (call f args...) SHOP evaluates when it reduces, or a nested term.
bool is_atom_pattern(Value a) {
  if (!a.is_cons() || !lisp::car(a).is_symbol() || lisp::car(a).is_nil() || is_variable(lisp::car(a))) return false;
  if (lisp::symbol_info(lisp::car(a)).keyword || head_is(a, "QUOTE") || head_is(a, "CALL") || head_is(a, "EVAL"))
    return false;
  for (Value x = lisp::cdr(a); !x.is_nil(); x = lisp::cdr(x))
    if (!x.is_cons() || lisp::car(x).is_cons()) return false;
  return true;
}

// A copy of `form` with `var` replaced by `by`, list cells keeping their source locations
// (the translation reports findings at them).
Value replace_variable(Value form, Value var, Value by) {
  if (form.is_symbol()) return form == var ? by : form;
  if (!form.is_cons()) return form;
  std::vector<std::pair<Value, SourceLoc>> items;
  Value x = form;
  for (; x.is_cons(); x = lisp::cdr(x)) items.emplace_back(replace_variable(lisp::car(x), var, by), lisp::loc_of(x));
  Value out = replace_variable(x, var, by);  // a dotted tail
  for (auto it = items.rbegin(); it != items.rend(); ++it) out = lisp::Heap::global().cons(it->first, out, it->second);
  return out;
}

// The same list with its first `skip` cells kept and the rest replaced by `tail`.
Value with_tail(Value list, size_t skip, Value tail) {
  if (skip == 0) return tail;
  return lisp::Heap::global().cons(lisp::car(list), with_tail(lisp::cdr(list), skip - 1, tail), lisp::loc_of(list));
}

// A head variable the body uses as an atom: an item of an effect list, a (:protection v)
// item, or a goal of the precondition.
bool takes_atom(const shop::Operator& op, Value v) {
  auto in_list = [&](Value list) {
    for (Value x = list; x.is_cons(); x = lisp::cdr(x)) {
      Value item = lisp::car(x);
      if (item == v || (head_is(item, ":PROTECTION") && lisp::car(lisp::cdr(item)) == v)) return true;
    }
    return list == v;
  };
  return in_list(op.delete_list) || in_list(op.add_list) || in_list(op.precondition);
}

using Shape = std::vector<std::optional<std::pair<Value, size_t>>>;  // per parameter: atom predicate, arity

class Spreader {
 public:
  explicit Spreader(const shop::Domain& domain) : out_{domain, {}, {}} {
    for (size_t i = 0; i < domain.operators.size(); ++i)
      operators_.emplace(lisp::symbol_name(lisp::car(domain.operators[i].head)), i);
    for (const shop::Operator& op : domain.operators) taken_.insert(predicate_text(op.head));
    for (const shop::Method& m : domain.methods) taken_.insert(predicate_text(m.head));
  }

  AtomArgumentDomain run(const shop::Problem* problem) {
    for (shop::Method& m : out_.domain.methods)
      for (shop::Branch& br : m.branches) br.task_list = task_list(br.task_list);
    if (problem != nullptr) mark_generic_calls(problem->tasks);
    const std::vector<shop::Operator>& ops = out_.domain.operators;
    std::vector<shop::Operator> kept;
    for (size_t i = 0; i < ops.size(); ++i) {
      bool atoms = false;
      for (Value a : ListRange(lisp::cdr(ops[i].head))) atoms |= is_variable(a) && takes_atom(ops[i], a);
      if (atoms && !generic_.count(i)) out_.left_out.emplace_back(predicate_text(ops[i].head), specialised_.count(i) != 0);
      else kept.push_back(ops[i]);
    }
    for (auto& s : specialisations_) kept.push_back(std::move(s));
    out_.domain.operators = std::move(kept);
    return std::move(out_);
  }

 private:
  // SHOP's task-list forms (translators/shop_forms.cpp reads the same ones).
  Value task_list(Value list) {
    if (!list.is_cons()) return list;
    Value head = lisp::car(list);
    if (head_is(list, ":ORDERED") || head_is(list, ":UNORDERED")) {
      Value rest = each(lisp::cdr(list));
      return rest == lisp::cdr(list) ? list : with_tail(list, 1, rest);
    }
    if (!head.is_symbol()) return each(list);
    size_t prefix = 0;  // (:task [:immediate] name args)
    Value task = list;
    while (head_is(task, ":TASK") || head_is(task, ":IMMEDIATE")) task = lisp::cdr(task), ++prefix;
    Value spread = call(task);
    return spread == task ? list : with_tail(list, prefix, spread);
  }

  // The elements of a list of task lists, each rewritten; the list itself when none changes.
  Value each(Value list) {
    std::vector<std::pair<Value, SourceLoc>> items;
    bool changed = false;
    for (Value x = list; x.is_cons(); x = lisp::cdr(x)) {
      items.emplace_back(task_list(lisp::car(x)), lisp::loc_of(x));
      changed |= items.back().first != lisp::car(x);
    }
    if (!changed) return list;
    Value out = lisp::NIL;
    for (auto it = items.rbegin(); it != items.rend(); ++it) out = lisp::Heap::global().cons(it->first, out, it->second);
    return out;
  }

  void mark_generic_calls(Value list) {
    if (!list.is_cons()) return;
    if (lisp::car(list).is_symbol() && !head_is(list, ":ORDERED") && !head_is(list, ":UNORDERED")) {
      Value task = list;
      while (head_is(task, ":TASK") || head_is(task, ":IMMEDIATE")) task = lisp::cdr(task);
      auto it = lisp::car(task).is_symbol() ? operators_.find(lisp::symbol_name(lisp::car(task))) : operators_.end();
      if (it != operators_.end()) generic_.insert(it->second);
      return;
    }
    for (Value x = head_is(list, ":ORDERED") || head_is(list, ":UNORDERED") ? lisp::cdr(list) : list; x.is_cons();
         x = lisp::cdr(x))
      mark_generic_calls(lisp::car(x));
  }

  // (name args...) calling the specialisation when an argument is an atom pattern.
  Value call(Value task) {
    if (!lisp::car(task).is_symbol()) return task;
    auto it = operators_.find(lisp::symbol_name(lisp::car(task)));
    if (it == operators_.end()) return task;
    const shop::Operator& op = out_.domain.operators[it->second];
    std::vector<Value> params = lisp::to_vector(lisp::cdr(op.head));
    std::vector<Value> args = lisp::to_vector(lisp::cdr(task));
    Shape shape(params.size());
    bool any = false;
    for (size_t i = 0; i < std::min(params.size(), args.size()); ++i)
      if (is_variable(params[i]) && is_atom_pattern(args[i])) {
        shape[i] = std::make_pair(lisp::car(args[i]), lisp::length(args[i]) - 1);
        any = true;
      }
    if (!any || params.size() != args.size()) {
      generic_.insert(it->second);
      return task;
    }
    std::vector<Value> spread{specialisation(it->second, shape)};
    for (size_t i = 0; i < args.size(); ++i) {
      if (!shape[i]) spread.push_back(args[i]);
      else
        for (Value a : ListRange(lisp::cdr(args[i]))) spread.push_back(a);
    }
    return lisp::list_from(spread);
  }

  // The head symbol of the operator's specialisation to `shape`, made on first use.
  Value specialisation(size_t index, const Shape& shape) {
    std::vector<std::optional<std::pair<std::string, size_t>>> key;
    for (const auto& s : shape)
      key.push_back(s ? std::optional(std::make_pair(lisp::symbol_name(s->first), s->second)) : std::nullopt);
    auto found = made_.find({index, key});
    if (found != made_.end()) return found->second;
    const shop::Operator& op = out_.domain.operators[index];
    std::string name = lisp::symbol_name(lisp::car(op.head));
    for (size_t i = 0; i < shape.size(); ++i)
      if (shape[i])
        name += shape.size() == 1 ? fmt::format("__{}", lisp::symbol_name(shape[i]->first))
                                  : fmt::format("__{}_{}", i + 1, lisp::symbol_name(shape[i]->first));
    for (std::string base = name; taken_.count(chimp_name(name));) name = fmt::format("{}_{}", base, ++suffix_);
    taken_.insert(chimp_name(name));
    Value symbol = lisp::sym(name);

    std::vector<std::string> used;
    for (Value part : {op.head, op.precondition, op.delete_list, op.add_list, op.cost, op.effect}) collect_variables(part, used);
    shop::Operator s = op;
    std::vector<Value> head{symbol};
    AtomArgumentOperator info{chimp_name(name), predicate_text(op.head), {}};
    std::vector<Value> params = lisp::to_vector(lisp::cdr(op.head));
    for (size_t i = 0; i < params.size(); ++i) {
      if (!shape[i]) {
        head.push_back(params[i]);
        info.parameters.emplace_back(std::nullopt);
        continue;
      }
      std::vector<Value> atom{shape[i]->first};
      for (size_t k = 1; k <= shape[i]->second; ++k) {
        std::string v = fmt::format("{}-{}", lisp::symbol_name(params[i]), k);
        while (std::find(used.begin(), used.end(), v) != used.end()) v += "-";
        used.push_back(v);
        atom.push_back(lisp::sym(v));
        head.push_back(atom.back());
      }
      Value by = lisp::list_from(atom);
      for (Value* part : {&s.precondition, &s.delete_list, &s.add_list, &s.cost, &s.effect})
        *part = replace_variable(*part, params[i], by);
      info.parameters.emplace_back(std::make_pair(term_text(shape[i]->first), shape[i]->second));
    }
    s.head = lisp::list_from(head);
    specialisations_.push_back(std::move(s));
    out_.specialised.push_back(std::move(info));
    made_.emplace(std::make_pair(index, key), symbol);
    specialised_.insert(index);
    return symbol;
  }

  AtomArgumentDomain out_;
  std::map<std::string, size_t> operators_;  // by head symbol name
  std::set<std::string> taken_;              // operator and method names (CHIMP spelling)
  std::map<std::pair<size_t, std::vector<std::optional<std::pair<std::string, size_t>>>>, Value> made_;
  std::vector<shop::Operator> specialisations_;
  std::set<size_t> generic_;      // operators some task calls as written
  std::set<size_t> specialised_;  // operators with a specialisation
  size_t suffix_ = 0;
};

}  // namespace

AtomArgumentDomain with_atom_arguments_spread(const shop::Domain& domain, const shop::Problem* problem) {
  return Spreader(domain).run(problem);
}

std::pair<std::string, std::vector<std::string>> shop_step(const AtomArgumentOperator& op,
                                                           const std::vector<std::string>& args) {
  std::vector<std::string> out;
  size_t next = 0;
  for (const auto& p : op.parameters) {
    if (!p) {
      if (next < args.size()) out.push_back(args[next++]);
      continue;
    }
    std::string atom = "(" + p->first;
    for (size_t k = 0; k < p->second && next < args.size(); ++k) atom += " " + args[next++];
    out.push_back(atom + ")");
  }
  return {op.operator_name, std::move(out)};
}

}  // namespace sc::translators
