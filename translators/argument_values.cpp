#include "translators/argument_values.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "translators/shop_forms.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

std::string task_key(Value atom) { return fmt::format("{}/{}", term_text(lisp::car(atom)), lisp::length(atom) - 1); }

// The task atoms of a task list, in any order.
std::vector<Value> task_atoms(Value task_list, SourceLoc loc) { return flatten(read_task_list(task_list, loc)).tasks; }

// True when the ground `atom` can match the query: same predicate and arity, equal constants.
bool may_match(Value atom, const std::string& predicate, const std::vector<Arg>& args) {
  if (!atom.is_cons() || predicate_text(atom) != predicate || lisp::length(atom) - 1 != args.size()) return false;
  size_t i = 0;
  for (Value x : ListRange(lisp::cdr(atom))) {
    const Arg& q = args[i++];
    if (!q.variable && !is_variable(x) && term_text(x) != q.text) return false;
  }
  return true;
}

}  // namespace

ArgumentValues::ArgumentValues(const shop::Domain& domain, const shop::Problem& problem,
                               const DomainAnalysis& analysis, std::function<void()> poll)
    : domain_(domain), problem_(problem), analysis_(analysis), poll_(std::move(poll)) {
  index_facts();
  propagate(domain, problem);
  index_records();
}

bool ArgumentValues::pass(const std::vector<Value>& tasks, const std::map<std::string, Values>& variables) {
  bool changed = false;
  for (Value atom : tasks) {
    const std::string key = task_key(atom);
    size_t position = 0;
    for (Value x : ListRange(lisp::cdr(atom))) {
      Values& into = tasks_[{key, position++}];
      if (into.open) continue;
      if (!is_variable(x)) {
        changed |= into.constants.insert(term_text(x)).second;
        continue;
      }
      auto from = variables.find(term_text(x));
      if (from == variables.end() || from->second.open) {
        into.open = changed = true;
        continue;
      }
      for (const std::string& c : from->second.constants) changed |= into.constants.insert(c).second;
    }
  }
  return changed;
}

namespace {

// Axioms with one definition of one branch whose head arguments are distinct variables, by
// head name: a call of one requires what its body requires.
using SingleAxioms = std::map<std::string, const shop::Axiom*>;

SingleAxioms single_branch_axioms(const shop::Domain& domain) {
  std::map<std::string, size_t> definitions;
  for (const shop::Axiom& ax : domain.axioms) ++definitions[predicate_text(ax.head)];
  SingleAxioms out;
  for (const shop::Axiom& ax : domain.axioms) {
    if (definitions[predicate_text(ax.head)] != 1 || ax.branches.size() != 1) continue;
    std::set<std::string> seen;
    bool distinct = true;
    for (Value a : ListRange(lisp::cdr(ax.head))) distinct &= is_variable(a) && seen.insert(term_text(a)).second;
    if (distinct) out[predicate_text(ax.head)] = &ax;
  }
  return out;
}

// The atoms of a precondition that must hold whatever else it says: its top-level
// conjuncts (nested (and ...), (:first ...) and (:sort-by ...) too) that are facts, and
// those of the single-branch axioms it calls there, with the axiom's head variables
// replaced by the call's arguments and its own variables renamed apart (`calls` counts the
// calls unfolded; `depth` bounds recursion).
std::vector<Value> required_facts(Value precondition, const std::set<std::string>& fact_predicates,
                                  const SingleAxioms& axioms, size_t& calls, int depth = 0) {
  std::vector<Value> out;
  if (!precondition.is_cons()) return out;
  if (lisp::car(precondition).is_symbol()) {
    const std::string head = head_name(precondition);
    if (head == ":SORT-BY") {  // (:sort-by key [pred] goals)
      Value r = lisp::cdr(lisp::cdr(precondition));
      if (lisp::length(r) == 2) r = lisp::cdr(r);
      return required_facts(lisp::car(r), fact_predicates, axioms, calls, depth);
    }
    if (head != "AND" && head != ":FIRST") return out;  // any other single goal: not read
    precondition = lisp::cdr(precondition);
  }
  for (Value g : ListRange(precondition)) {
    if (!g.is_cons() || !lisp::car(g).is_symbol()) continue;
    const std::string name = predicate_text(g);
    if (name == "AND" || head_is(g, ":FIRST") || head_is(g, ":SORT-BY")) {
      for (Value inner : required_facts(g, fact_predicates, axioms, calls, depth)) out.push_back(inner);
    } else if (fact_predicates.count(name) != 0) {
      out.push_back(g);
    } else if (auto ax = axioms.find(name);
               ax != axioms.end() && depth < 8 && lisp::length(g) == lisp::length(ax->second->head)) {
      std::map<std::string, Value> names;
      std::vector<Value> args = lisp::to_vector(lisp::cdr(g));
      size_t i = 0;
      for (Value a : ListRange(lisp::cdr(ax->second->head))) names[lisp::symbol_name(a)] = args[i++];
      const size_t call = calls++;
      Value body = map_variables(ax->second->branches[0].precondition, [&](Value v) {
        auto it = names.find(lisp::symbol_name(v));
        if (it != names.end()) return it->second;
        // Renamed apart with '!' and a number, which SHOP files do not put into variable names.
        return lisp::sym(fmt::format("{}!{}", lisp::symbol_name(v), call));
      });
      for (Value inner : required_facts(body, fact_predicates, axioms, calls, depth + 1)) out.push_back(inner);
    }
  }
  return out;
}

}  // namespace

