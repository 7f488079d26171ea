#pragma once
// What the translator learns about a SHOP2 domain and problem before writing anything:
// which axioms only make names or count steps, which predicates are step counters, which
// atoms form reified records, and which facts no operator changes.
//
// Reified records (the RACE idiom, thesis 3.4.2-3.4.3): an effect list that mentions a
// variable ?e that is not an argument of the operator in two or more atoms (or a fresh
// name ?e built with intern) describes one individual ?e by its atoms, e.g.
//   (Instance RobotAt ?e) (HasRobot ?e trixi1) (HasArea ?e ?to).
// The individual's name only joins these atoms; CHIMP fluents have identity of their own,
// so the atoms become one fluent whose arguments are the other arguments of the atoms. The
// atoms' (predicate, position of ?e) pairs are the record's *slots*. Records with the same
// slots are one kind, split further by the constant of a *class slot*: a binary slot with
// ?e last whose first argument is the same kind of constant in every creation, like
// (Instance RobotAt ?e). The kind's fluent is named after its class constants (ROBOTAT) or,
// without class slot, after its slots' predicates (INSTANCE_HASARMPOSTURE). Its argument
// order is that of the first effect list in the domain that mentions the kind: its atoms in
// list order, each atom's arguments left to right, class slots left out.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "shop/model/domain.hpp"
#include "translators/translation_report.hpp"

namespace sc::translators {

enum class AxiomRole : uint8_t {
  Equality,   // (:- (same ?x ?x) ()) : unification of its arguments
  FreshName,  // body only assigns (intern (format ...)) to some head variables
  Counter,    // body only assigns arithmetic on a head variable (1+, +, -)
  Logical,    // anything else: unfolded
};

struct Slot {
  std::string predicate;
  size_t position = 1;  // 1-based position of the individual
  size_t arity = 0;
  friend auto operator<=>(const Slot&, const Slot&) = default;
};

struct RecordKind {
  std::string name;
  std::vector<Slot> slots;                           // in the order of the first mention
  std::map<size_t, std::string> class_constant;      // slot index -> constant of its class slot
  std::vector<std::pair<size_t, size_t>> args;       // fluent arguments: (slot index, 1-based argument position)
  SourceLoc loc;
  // Index of a slot, or nullopt.
  [[nodiscard]] std::optional<size_t> slot_index(const Slot& s) const;
};

// One ground record of the initial state: a kind and its fluent arguments.
struct InitialRecord {
  size_t kind = 0;
  std::vector<std::string> args;
};

struct GroundAtom {
  std::string predicate;
  std::vector<std::string> args;
  SourceLoc loc;
};

class DomainAnalysis {
 public:
  // Reads effects from delete and add lists only: PDDL actions must have been rewritten
  // (translators/pddl_actions.hpp).
  DomainAnalysis(const shop::Domain& domain, const shop::Problem& problem, TranslationReport& report);

  [[nodiscard]] AxiomRole axiom_role(const std::string& name) const;
  // Head positions (0-based) an axiom of role FreshName/Counter assigns.
  [[nodiscard]] const std::set<size_t>& assigned_positions(const std::string& name) const;
  [[nodiscard]] const std::vector<const shop::Axiom*>& axioms_named(const std::string& name) const;
  [[nodiscard]] bool is_counter(const std::string& predicate) const { return counters_.count(predicate) != 0; }

  [[nodiscard]] const std::vector<RecordKind>& kinds() const { return kinds_; }
  // Kinds whose slots include every slot in `slots`.
  [[nodiscard]] std::vector<size_t> kinds_with(const std::set<Slot>& slots) const;
  // The kind an effect list's record creates (slots exactly `slots`, class constants as given).
  [[nodiscard]] std::optional<size_t> kind_of(const std::vector<Slot>& slots,
                                              const std::map<Slot, std::string>& class_constants) const;
  [[nodiscard]] bool is_record_slot(const Slot& s) const { return record_slots_.count(s) != 0; }

