#pragma once
// SHOP preconditions -> CHIMP clauses, in two steps.
//
// 1. flatten: the logical form becomes a disjunction of literal lists. Axioms are unfolded
//    (one alternative per axiom definition; within a definition branch k carries the
//    negation of branches 1..k-1, SHOP's cut); (or ...) gives alternatives; equality axioms
//    such as (same ?x ?x) unify; name and counter axioms, counter atoms and
//    (assign ?v (intern ...)) vanish; (eval (member '?x '(a b))) restricts ?x;
//    (imply a b) is (or (not a) b); (forall vars cond test) is (not (cond (not test))).
// 2. resolve: the atoms about one record individual become one fluent of its kind (or a
//    plain atom, when the atoms may also be plain facts: then both are alternatives);
//    atoms no operator changes are compiled against the initial facts (one free variable:
//    Values; none: evaluated now; more: a static fluent); negations become NotValues,
//    VarDifferent, or Exclusions (no matching fluent while the task runs).
// What cannot be kept is reported at the form's location.
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lisp/value.hpp"
#include "support/limits.hpp"
#include "translators/argument_values.hpp"
#include "translators/clause.hpp"
#include "translators/domain_analysis.hpp"
#include "translators/lisp_tests.hpp"
#include "translators/translation_report.hpp"

namespace sc::translators {

// At most this many alternatives per condition; the rest are reported and left out.
constexpr size_t kMaxAlternatives = 256;
// A negation's ways out found per candidate of a variable are taken up to this many; more
// and the stricter exclusion is kept instead (ConditionCompiler::negate_rest).
constexpr size_t kMaxPerCandidateWays = 8;

class ConditionCompiler {
 public:
  using Solutions = std::vector<std::map<std::string, std::string>>;  // variable -> constant
  ConditionCompiler(const DomainAnalysis& analysis, TranslationReport& report) : analysis_(analysis), report_(report) {}

  // The alternatives under which `condition` holds. `bound` are the variables known before
  // it is evaluated (task arguments); they are never record individuals.
  std::vector<Clause> compile(lisp::Value condition, SourceLoc loc, const std::set<std::string>& bound);
  // The alternatives under which `condition` has no solution, given `bound` variables whose
  // records `context` describes (if-then-else: branch k carries this for branches < k).
  std::vector<Clause> compile_negation(lisp::Value condition, SourceLoc loc, const std::set<std::string>& bound,
                                       const Clause& context);
  // Ticked per unit of work that can add up (a join's rows); its hook enforces the limits.
  void set_ticker(Ticker* ticker) { ticker_ = ticker; }
  // The candidates of negated variables (nullptr: a negation over a variable that no fluent
  // key binds stays the stricter exclusion), and the new objects that kNewObject stands for.
  void set_argument_values(const ArgumentValues* values, std::function<std::set<std::string>()> new_objects) {
    values_ = values;
    new_objects_ = std::move(new_objects);
  }
  // Evaluates pure Lisp tests of preconditions (nullptr: every Lisp test is dropped), and
  // the head of the schema whose preconditions follow: its task's argument values are the
  // candidates of a test over its parameters.
  void set_lisp_tests(LispTests* tests) { tests_ = tests; }
  void set_head(lisp::Value head) { head_ = head; }
  // Whether clauses may keep disjunctions apart (Clause::checks): methods can check them
  // with helper tasks, operators cannot.
  void set_checks_allowed(bool allowed) { checks_allowed_ = allowed; }
  // Variables the schema passes to subtasks: they name objects, never record individuals.
  void set_task_variables(std::set<std::string> variables) { task_variables_ = std::move(variables); }
  // Variables the schema reads outside its precondition (a method's task list, an
  // operator's effects), CHIMP spelling, for the next compile(): a :first binding them is a
  // choice that matters (without this call, every variable is taken to be read).
  void set_outside_variables(std::set<std::string> variables) { outside_variables_ = std::move(variables); }
  // Solutions of a condition made only of static facts over variables not in `bound`
  // (nullopt when the condition reads anything else).
  std::optional<Solutions> static_solutions(lisp::Value condition, const std::set<std::string>& bound);
  // The joint solutions of static facts over the initial facts, each variable within
  // `values` where it has an entry; nullopt when a partial join grows too large.
  std::optional<Solutions> solve_statics(const std::vector<Pattern>& statics,
                                         const std::map<std::string, std::set<std::string>>& values) const;

