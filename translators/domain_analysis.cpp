#include "translators/domain_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "lisp/printer.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

// The goals of an axiom body or precondition written as a list of goals or as one goal.
std::vector<Value> goals_of(Value body) {
  if (body.is_nil()) return {};
  if (body.is_cons() && lisp::car(body).is_cons()) return lisp::to_vector(body);
  return {body};
}

bool mentions_symbol(Value form, const std::set<std::string>& names) {
  if (form.is_symbol()) return names.count(lisp::symbol_name(form)) != 0;
  if (!form.is_cons()) return false;
  for (Value x : ListRange(form))
    if (mentions_symbol(x, names)) return true;
  return false;
}

const std::set<std::string> kNameBuilders = {"INTERN", "FORMAT", "MAKE-SYMBOL", "GENSYM", "CONCATENATE"};
const std::set<std::string> kArithmetic = {"1+", "1-", "+", "-"};

// Role of (assign ?v expr): fresh name, counter step, or neither.
std::optional<AxiomRole> assign_role(Value goal) {
  if (!head_is(goal, "ASSIGN") || lisp::length(goal) != 3) return std::nullopt;
  Value expr = lisp::car(lisp::cdr(lisp::cdr(goal)));
  if (mentions_symbol(expr, kNameBuilders)) return AxiomRole::FreshName;
  if (expr.is_cons() && lisp::car(expr).is_symbol() && kArithmetic.count(lisp::symbol_name(lisp::car(expr))))
    return AxiomRole::Counter;
  return std::nullopt;
}

bool is_number_text(const std::string& s) {
  return !s.empty() && (std::isdigit(static_cast<unsigned char>(s[0])) || (s[0] == '-' && s.size() > 1));
}

}  // namespace

std::vector<Value> effect_atoms(Value list) {
  std::vector<Value> out;
  if (!list.is_cons()) return out;
  for (Value item : ListRange(list)) {
    if (head_is(item, "FORALL") && lisp::length(item) == 4) {
      for (Value a : ListRange(lisp::car(lisp::cdr(lisp::cdr(lisp::cdr(item)))))) out.push_back(a);
    } else if (item.is_cons() && lisp::car(item).is_symbol() && !lisp::symbol_info(lisp::car(item)).keyword) {
      out.push_back(item);
    }
  }
  return out;
}

std::optional<size_t> RecordKind::slot_index(const Slot& s) const {
  for (size_t i = 0; i < slots.size(); ++i)
    if (slots[i] == s) return i;
  return std::nullopt;
}

DomainAnalysis::DomainAnalysis(const shop::Domain& domain, const shop::Problem& problem, TranslationReport& report)
    : domain_(domain), problem_(problem), report_(report) {
  classify_axioms();
  find_counters();
  build_kinds();
  read_initial_state();
  find_state_variables();
}

void DomainAnalysis::classify_axioms() {
  for (const shop::Axiom& ax : domain_.axioms) axioms_[head_name(ax.head)].push_back(&ax);
  for (const auto& [name, defs] : axioms_) {
    AxiomRole role = AxiomRole::Logical;
    std::set<size_t> assigned;
    bool first = true, agree = true;
    for (const shop::Axiom* ax : defs) {
      std::vector<Value> head_args = lisp::to_vector(lisp::cdr(ax->head));
      for (const shop::Branch& b : ax->branches) {
        std::vector<Value> goals = goals_of(b.precondition);
        std::optional<AxiomRole> r;
        if (goals.empty()) {
          std::set<std::string> seen;
          bool repeated = false;
          for (Value a : head_args) repeated |= is_variable(a) && !seen.insert(lisp::symbol_name(a)).second;
          if (repeated && defs.size() == 1 && ax->branches.size() == 1) r = AxiomRole::Equality;
        } else if (goals.size() == 1) {
          r = assign_role(goals[0]);
          if (r) {
            Value var = lisp::car(lisp::cdr(goals[0]));
            for (size_t i = 0; i < head_args.size(); ++i)
              if (lisp::equal(head_args[i], var)) assigned.insert(i);
          }
        }
        if (!r || (!first && *r != role)) agree = false;
        if (r) role = *r;
        first = false;
      }
    }
    roles_[name] = agree ? role : AxiomRole::Logical;
    if (agree && (role == AxiomRole::FreshName || role == AxiomRole::Counter)) assigned_[name] = assigned;
  }
}