  // Kind arguments (1-based) that key a state variable: every operator that adds a record
  // of the kind deletes one with the same term there, and initial records differ there.
  // With the values the argument takes.
  struct StateVariableKey {
    size_t kind = 0;
    size_t position = 1;
    std::set<std::string> values;
    // Keys that hold a record at every moment: the initial records' keys, when every
    // operator that deletes a record of the kind adds one with the same key (empty if not).
    std::set<std::string> always_present;
  };
  // The state variable of a kind keyed at `position`, or nullptr.
  [[nodiscard]] const StateVariableKey* state_variable(size_t kind, size_t position) const;
  [[nodiscard]] const std::vector<StateVariableKey>& state_variables() const { return state_variables_; }
  // True when some operator creates records of the kind; else the initial records are all
  // there ever are (operators only delete them).
  [[nodiscard]] bool is_created(size_t kind) const { return created_.count(kind) != 0; }
  // Why a kind's argument keys no state variable ("!PUT adds a record of ON without deleting
  // one with the same argument 1"); "" when it does or the position is unknown.
  [[nodiscard]] std::string why_no_state_variable(size_t kind, size_t position) const;

  // Plain atoms: an atom that unifies with some plain effect pattern may change.
  [[nodiscard]] bool may_change(lisp::Value atom) const;
  // The same with some arguments fixed to constants (CHIMP spelling) by a binding:
  // (Instance ?type ?x) may change where (Instance Arm ?x) never does.
  [[nodiscard]] bool may_change(lisp::Value atom, const std::vector<std::optional<std::string>>& fixed) const;
  // Initial plain atoms (not part of a record), in problem order, and the records.
  [[nodiscard]] const std::vector<GroundAtom>& plain_facts() const { return plain_facts_; }
  [[nodiscard]] const std::vector<InitialRecord>& initial_records() const { return initial_records_; }
  // Plain initial facts that unify with `atom` (variables match anything).
  [[nodiscard]] std::vector<const GroundAtom*> facts_matching(lisp::Value atom) const;
  // Values a fluent argument can take: nullopt = not known to be finite (some effect writes
  // a variable there, or the position is unknown).
  [[nodiscard]] std::optional<std::set<std::string>> values_at(const std::string& fluent, size_t position) const;
  // Variables of a precondition that only name a new individual or a counter value.
  [[nodiscard]] std::set<std::string> name_variables(lisp::Value precondition) const;

  // The records an effect list describes: the individual variable and its atoms.
  struct EffectRecord {
    lisp::Value individual;
    std::vector<std::pair<lisp::Value, size_t>> atoms;  // atom, 1-based position of the individual
  };
  struct SplitEffects {
    std::vector<EffectRecord> records;
    std::vector<lisp::Value> plain;     // plain atoms
    std::vector<lisp::Value> counters;  // counter atoms (dropped)
  };
  // Splits plain atoms of an effect list (no forall) given the variables that may not be
  // individuals (operator arguments) and those that are fresh names.
  [[nodiscard]] SplitEffects split_effects(const std::vector<lisp::Value>& atoms, const std::set<std::string>& fixed,
                                           const std::set<std::string>& fresh) const;

 private:
  void classify_axioms();
  void find_counters();
  void build_kinds();
  void read_initial_state();
  void find_state_variables();

  const shop::Domain& domain_;
  const shop::Problem& problem_;
  TranslationReport& report_;
  std::map<std::string, AxiomRole> roles_;
  std::map<std::string, std::set<size_t>> assigned_;
  std::map<std::string, std::vector<const shop::Axiom*>> axioms_;
  std::set<std::string> counters_;
  std::vector<RecordKind> kinds_;
  std::set<Slot> record_slots_;
  std::vector<lisp::Value> plain_effects_;
  std::map<std::string, std::vector<lisp::Value>> effects_by_predicate_;  // predicate_text -> plain effects
  // The plain effects on `predicate` (CHIMP spelling), in domain order; none if it has none.
  [[nodiscard]] const std::vector<lisp::Value>& effects_of(const std::string& predicate) const;
  std::vector<GroundAtom> plain_facts_;
  std::vector<InitialRecord> initial_records_;
  std::vector<StateVariableKey> state_variables_;
  std::map<std::pair<size_t, size_t>, std::string> not_keyed_;
  std::set<size_t> created_;  // kinds some operator adds records of  // (kind, position) -> why_no_state_variable
  mutable std::map<std::pair<std::string, size_t>, std::optional<std::set<std::string>>> values_;  // cache
};

// The atoms of an effect list, forall bodies included, with each forall's bound variables.
std::vector<lisp::Value> effect_atoms(lisp::Value list);

}  // namespace sc::translators
