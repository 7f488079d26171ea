#pragma once
// Which constants can stand at an argument of a fact in any state SHOP2 reaches from the
// problem: a finite over-approximation, or "open" (nullopt) when nothing bounds it.
//
// A task argument takes the constants the problem's tasks and the method task lists pass
// there: a constant passes itself, a method's head variable passes what the method's task
// receives at that position, and a fresh name (new_constant) passes a new object of the
// translation's pool (`kNewObject` stands for all of them), and a variable the precondition
// binds in a fact it requires (a top-level conjunct that is no axiom, also under :first and
// :sort-by, or in the body of a one-branch axiom called there) passes what facts of
// that predicate can hold there. Any other variable makes the argument open. A fact argument takes what the initial
// facts hold there and what add effects write there: a constant, or what the operator's
// task receives at that argument.
//
// The translator uses it to rewrite a negation "no ?x with P(?x)" as "P(c) is false for
// every candidate c" when no fluent of the condition is keyed by a known term.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "shop/model/domain.hpp"
#include "translators/clause.hpp"
#include "translators/domain_analysis.hpp"

namespace sc::translators {

// Stands for the translation's new objects in a set of candidate constants.
inline constexpr std::string_view kNewObject = "?NEW-OBJECT";

class ArgumentValues {
 public:
  // `poll` is called once per method and round of the propagation (the translation's limits).
  ArgumentValues(const shop::Domain& domain, const shop::Problem& problem, const DomainAnalysis& analysis,
                 std::function<void()> poll = {});

  // Constants at 1-based `position` of the facts that can match `predicate(args)` (a variable
  // argument matches anything); nullopt when open.
  [[nodiscard]] std::optional<std::set<std::string>> fact_values(const std::string& predicate,
                                                                 const std::vector<Arg>& args, size_t position) const;
  // Constants the task atom `head`'s task receives at 0-based `position`; nullopt when open
  // or when no task list reaches the task.
  [[nodiscard]] std::optional<std::set<std::string>> task_argument_values(lisp::Value head, size_t position) const;
  // Constants a record kind's fluent argument (1-based `position`, as RecordKind::args) can
  // hold: the initial records' and what the operators that create a record of the kind write
  // there (a constant, or what the operator's task receives); nullopt when open. Unlike
  // fact_values it tells kinds apart that share a slot predicate: the arm-posture records'
  // class is never `Arm`, though (Instance Arm leftArm1) is a fact.
  [[nodiscard]] std::optional<std::set<std::string>> record_values(size_t kind, size_t position) const;
  // Narrows `candidates` (variable -> constants) by one atom: every variable argument that
  // `open` accepts takes at most the fact values there (a first sighting sets them).
  void narrow(std::map<std::string, std::set<std::string>>& candidates, const std::string& predicate,
              const std::vector<Arg>& args, const std::function<bool(const std::string&)>& open) const;

 private:
  struct Values {
    std::set<std::string> constants;
    bool open = false;
  };
  using TaskSlot = std::pair<std::string, size_t>;  // "NAME/arity", 0-based position

  void propagate(const shop::Domain& domain, const shop::Problem& problem);
  // Adds what the task atoms of `tasks` pass, given the variables' values; true on change.
  bool pass(const std::vector<lisp::Value>& tasks, const std::map<std::string, Values>& variables);
  [[nodiscard]] const Values* task_values(const std::string& task, size_t position) const;
  // Adds, for each variable not yet in `variables` that one of `facts` (atoms a precondition
  // requires) mentions, the values those facts allow.
  void bind_by_facts(const std::vector<lisp::Value>& facts, std::map<std::string, Values>& variables) const;

  // An add effect's argument: a constant, the operator's parameter at a task position, or
  // another variable (open).
  struct WrittenArg {
    enum class Kind : uint8_t { Constant, Parameter, Other } kind = Kind::Other;
    std::string text;
    size_t parameter = 0;
  };
  struct Writer {
    std::string task;  // the operator's task key
    std::vector<WrittenArg> args;
  };
  // The initial atoms and the add effects of each predicate, read once (fact_values runs
  // for every fact a precondition requires, in every round).
  void index_facts();
  // Fills records_ from the initial records and the add lists (after propagate).
  void index_records();

  const shop::Domain& domain_;
  const shop::Problem& problem_;
  const DomainAnalysis& analysis_;
  std::function<void()> poll_;
  std::map<std::string, std::vector<lisp::Value>> initial_;
  std::map<std::string, std::vector<Writer>> writers_;
  bool unreadable_adds_ = false;  // an add list that is no list: every fact value is open
  std::map<TaskSlot, Values> tasks_;
  std::vector<std::vector<Values>> records_;  // kind -> fluent argument -> values
};

}  // namespace sc::translators