AxiomRole DomainAnalysis::axiom_role(const std::string& name) const {
  auto it = roles_.find(name);
  return it == roles_.end() ? AxiomRole::Logical : it->second;
}

const std::set<size_t>& DomainAnalysis::assigned_positions(const std::string& name) const {
  static const std::set<size_t> none;
  auto it = assigned_.find(name);
  return it == assigned_.end() ? none : it->second;
}

const std::vector<const shop::Axiom*>& DomainAnalysis::axioms_named(const std::string& name) const {
  static const std::vector<const shop::Axiom*> none;
  auto it = axioms_.find(name);
  return it == axioms_.end() ? none : it->second;
}

namespace {

// Variables a precondition assigns through (assign ...) or name/counter axioms, by role.
void collect_assigned(Value form, const DomainAnalysis& analysis, std::map<std::string, AxiomRole>& out) {
  if (!form.is_cons()) return;
  if (std::optional<AxiomRole> r = assign_role(form)) {
    Value v = lisp::car(lisp::cdr(form));
    if (is_variable(v)) out[lisp::symbol_name(v)] = *r;
    return;
  }
  std::string name = head_name(form);
  AxiomRole role = name.empty() ? AxiomRole::Logical : analysis.axiom_role(name);
  if (role == AxiomRole::FreshName || role == AxiomRole::Counter) {
    std::vector<Value> args = lisp::to_vector(lisp::cdr(form));
    for (size_t i : analysis.assigned_positions(name))
      if (i < args.size() && is_variable(args[i])) out[lisp::symbol_name(args[i])] = role;
    return;
  }
  for (Value x : ListRange(form)) collect_assigned(x, analysis, out);
}

}  // namespace

std::set<std::string> DomainAnalysis::name_variables(Value precondition) const {
  std::map<std::string, AxiomRole> assigned;
  collect_assigned(precondition, *this, assigned);
  std::set<std::string> out;
  for (const auto& [v, role] : assigned) out.insert(v);
  return out;
}

void DomainAnalysis::find_counters() {
  for (const shop::Operator& op : domain_.operators) {
    std::map<std::string, AxiomRole> assigned;
    collect_assigned(op.precondition, *this, assigned);
    for (Value atom : effect_atoms(op.add_list)) {
      for (Value arg : ListRange(lisp::cdr(atom))) {
        auto it = is_variable(arg) ? assigned.find(lisp::symbol_name(arg)) : assigned.end();
        if (it != assigned.end() && it->second == AxiomRole::Counter) counters_.insert(predicate_text(atom));
      }
    }
  }
}

DomainAnalysis::SplitEffects DomainAnalysis::split_effects(const std::vector<Value>& atoms,
                                                           const std::set<std::string>& fixed,
                                                           const std::set<std::string>& fresh) const {
  SplitEffects out;
  std::map<std::string, size_t> uses;
  for (Value atom : atoms)
    for (Value arg : ListRange(lisp::cdr(atom)))
      if (is_variable(arg)) ++uses[lisp::symbol_name(arg)];
  auto individual = [&](Value arg) {
    if (!is_variable(arg)) return false;
    const std::string& n = lisp::symbol_name(arg);
    return !fixed.count(n) && (fresh.count(n) || uses[n] >= 2);
  };
  std::map<std::string, size_t> record_of;
  for (Value atom : atoms) {
    if (is_counter(predicate_text(atom))) {
      out.counters.push_back(atom);
      continue;
    }
    size_t pos = 1;
    bool placed = false;
    for (Value arg : ListRange(lisp::cdr(atom))) {
      if (individual(arg)) {
        auto [it, added] = record_of.try_emplace(lisp::symbol_name(arg), out.records.size());
        if (added) out.records.push_back({arg, {}});
        out.records[it->second].atoms.emplace_back(atom, pos);
        placed = true;
        break;
      }
      ++pos;
    }
    if (!placed) out.plain.push_back(atom);
  }
  return out;
}

