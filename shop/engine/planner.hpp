#pragma once
// The SHOP planning engine: SHOP3's seek-plans search (task choice, immediate marking,
// method/branch order, state order, operator application, protections, costs) over a
// domain compiled once into indexed schemas. See docs/shop-engine.md and
// docs/shop3-semantics.md for the behaviour reproduced here.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lisp/value.hpp"
#include "shop/engine/named_symbols.hpp"
#include "shop/model/domain.hpp"
#include "support/limits.hpp"

namespace sc::lisp {
class Interpreter;
}

namespace sc::shop {

class Evaluator;  // shop/engine/evaluator.hpp: the engine's one door to Lisp evaluation
namespace engine {
struct CompiledDomain;  // shop/engine/compiled.hpp
}

struct PlanOptions {
  enum class Which { First, All, Shallowest, AllShallowest, IdFirst, IdAll };
  Which which = Which::First;
  bool optimize_cost = false;  // branch and bound on plan cost (SHOP3 :optimize-cost t)
  SearchLimits limits;         // exceeded -> sc::LimitReached is thrown by plan()
  bool record_tree = false;    // fill FoundPlan::tree
  // "first", "all", "shallowest", "all-shallowest", "id-first", "id-all" (case-insensitive).
  static std::optional<Which> parse_which(std::string_view name);
};

struct PlanStep {
  Value action;  // ground operator head, e.g. (!PICK-UP A)
  Value cost;    // that step's own cost, a Lisp number (1.0 single-float by default)
};

// Decomposition tree of one plan. Compound nodes name the method branch used; primitive
// nodes point at their plan step (-1 for !!inop, which is not in the plan).
struct PlanTreeNode {
  Value task;                      // the task as it was reduced / executed (ground where bound)
  Value method = lisp::NIL;        // branch label of the reduction (NIL for primitives)
  int step = -1;                   // index into FoundPlan::steps for primitives
  std::vector<uint32_t> children;  // in the order they were planned
};
struct PlanTree {
  std::vector<PlanTreeNode> nodes;
  std::vector<uint32_t> roots;  // the problem's top tasks, in the order they were planned
};

struct FoundPlan {
  std::vector<PlanStep> steps;  // !!inop removed, other !! operators kept (as SHOP3 does)
  Value total_cost;             // 0 + c1 + c2 + ... with Common Lisp number contagion
  uint32_t depth = 0;           // search depth at which the plan was found
  PlanTree tree;                // only with PlanOptions::record_tree
  // Owns the conses of the actions and tree tasks above (shared by the plans of one result),
  // so that repeated planning does not grow the process-wide heap; copies keep it alive.
  std::shared_ptr<const lisp::Heap> arena;
};

struct PlanStats {
  uint64_t expansions = 0;  // seek-plans nodes (SHOP3's *expansions*)
  uint64_t inferences = 0;  // prover calls
  double seconds = 0;       // elapsed time from the state load to the end of the search (steady clock)
};

struct PlanResult {
  std::vector<FoundPlan> plans;  // empty = no plan exists
  PlanStats stats;
};

// Replaying a given action sequence (for `shopchimp validate`).
struct ReplayResult {
  bool ok = true;
  size_t failed_step = 0;  // index of the first action that cannot be applied (when !ok)
  std::string reason;      // why: no operator, head mismatch, precondition, protection
  std::vector<Value> costs;
  Value total_cost;
};

// What one replayed step read and changed, for the causal analysis of a plan
// (plan/causal_order.hpp). A read is a state lookup of the step's precondition proof,
// including branches that failed (they decide which satisfier comes first), the
// protection checks after the step and the state queries of Lisp helpers.
struct AtomPattern {
  SymbolId predicate = 0;
  std::vector<Value> args;  // bound argument values; entries with bound[i] false are unused
  std::vector<bool> bound;
  bool any_arity = false;  // a helper's query of the whole predicate
};
struct StepTrace {
  std::vector<AtomPattern> reads;
  std::vector<Value> deletes, adds;  // effect atoms as applied, (pred args...) lists
  std::vector<Value> protections_deleted, protections_added;
};

// Verifying a given action sequence as a decomposition (for `shopchimp validate`).
struct VerifyResult {
  bool ok = false;
  FoundPlan plan;  // when ok: the decomposition that produces the actions (with its tree)
  // When !ok: the longest plan prefix that a search path reproduced (paths are cut when
  // their network needs steps the rest of the plan lacks), and why every path that got that
  // far went no further (first few, in search order).
  size_t matched = 0;
  std::vector<std::string> reasons;
  PlanStats stats;
};

// Per plan step, the tasks on its branch of a decomposition tree that came with the plan
// (CHIMP's), outermost first and the step's own task last, each a list (name args...): a
// guide for the order in which the verifier tries its choices, never a restriction
// (docs/validate.md, "The plan's tree as a hint").
using StepHints = std::vector<std::vector<Value>>;

class Planner {
 public:
  // Compiles the domain (schemas, variable slots, predicate ids). Throws sc::Error with the
  // location of a malformed schema. `evaluator` must outlive the planner.
  Planner(const Domain& domain, Evaluator& evaluator);
  // Convenience: evaluates through the given interpreter (registers query-current-state).
  Planner(const Domain& domain, lisp::Interpreter& interpreter);
  // A domain compiled once. Planning never writes it (each search keeps the problem's tasks
  // and its temporary terms apart), so any number of planners can share it.
  static std::shared_ptr<const engine::CompiledDomain> compile(const Domain& domain, Evaluator& evaluator);
  // Plans on a shared compiled domain; `evaluator` must be the one it was compiled with, or
  // a fork() of it (one per thread: planners on several threads need an evaluator each).
  Planner(std::shared_ptr<const engine::CompiledDomain> compiled, Evaluator& evaluator);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Plans one problem. Errors that SHOP3 signals (undefined task, no operator, enforce,
  // arity mismatch, non-ground add, violated new protection, Lisp errors) -> sc::Error;
  // limits -> sc::LimitReached.
  PlanResult plan(const Problem& problem, const PlanOptions& options);

  // Applies `actions` (ground operator instances) in order from the problem's initial
  // state: each must unify with its operator's head and satisfy its precondition (first
  // solution, as SHOP), and must not violate a protection.
  ReplayResult replay(const Problem& problem, const std::vector<Value>& actions, const SearchLimits& limits = {});
  // The same replay, recording per applied step what it read and changed (one StepTrace per
  // step that was applied, the failing one included).
  ReplayResult replay_traced(const Problem& problem, const std::vector<Value>& actions, std::vector<StepTrace>& trace,
                             const SearchLimits& limits = {});

  // Is `actions` (ground operator instances, !!inop left out) the plan of some decomposition
  // of the problem's tasks? SHOP's search with every choice point (task order, methods,
  // branch, unifiers), where each primitive applied must equal the next action and a plan
  // must use all of them. Errors and limits as plan(). Without `internal_steps` the plan
  // leaves out SHOP's internal !! operators (the IPC format does), as it always leaves out !!inop.
  // With `named` (named_symbols() of the domain and problem), a plan symbol outside it is
  // a new object and stands for one that SHOP makes (intern, gensym): the plan is checked
  // up to a one-to-one renaming of new objects. With `hints` (one per action), the search
  // tries the hinted choices first; the verdict is the same without them.
  VerifyResult verify(const Problem& problem, const std::vector<Value>& actions, const SearchLimits& limits = {},
                      bool internal_steps = true, const NamedSymbols* named = nullptr, const StepHints* hints = nullptr);

 private:
  Planner(const Domain& domain, std::unique_ptr<Evaluator> owned);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sc::shop