void ArgumentValues::propagate(const shop::Domain& domain, const shop::Problem& problem) {
  pass(task_atoms(problem.tasks, lisp::loc_of(problem.tasks)), {});
  // Predicates of facts: in the initial state or an add list, and not defined by an axiom.
  // (index_facts has read both by predicate.)
  std::set<std::string> facts;
  for (const auto& [predicate, atoms] : initial_) facts.insert(predicate);
  for (const auto& [predicate, writers] : writers_) facts.insert(predicate);
  for (const shop::Axiom& ax : domain.axioms) facts.erase(predicate_text(ax.head));
  // Each branch's task atoms, fresh names and required facts, read once for all rounds below.
  std::vector<std::vector<Value>> tasks;
  std::vector<std::set<std::string>> fresh;
  std::vector<std::vector<Value>> required;
  const SingleAxioms axioms = single_branch_axioms(domain);
  size_t calls = 0;
  for (const shop::Method& m : domain.methods)
    for (const shop::Branch& br : m.branches) {
      tasks.push_back(task_atoms(br.task_list, lisp::loc_of(br.task_list)));
      fresh.push_back(analysis_.name_variables(br.precondition));
      required.push_back(required_facts(br.precondition, facts, axioms, calls));
    }
  // Sets only grow and are bounded by the constants in the files, so this ends.
  for (bool changed = true; changed;) {
    changed = false;
    size_t b = 0;
    for (const shop::Method& m : domain.methods) {
      if (poll_) poll_();  // the translation's limits hold here too
      const std::string key = task_key(m.head);
      std::map<std::string, Values> variables;
      size_t position = 0;
      for (Value a : ListRange(lisp::cdr(m.head))) {
        const Values* v = task_values(key, position++);
        if (is_variable(a)) variables[term_text(a)] = v != nullptr ? *v : Values{};
      }
      for (size_t k = 0; k < m.branches.size(); ++k, ++b) {
        std::map<std::string, Values> local = variables;
        for (const std::string& name : fresh[b]) local[term_text(lisp::sym(name))] = Values{{std::string(kNewObject)}, false};
        bind_by_facts(required[b], local);
        changed |= pass(tasks[b], local);
      }
    }
  }
}