namespace {

struct Occurrence {
  std::vector<Slot> slots;
  std::vector<std::pair<Value, size_t>> atoms;
  bool from_add = false;
  SourceLoc loc;
};

Slot slot_of(Value atom, size_t pos) { return {predicate_text(atom), pos, lisp::length(atom) - 1}; }

bool is_class_shaped(const Slot& s) { return s.arity == 2 && s.position == 2; }

// The variables of an operator head (never record individuals), as SHOP spells them.
std::set<std::string> argument_names(Value head) {
  std::set<std::string> out;
  for (Value a : ListRange(lisp::cdr(head)))
    if (is_variable(a)) out.insert(lisp::symbol_name(a));
  return out;
}

}  // namespace

void DomainAnalysis::build_kinds() {
  std::vector<Occurrence> occurrences;
  for (const shop::Operator& op : domain_.operators) {
    std::set<std::string> fixed = argument_names(op.head);
    std::set<std::string> fresh = name_variables(op.precondition);
    for (Value list : {op.add_list, op.delete_list}) {
      SplitEffects split = split_effects(effect_atoms(list), fixed, fresh);
      for (const EffectRecord& r : split.records) {
        Occurrence o;
        for (const auto& [atom, pos] : r.atoms) o.slots.push_back(slot_of(atom, pos));
        o.atoms = r.atoms;
        o.from_add = list == op.add_list;
        o.loc = op.loc;
        occurrences.push_back(std::move(o));
      }
      for (Value atom : split.plain) {
        plain_effects_.push_back(atom);
        effects_by_predicate_[predicate_text(atom)].push_back(atom);
      }
    }
  }
  // Group by slot set; split by the constants of class-shaped slots constant everywhere.
  std::map<std::set<Slot>, std::vector<size_t>> by_slots;
  std::vector<std::set<Slot>> order;
  for (size_t i = 0; i < occurrences.size(); ++i) {
    std::set<Slot> key(occurrences[i].slots.begin(), occurrences[i].slots.end());
    if (key.size() != occurrences[i].slots.size()) continue;  // a slot twice: not a record
    auto [it, added] = by_slots.try_emplace(key);
    if (added) order.push_back(key);
    it->second.push_back(i);
  }
  auto argument_of = [](const Occurrence& o, const Slot& s, size_t position) -> Value {
    for (const auto& [atom, pos] : o.atoms)
      if (slot_of(atom, pos) == s) return lisp::to_vector(lisp::cdr(atom))[position - 1];
    return lisp::NIL;
  };
  for (const std::set<Slot>& key : order) {
    const std::vector<size_t>& occ = by_slots[key];
    bool has_add = std::any_of(occ.begin(), occ.end(), [&](size_t i) { return occurrences[i].from_add; });
    if (!has_add) {  // deleted only: a part of a created kind, or a kind of its own
      bool part = false;
      for (const auto& [other, idx] : by_slots)
        part |= other != key && std::includes(other.begin(), other.end(), key.begin(), key.end()) &&
                std::any_of(idx.begin(), idx.end(), [&](size_t i) { return occurrences[i].from_add; });
      if (part) continue;
    }
    const Occurrence& first = occurrences[occ.front()];
    std::vector<size_t> class_slots;
    for (size_t s = 0; s < first.slots.size(); ++s) {
      if (!is_class_shaped(first.slots[s])) continue;
      bool constant = std::all_of(occ.begin(), occ.end(), [&](size_t i) {
        return !is_variable(argument_of(occurrences[i], first.slots[s], 1));
      });
      if (constant) class_slots.push_back(s);
    }
    std::map<std::vector<std::string>, size_t> split;
    for (size_t i : occ) {
      std::vector<std::string> constants;
      for (size_t s : class_slots) constants.push_back(term_text(argument_of(occurrences[i], first.slots[s], 1)));
      auto [it, added] = split.try_emplace(constants, kinds_.size());
      if (!added) continue;
      RecordKind kind;
      kind.slots = first.slots;
      kind.loc = occurrences[i].loc;
      for (size_t k = 0; k < class_slots.size(); ++k) kind.class_constant[class_slots[k]] = constants[k];
      for (size_t s = 0; s < kind.slots.size(); ++s) {
        if (kind.class_constant.count(s)) continue;
        for (size_t p = 1; p <= kind.slots[s].arity; ++p)
          if (p != kind.slots[s].position) kind.args.emplace_back(s, p);
      }
      std::string name;
      if (!constants.empty()) {
        for (const auto& c : constants) name += (name.empty() ? "" : "_") + c;
      } else {
        for (const Slot& s : kind.slots) name += (name.empty() ? "" : "_") + s.predicate;
      }
      kind.name = name;
      kinds_.push_back(std::move(kind));
    }
  }
  // Unique names, never the name of a plain predicate.
  std::set<std::string> taken;
  for (Value atom : plain_effects_) taken.insert(predicate_text(atom));
  for (Value atom : problem_.state) taken.insert(predicate_text(atom));
  for (RecordKind& k : kinds_) {
    std::string base = k.name;
    for (int n = 2; taken.count(k.name); ++n) k.name = fmt::format("{}_R{}", base, n);
    taken.insert(k.name);
    for (const Slot& s : k.slots) record_slots_.insert(s);
    report_.exact(Construct::ReifiedFluent, k.loc);
  }
}