 private:
  struct Literal {
    enum class Kind : uint8_t { Atom, Not, Member, Equal, Test } kind = Kind::Atom;
    // Atom: the atom; Not: the negated formula; Member/Equal: first term; Test: the pure
    // (eval ...) or (call ...) goal, which compile() turns into Member or removes.
    lisp::Value form;
    lisp::Value other;  // Equal: second term
    std::set<std::string> set;  // Member: the allowed constants
    SourceLoc loc;
    // Not: the negation of an earlier axiom branch (SHOP's cut). Under a negation of the
    // whole disjunction it is implied by the negation of that earlier branch's alternative.
    bool cut = false;
    // Produced by unfolding an axiom (SHOP solves axiom bodies for all answers, in order).
    bool in_axiom = false;
  };
  using Conj = std::vector<Literal>;
  // Variable -> term it was unified with (by text); constants are never keys.
  using Binding = std::map<std::string, Arg>;

  std::vector<Conj> flatten(lisp::Value goal, SourceLoc loc);
  std::vector<Conj> flatten_axiom(lisp::Value call, SourceLoc loc);
  // (:first goals...): one alternative per static choice in SHOP's order (first_binding.cpp).
  std::vector<Conj> flatten_first(lisp::Value goals, SourceLoc loc);
  // A conjunction of compile() or of a negated form, before it is resolved or negated: each
  // Test becomes the Member restriction of its one unknown variable to the candidates that
  // pass it, or is evaluated away when it has none; a test that cannot be computed is
  // dropped (reported; `negated`: the drop makes the domain stricter, not more permissive).
  // nullopt: a test is false, so is the conjunction.
  // flatten(), then settle_tests() on each conjunction (those with a false test left out).
  std::vector<Conj> flatten_settled(lisp::Value form, SourceLoc loc, const std::set<std::string>& bound,
                                    const Binding& binding, bool negated);
  std::optional<Conj> settle_tests(Conj conj, const std::set<std::string>& bound, const Binding& outer, bool negated);
  void drop_test(const Literal& test, bool negated);
  std::vector<Clause> resolve(const Conj& conj, const std::set<std::string>& bound, const Binding& outer,
                              const Clause* context);
  std::vector<Clause> negate(lisp::Value form, SourceLoc loc, const std::set<std::string>& bound,
                             const Binding& binding, const Clause& context);
  std::vector<Clause> negate_conj(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                  const Binding& binding, const Clause& context);
  std::vector<Clause> negate_rest(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                  const Binding& binding, const Clause& context);
  std::optional<std::vector<Clause>> negate_nested(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                                   const Binding& binding, const Clause& context);
  // The literal's variables (resolved) that are not bound.
  [[nodiscard]] std::set<std::string> free_variables(const Literal& l, const std::set<std::string>& bound,
                                                     const Binding& binding) const;
  // The conjunction's parts that share no unbound variable.
  [[nodiscard]] std::vector<Conj> independent_parts(const Conj& conj, const std::set<std::string>& bound,
                                                    const Binding& binding) const;
  // not (A and B) with A, B independent parts: (not A) or (not B); nullopt for one part.
  std::optional<std::vector<Clause>> negate_apart(const Conj& conj, SourceLoc loc, const std::set<std::string>& bound,
                                                  const Binding& binding, const Clause& context);
  // not (X(x) and X(y) and x != y) as "at most one x with X(x)" (negate_at_most_one.cpp).
  std::optional<std::vector<Clause>> negate_at_most_one(const Conj& conj, SourceLoc loc,
                                                        const std::set<std::string>& bound, const Binding& binding,
                                                        const Clause& context);
  std::optional<std::vector<Clause>> negate_per_candidate(const Conj& conj, SourceLoc loc,
                                                          const std::set<std::string>& bound, const Binding& binding,
                                                          const Clause& context);
  // The candidates of the conjunction's free variable that has the fewest, or nullopt.
  std::optional<std::pair<std::string, std::set<std::string>>> fewest_candidates(const Conj& conj,
                                                                                 const std::set<std::string>& bound,
                                                                                 const Binding& binding) const;
  std::optional<std::vector<Clause>> negate_state_variables(const Conj& conj, SourceLoc loc,
                                                            const std::set<std::string>& bound, const Binding& binding,
                                                            const Clause& context, bool joins_only = false);
  // The ways to make `positive` false. With `exploded`, a condition with too many static
  // solutions to state sets it and yields none (else that is reported and kept as false).
  std::vector<Clause> exclude(const Clause& positive, SourceLoc loc, const std::set<std::string>& bound,
                              bool* exploded = nullptr);
  std::vector<Clause> exclude_part(const std::vector<Pattern>& patterns,
                                   const std::map<std::string, std::set<std::string>>& free_values,
                                   const std::map<std::string, std::string>& when, SourceLoc loc,
                                   const std::set<std::string>& bound, bool* exploded);
  // The terms an atom about a record of `context` compares with the record's: (the atom's
  // term, the record's term) per attribute; nullopt when such an atom never describes it.
  [[nodiscard]] std::optional<std::vector<std::pair<Arg, Arg>>> record_attributes(lisp::Value atom,
                                                                                const std::string& individual,
                                                                                const Binding& binding,
                                                                                const Clause& context) const;
  std::vector<Clause> attribute_differs(lisp::Value atom, const std::string& individual, const Binding& binding,
                                        const std::set<std::string>& bound, const Clause& context);
  // A conjunction of atoms about records `held` binds, as tests of their values; nullopt
  // when some literal is not such an atom or is not a test.
  [[nodiscard]] std::optional<std::vector<Clause>> held_record_tests(const Conj& conj, const Binding& binding,
                                                                     const std::set<std::string>& bound,
                                                                     const Clause& held, const Clause& context) const;
  // The atom holds of the record: tests on the record's values (none if it never holds);
  // nullopt when it would bind a variable rather than test one.
  [[nodiscard]] std::optional<std::vector<Clause>> attribute_equals(lisp::Value atom, const std::string& individual,
                                                                    const Binding& binding,
                                                                    const std::set<std::string>& bound,
                                                                    const Clause& context) const;