void ArgumentValues::bind_by_facts(const std::vector<Value>& facts, std::map<std::string, Values>& variables) const {
  // A variable the precondition binds in a fact P(.. ?v ..) takes one of the values facts of
  // P can have there (each such fact an over-approximation, so their intersection is one).
  std::map<std::string, std::set<std::string>> bound;
  for (Value atom : facts) {
    std::vector<Arg> args;
    for (Value x : ListRange(lisp::cdr(atom))) args.push_back(Arg{is_variable(x), term_text(x)});
    narrow(bound, predicate_text(atom), args, [&](const std::string& v) { return variables.count(v) == 0; });
  }
  for (auto& [v, set] : bound) variables[v] = Values{std::move(set), false};
}

void ArgumentValues::narrow(std::map<std::string, std::set<std::string>>& candidates, const std::string& predicate,
                            const std::vector<Arg>& args, const std::function<bool(const std::string&)>& open) const {
  for (size_t i = 0; i < args.size(); ++i) {
    if (!args[i].variable || !open(args[i].text)) continue;
    auto values = fact_values(predicate, args, i + 1);
    if (!values) continue;
    auto [it, added] = candidates.try_emplace(args[i].text, *values);
    if (added) continue;
    std::set<std::string> both;
    std::set_intersection(it->second.begin(), it->second.end(), values->begin(), values->end(),
                          std::inserter(both, both.begin()));
    it->second = std::move(both);
  }
}

const ArgumentValues::Values* ArgumentValues::task_values(const std::string& task, size_t position) const {
  auto it = tasks_.find({task, position});
  return it == tasks_.end() ? nullptr : &it->second;
}

std::optional<std::set<std::string>> ArgumentValues::task_argument_values(Value head, size_t position) const {
  const Values* v = task_values(task_key(head), position);
  if (v == nullptr || v->open) return std::nullopt;
  return v->constants;
}

std::optional<std::set<std::string>> ArgumentValues::fact_values(const std::string& predicate,
                                                                 const std::vector<Arg>& args,
                                                                 size_t position) const {
  std::set<std::string> out;
  auto initial = initial_.find(predicate);
  if (initial != initial_.end())
    for (Value atom : initial->second)
      if (may_match(atom, predicate, args)) out.insert(term_text(lisp::to_vector(lisp::cdr(atom))[position - 1]));
  if (unreadable_adds_) return std::nullopt;
  auto writers = writers_.find(predicate);
  if (writers == writers_.end()) return out;
  for (const Writer& w : writers->second) {
    if (w.args.size() != args.size()) continue;
    // What an effect argument can be: a constant, what the operator's task receives there
    // (no value at all: no task list reaches the operator, which is then never applied), or open.
    std::vector<Values> at;
    bool matches = true;
    for (const WrittenArg& x : w.args) {
      Values v;
      if (x.kind == WrittenArg::Kind::Constant) {
        v = Values{{x.text}, false};
      } else if (x.kind == WrittenArg::Kind::Other) {
        v = Values{{}, true};
      } else if (const Values* t = task_values(w.task, x.parameter)) {
        v = *t;
      } else {
        matches = false;  // the operator is never applied
        break;
      }
      const Arg& q = args[at.size()];
      if (!q.variable && !v.open && !v.constants.count(q.text)) matches = false;
      at.push_back(std::move(v));
    }
    if (!matches) continue;
    if (at[position - 1].open) return std::nullopt;
    out.insert(at[position - 1].constants.begin(), at[position - 1].constants.end());
  }
  return out;
}