std::optional<size_t> DomainAnalysis::kind_of(const std::vector<Slot>& slots,
                                              const std::map<Slot, std::string>& class_constants) const {
  std::set<Slot> key(slots.begin(), slots.end());
  for (size_t k = 0; k < kinds_.size(); ++k) {
    const RecordKind& kind = kinds_[k];
    if (std::set<Slot>(kind.slots.begin(), kind.slots.end()) != key) continue;
    bool match = true;
    for (const auto& [s, c] : kind.class_constant) {
      auto it = class_constants.find(kind.slots[s]);
      match &= it == class_constants.end() || it->second == c;
    }
    if (match) return k;
  }
  return std::nullopt;
}

std::vector<size_t> DomainAnalysis::kinds_with(const std::set<Slot>& slots) const {
  std::vector<size_t> out;
  for (size_t k = 0; k < kinds_.size(); ++k) {
    std::set<Slot> have(kinds_[k].slots.begin(), kinds_[k].slots.end());
    if (std::includes(have.begin(), have.end(), slots.begin(), slots.end())) out.push_back(k);
  }
  return out;
}

void DomainAnalysis::read_initial_state() {
  std::vector<GroundAtom> atoms;
  for (size_t i = 0; i < problem_.state.size(); ++i) {
    Value atom = problem_.state[i];
    if (!atom.is_cons()) continue;
    GroundAtom g{predicate_text(atom), {}, i < problem_.state_locs.size() ? problem_.state_locs[i] : problem_.loc};
    for (Value arg : ListRange(lisp::cdr(atom))) g.args.push_back(term_text(arg));
    atoms.push_back(std::move(g));
  }
  std::map<std::string, std::vector<std::pair<size_t, size_t>>> uses;  // constant -> (atom, position)
  std::vector<std::string> constants;
  for (size_t i = 0; i < atoms.size(); ++i)
    for (size_t p = 0; p < atoms[i].args.size(); ++p) {
      const std::string& c = atoms[i].args[p];
      if (is_number_text(c)) continue;
      auto [it, added] = uses.try_emplace(c);
      if (added) constants.push_back(c);
      it->second.emplace_back(i, p + 1);
    }
  std::vector<bool> consumed(atoms.size(), false);
  for (const std::string& c : constants) {
    const auto& u = uses[c];
    std::vector<Slot> slots;
    std::map<Slot, std::string> classes;
    for (auto [i, p] : u) {
      Slot s{atoms[i].predicate, p, atoms[i].args.size()};
      slots.push_back(s);
      if (is_class_shaped(s)) classes[s] = atoms[i].args[0];
    }
    if (std::set<Slot>(slots.begin(), slots.end()).size() != slots.size()) continue;
    std::optional<size_t> k = kind_of(slots, classes);
    if (!k) continue;
    const RecordKind& kind = kinds_[*k];
    bool classes_match = true;
    for (const auto& [s, constant] : kind.class_constant) classes_match &= classes[kind.slots[s]] == constant;
    if (!classes_match) continue;
    InitialRecord record{*k, {}};
    for (auto [s, p] : kind.args)
      for (auto [i, pos] : u)
        if (Slot{atoms[i].predicate, pos, atoms[i].args.size()} == kind.slots[s]) record.args.push_back(atoms[i].args[p - 1]);
    for (auto [i, pos] : u) consumed[i] = true;
    initial_records_.push_back(std::move(record));
  }
  for (size_t i = 0; i < atoms.size(); ++i)
    if (!consumed[i] && !is_counter(atoms[i].predicate)) plain_facts_.push_back(atoms[i]);
}