  // True when an effect may change `atom` with the binding's constants in place.
  [[nodiscard]] bool may_change(lisp::Value atom, const Binding& binding) const;
  // True when `atom` describes a record individual of `conj`: a variable of it sits in a
  // record slot here and everywhere else in `conj`. Such an atom is part of a fluent, even
  // when no effect writes its own pattern.
  bool names_record(lisp::Value atom, const Conj& conj, const Binding& binding) const;
  // False when an atom at `slot` of a `kind` record has a constant where the kind's records
  // never hold it (ArgumentValues::record_values): the atom is then no such record's.
  bool holds_constants(size_t kind, size_t slot, const std::vector<lisp::Value>& atom_args,
                       const Binding& binding) const;
  // True when the values of the class (first) argument at `slot` of `kind` are known.
  bool class_values_known(size_t kind, size_t slot) const;
  // True when `constant`, at `slot`, is the class constant of a kind other than `kind`.
  bool class_of_other_kind(size_t kind, const Slot& slot, const std::string& constant) const;
  Arg arg(lisp::Value term, const Binding& binding) const;
  // The term the variable `name` is unified with, following the binding's chain.
  static Arg resolve(std::string name, const Binding& binding);
  std::string fresh(const std::string& stem);
  // A negated condition whose static solutions exceed the cap: `exploded` set, or reported.
  std::vector<Clause> too_many_solutions(SourceLoc loc, bool* exploded);

  const DomainAnalysis& analysis_;
  TranslationReport& report_;
  std::vector<std::string> axiom_stack_;
  std::set<std::string> task_variables_;
  size_t fresh_counter_ = 0;
  size_t exclusion_groups_ = 0;  // Exclusion::group ids handed out
  Ticker* ticker_ = nullptr;
  const ArgumentValues* values_ = nullptr;
  std::function<std::set<std::string>()> new_objects_;
  bool checks_allowed_ = false;
  // The variables bound before the precondition compile() works on (nullptr elsewhere),
  // and that precondition.
  const std::set<std::string>* first_bound_ = nullptr;
  lisp::Value first_condition_;
  // Variables the schema reads outside its precondition (set_outside_variables); nullopt:
  // not known, every variable may be read.
  std::optional<std::set<std::string>> outside_variables_;
  LispTests* tests_ = nullptr;
  lisp::Value head_;
  // flatten() keeps pure Lisp tests as Test literals (only under flatten_settled(), which
  // settles them; :first and static_solutions() drop them).
  bool keep_tests_ = false;
};

// The conjunction of two disjunctions of clauses.
std::vector<Clause> conjoin(const std::vector<Clause>& a, const std::vector<Clause>& b);

}  // namespace sc::translators