void ArgumentValues::index_records() {
  const std::vector<RecordKind>& kinds = analysis_.kinds();
  records_.resize(kinds.size());
  for (size_t k = 0; k < kinds.size(); ++k) records_[k].resize(kinds[k].args.size());
  for (const InitialRecord& r : analysis_.initial_records())
    for (size_t i = 0; i < r.args.size() && i < records_[r.kind].size(); ++i) records_[r.kind][i].constants.insert(r.args[i]);
  for (const shop::Operator& op : domain_.operators) {
    if (!op.add_list.is_cons()) continue;
    std::map<std::string, size_t> parameters;
    size_t i = 0;
    for (Value a : ListRange(lisp::cdr(op.head))) {
      if (is_variable(a)) parameters.emplace(lisp::symbol_name(a), i);
      ++i;
    }
    std::set<std::string> fixed;
    for (const auto& [name, at] : parameters) fixed.insert(name);
    const std::string task = task_key(op.head);
    auto split = analysis_.split_effects(effect_atoms(op.add_list), fixed, analysis_.name_variables(op.precondition));
    for (const DomainAnalysis::EffectRecord& r : split.records) {
      std::vector<Slot> slots;
      std::map<Slot, std::string> classes;
      for (const auto& [atom, pos] : r.atoms) {
        slots.push_back({predicate_text(atom), pos, lisp::length(atom) - 1});
        Value first = lisp::car(lisp::cdr(atom));
        if (slots.back().arity == 2 && pos == 2 && !is_variable(first)) classes[slots.back()] = term_text(first);
      }
      std::optional<size_t> k = analysis_.kind_of(slots, classes);
      if (!k) continue;
      // What each fluent argument receives; an operator no task list reaches adds nothing.
      std::vector<Values> written;
      bool applied = true;
      for (auto [slot, at] : kinds[*k].args) {
        Values v{{}, true};
        for (const auto& [atom, pos] : r.atoms) {
          if (Slot{predicate_text(atom), pos, lisp::length(atom) - 1} != kinds[*k].slots[slot]) continue;
          Value x = lisp::to_vector(lisp::cdr(atom))[at - 1];
          if (!is_variable(x)) {
            v = Values{{term_text(x)}, false};
          } else if (auto p = parameters.find(lisp::symbol_name(x)); p != parameters.end()) {
            const Values* t = task_values(task, p->second);
            if (t == nullptr) applied = false;
            else v = *t;
          }
        }
        written.push_back(std::move(v));
      }
      if (!applied) continue;
      for (size_t j = 0; j < written.size(); ++j) {
        Values& into = records_[*k][j];
        into.open |= written[j].open;
        into.constants.insert(written[j].constants.begin(), written[j].constants.end());
      }
    }
  }
}

std::optional<std::set<std::string>> ArgumentValues::record_values(size_t kind, size_t position) const {
  if (kind >= records_.size() || position == 0 || position > records_[kind].size()) return std::nullopt;
  const Values& v = records_[kind][position - 1];
  if (v.open) return std::nullopt;
  return v.constants;
}

void ArgumentValues::index_facts() {
  for (Value atom : problem_.state)
    if (atom.is_cons()) initial_[predicate_text(atom)].push_back(atom);
  for (const shop::Operator& op : domain_.operators) {
    if (!op.add_list.is_nil() && !op.add_list.is_cons()) unreadable_adds_ = true;
    if (!op.add_list.is_cons()) continue;
    std::map<std::string, size_t> parameters;
    size_t i = 0;
    for (Value a : ListRange(lisp::cdr(op.head))) {
      if (is_variable(a)) parameters.emplace(term_text(a), i);
      ++i;
    }
    for (Value atom : effect_atoms(op.add_list)) {
      if (!atom.is_cons()) continue;
      Writer w{task_key(op.head), {}};
      for (Value x : ListRange(lisp::cdr(atom))) {
        if (!is_variable(x)) {
          w.args.push_back({WrittenArg::Kind::Constant, term_text(x), 0});
        } else if (auto p = parameters.find(term_text(x)); p != parameters.end()) {
          w.args.push_back({WrittenArg::Kind::Parameter, {}, p->second});
        } else {
          w.args.push_back({WrittenArg::Kind::Other, {}, 0});
        }
      }
      writers_[predicate_text(atom)].push_back(std::move(w));
    }
  }
}

}  // namespace sc::translators