void DomainAnalysis::find_state_variables() {
  // Each operator's created and deleted records per kind, as their fluent arguments.
  struct Effects {
    std::vector<std::vector<std::string>> added, deleted;
  };
  std::vector<std::map<size_t, Effects>> per_operator;
  std::vector<std::string> operator_names;
  for (const shop::Operator& op : domain_.operators) {
    operator_names.push_back(predicate_text(op.head));
    std::set<std::string> fixed = argument_names(op.head);
    std::set<std::string> fresh = name_variables(op.precondition);
    std::map<size_t, Effects> effects;
    for (Value list : {op.add_list, op.delete_list}) {
      for (const EffectRecord& r : split_effects(effect_atoms(list), fixed, fresh).records) {
        std::vector<Slot> slots;
        std::map<Slot, std::string> classes;
        for (const auto& [atom, pos] : r.atoms) {
          slots.push_back(slot_of(atom, pos));
          Value first = lisp::car(lisp::cdr(atom));
          if (is_class_shaped(slots.back()) && !is_variable(first)) classes[slots.back()] = term_text(first);
        }
        std::optional<size_t> k = kind_of(slots, classes);
        if (!k) continue;
        std::vector<std::string> args;
        for (auto [s, p] : kinds_[*k].args)
          for (const auto& [atom, pos] : r.atoms)
            if (slot_of(atom, pos) == kinds_[*k].slots[s]) args.push_back(term_text(lisp::to_vector(lisp::cdr(atom))[p - 1]));
        (list == op.add_list ? effects[*k].added : effects[*k].deleted).push_back(std::move(args));
      }
    }
    per_operator.push_back(std::move(effects));
  }
  for (const auto& effects : per_operator)
    for (const auto& [k, e] : effects)
      if (!e.added.empty()) created_.insert(k);
  for (size_t k = 0; k < kinds_.size(); ++k) {
    for (size_t i = 0; i < kinds_[k].args.size(); ++i) {
      bool key = true, replaced = true;
      std::string why;  // the first reason it is no key
      std::set<std::string> values;
      for (const InitialRecord& r : initial_records_)
        if (r.kind == k && !values.insert(r.args[i]).second && key) {
          key = false;
          why = fmt::format("two initial records of {} hold {} at argument {}", kinds_[k].name, r.args[i], i + 1);
        }
      std::set<std::string> initial = values;
      auto same_key = [i](const std::vector<std::vector<std::string>>& records, const std::vector<std::string>& r) {
        return std::any_of(records.begin(), records.end(),
                           [&](const auto& d) { return d.size() == r.size() && d[i] == r[i]; });
      };
      for (size_t o = 0; o < per_operator.size(); ++o) {
        auto it = per_operator[o].find(k);
        if (it == per_operator[o].end()) continue;
        for (const auto& added : it->second.added) {
          if (key && !same_key(it->second.deleted, added)) {
            key = false;
            why = fmt::format("{} adds a record of {} without deleting one with the same argument {}", operator_names[o],
                              kinds_[k].name, i + 1);
          }
          if (added[i].empty() || added[i][0] != '?') values.insert(added[i]);
        }
        for (const auto& deleted : it->second.deleted) replaced &= same_key(it->second.added, deleted);
      }
      if (key && values.empty()) why = fmt::format("no record of {} holds a constant at argument {}", kinds_[k].name, i + 1);
      if (key && !values.empty())
        state_variables_.push_back({k, i + 1, values, replaced ? initial : std::set<std::string>{}});
      else
        not_keyed_[{k, i + 1}] = why;
    }
  }
}

std::string DomainAnalysis::why_no_state_variable(size_t kind, size_t position) const {
  auto it = not_keyed_.find({kind, position});
  return it == not_keyed_.end() ? std::string() : it->second;
}

const DomainAnalysis::StateVariableKey* DomainAnalysis::state_variable(size_t kind, size_t position) const {
  for (const StateVariableKey& sv : state_variables_)
    if (sv.kind == kind && sv.position == position) return &sv;
  return nullptr;
}

const std::vector<Value>& DomainAnalysis::effects_of(const std::string& predicate) const {
  static const std::vector<Value> kNone;
  auto it = effects_by_predicate_.find(predicate);
  return it == effects_by_predicate_.end() ? kNone : it->second;
}

bool DomainAnalysis::may_change(Value atom) const { return may_change(atom, {}); }

bool DomainAnalysis::may_change(Value atom, const std::vector<std::optional<std::string>>& fixed) const {
  const std::vector<Value>& effects = effects_of(predicate_text(atom));
  return std::any_of(effects.begin(), effects.end(), [&](Value p) {
    if (lisp::length(p) != lisp::length(atom)) return false;
    size_t i = 0;
    for (Value a = lisp::cdr(p), b = lisp::cdr(atom); a.is_cons() && b.is_cons(); a = lisp::cdr(a), b = lisp::cdr(b), ++i) {
      Value x = lisp::car(a), y = lisp::car(b);
      if (is_variable(x)) continue;
      std::optional<std::string> y_text = i < fixed.size() && fixed[i] ? fixed[i]
                                          : is_variable(y)            ? std::nullopt
                                                                      : std::optional<std::string>(term_text(y));
      if (y_text && term_text(x) != *y_text) return false;
    }
    return true;
  });
}

std::vector<const GroundAtom*> DomainAnalysis::facts_matching(Value atom) const {
  std::vector<const GroundAtom*> out;
  std::string pred = predicate_text(atom);
  std::vector<Value> args = lisp::to_vector(lisp::cdr(atom));
  for (const GroundAtom& g : plain_facts_) {
    if (g.predicate != pred || g.args.size() != args.size()) continue;
    bool ok = true;
    for (size_t i = 0; i < args.size() && ok; ++i) ok = is_variable(args[i]) || term_text(args[i]) == g.args[i];
    if (ok) out.push_back(&g);
  }
  return out;
}

std::optional<std::set<std::string>> DomainAnalysis::values_at(const std::string& fluent, size_t position) const {
  auto key = std::make_pair(fluent, position);
  auto it = values_.find(key);
  if (it != values_.end()) return it->second;
  std::set<std::string> out;
  bool open = false;
  for (size_t k = 0; k < kinds_.size(); ++k) {
    if (kinds_[k].name != fluent) continue;
    if (position == 0 || position > kinds_[k].args.size()) return std::nullopt;
    for (const InitialRecord& r : initial_records_)
      if (r.kind == k) out.insert(r.args[position - 1]);
    open = true;  // created records take values from operator variables
  }
  for (const GroundAtom& g : plain_facts_)
    if (g.predicate == fluent && position <= g.args.size()) out.insert(g.args[position - 1]);
  for (Value p : effects_of(fluent)) {
    std::vector<Value> args = lisp::to_vector(lisp::cdr(p));
    if (position > args.size()) continue;
    if (is_variable(args[position - 1])) open = true;
    else out.insert(term_text(args[position - 1]));
  }
  std::optional<std::set<std::string>> result;
  if (!open) result = out;
  values_[key] = result;
  return result;
}

}  // namespace sc::translators
