#pragma once
// SHOP3's seek-plans over the compiled domain (docs/shop3-semantics.md §1-§6).
#include <algorithm>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "shop/engine/bindings.hpp"
#include "shop/engine/compiled.hpp"
#include "shop/engine/compiler.hpp"
#include "shop/engine/evaluator.hpp"
#include "shop/engine/ids.hpp"
#include "shop/engine/planner.hpp"
#include "shop/engine/protections.hpp"
#include "shop/engine/prover.hpp"
#include "shop/engine/state.hpp"
#include "shop/engine/task_network.hpp"
#include "support/limits.hpp"

namespace sc::shop::engine {

// SHOP's internal operators (!!name) do bookkeeping; they are not actions of the plan.
bool internal_operator(SymbolId name);

class Search : public StateView {
 public:
  Search(const CompiledDomain& domain, Evaluator& evaluator, const PlanOptions& options);
  ~Search() override;

  // Back to the state after construction, keeping every buffer's capacity (the planner
  // reuses one Search for all its plan() calls).
  void reset(const PlanOptions& options);
  void load_state(const Problem& problem);
  // Compiles the problem's task list into this search's own arrays (until the next reset).
  CompiledTasks add_problem_tasks(const Problem& problem);
  PlanResult run(const CompiledTasks& tasks, SourceLoc loc);
  // With `trace`, records each step's reads and effects (Planner::replay_traced).
  ReplayResult replay(const std::vector<Value>& actions, std::vector<StepTrace>* trace = nullptr);
  // The search guided by a plan (search_guide.cpp): see Planner::verify.
  VerifyResult verify(const CompiledTasks& tasks, SourceLoc loc, const std::vector<Value>& actions, bool internal_steps,
                      const NamedSymbols* named, const StepHints* hints);

  std::vector<Value> atoms_of(SymbolId predicate) const override;
  [[nodiscard]] uint64_t fingerprint() const override { return state_.fingerprint(); }
  [[nodiscard]] uint64_t progress() const override { return guide_ != nullptr ? matched_ : actions_; }

 private:
  struct Node {
    uint32_t root;
    TaskNetwork::Slice agenda;
    uint32_t depth;
    Value cost;
    bool stepped = false;  // the node after a primitive (where the verifier's memo looks)
  };
  struct Step {
    SymbolId name;
    uint32_t args;  // into step_args_
    uint32_t nargs;
    Value cost;
    uint32_t task;  // task instance
  };
  struct TreeEvent {
    uint32_t task;
    Value label;  // method branch label, NIL for a primitive
    int step;
  };
  struct Applied {
    bool ok = false;
    Value cost;
  };

  // Everything a search step changes that backtracking restores, taken and rolled back as
  // a unit: the binding trail and frame stack, the state's trail, the task network, the
  // protections, the plan so far (steps, their arguments, tree events) and, while a plan is
  // verified, how many of its actions the path reproduced. The empty checkpoint is the
  // state after construction.
  // Sizes are 32-bit (68 bytes, not 136): every level of the recursion keeps checkpoints on
  // the C++ stack, which is most of a deep search's memory (checkpoint() refuses an array
  // past 2^32 entries with LimitReached rather than wrap).
  struct Checkpoint {
    uint32_t bindings = 0;
    uint32_t frames = 0;
    uint32_t state = 0;
    TaskNetwork::Mark net{};
    uint32_t protections = 0;
    uint32_t steps = 0, step_args = 0, events = 0;
    uint32_t matched = 0;
    uint32_t actions = 0;
  };
  [[nodiscard, gnu::noinline]] Checkpoint checkpoint() const;
  [[gnu::noinline]] void rollback(const Checkpoint& c);
  // The binding trail and frame stack alone: within one method try, what changes between
  // its checkpoint and those of its answers and reductions (nothing else is touched before
  // the reduction is instantiated), so those keep only this.
  struct BindingMark {
    uint32_t bindings;
    uint32_t frames;
  };
  [[nodiscard]] BindingMark binding_mark() const;
  [[gnu::noinline]] void rollback(const Checkpoint& c, BindingMark m);
  // The cold error paths of seek_compound / seek_primitive, out of line so that their
  // formatting does not take room in the frames of the recursion.
  [[noreturn]] void task_error(uint32_t task, const char* what, uint32_t arity, SourceLoc loc) const;

  // One level of the recursion is seek -> seek_compound / seek_primitive -> seek: the
  // agenda loop and the task's dispatch are inlined into seek, and the rare fresh stack is
  // out of line, so that a level's frames are few and small (a million levels deep on
  // Towers pfile_18: the frames were most of its peak memory).
  bool seek(const Node& start);
  [[gnu::noinline]] bool seek_on_fresh_stack(const Node& n);
  // The agenda task of node n that seek_agenda would try alone when it is a primitive (kNone
  // otherwise), and that primitive applied, its successor node in `next` (false when it
  // does not apply, everything rolled back).
  [[nodiscard]] uint32_t forced_primitive(const Node& n) const;
  [[gnu::noinline]] bool take_forced_primitive(const Node& n, uint32_t task_node, Node& next);
  [[gnu::always_inline]] inline bool seek_agenda(const Node& n);  // seek's choice of the agenda task to work on
  [[gnu::always_inline]] inline bool seek_task(const Node& n, uint32_t task_node);
  // seek_task for the hinted agenda order (search_hint.cpp), which cannot inline it.
  [[gnu::noinline]] bool seek_task_out_of_line(const Node& n, uint32_t task_node);
  [[gnu::noinline]] bool seek_primitive(const Node& n, uint32_t task_node);
  // Applies the primitive (false, with everything rolled back, when it does not apply) and
  // sets up the child node; out of line so that the recursion's frame stays small.
  [[gnu::noinline]] bool take_primitive(const Node& n, uint32_t task_node, Checkpoint& before, Node& child);
  [[gnu::noinline]] bool seek_compound(const Node& n, uint32_t task_node);
  // seek_compound's work between its recursive calls, out of line so that the recursion's
  // frame keeps only the loop state. The reductions of one committed branch:
  struct Reductions {
    uint32_t vat;        // its first-task variants: variants_[vat, vat + nvariants)
    uint32_t nvariants;
    bool dedup;          // equal reductions are tried once
    uint32_t seen_at, keys_at;  // seen_ and seen_keys_ before this call's reductions
    uint32_t base_at, base_n;   // the current answer's reduction key in seen_keys_
    size_t base_hash;
  };
  [[gnu::noinline]] bool unify_head(const CompiledMethod& m, uint32_t task, uint32_t frame);
  [[gnu::noinline]] void take_answer(const Value* answer, uint32_t frame, uint32_t nslots, const CompiledBranch& br, uint32_t task,
                                     Reductions& rs);
  // False when the reduction was tried before by this call (dedup).
  [[gnu::noinline]] bool take_reduction(const Node& n, uint32_t task_node, uint32_t task, const CompiledBranch& br,
                                        uint32_t frame, uint32_t v, const Reductions& rs, Node& child);
  [[gnu::noinline]] void begin_reductions(const CompiledBranch& br, uint32_t answers, Reductions& rs);
  void end_reductions(const Reductions& rs);
  bool plan_found(const Node& n);
  // The plan of the current path (its steps, and its tree with record_tree).
  FoundPlan found_plan(Value cost, uint32_t depth);
  [[nodiscard]] bool done() const;

  Applied apply_operator(const CompiledOperator& op, uint32_t task, SourceLoc loc, std::string* why);
  // (predicate args...) of a protection effect, in protection_atoms_.
  Value protection_atom(SymbolId predicate, std::span<const Value> args);
  void compute_effects(const std::vector<uint32_t>& items, uint32_t base, bool written_order, std::vector<uint32_t>& out);
  // The tasks of template `templ` as network nodes, their arguments read in the frame at
  // `base`; the task of template `immediate` (if any) is forced immediate, and `parent` is the
  // task whose reduction they are.
  TaskNodeId instantiate(TemplateId templ, FrameBase base, TemplateId immediate, TaskId parent);
  void reduction_key(uint32_t templ, uint32_t base, std::vector<Value>& key);
  Value task_value(uint32_t task, lisp::Heap& heap = lisp::Heap::global()) const;
  // A found plan's tree shares one list among equal task values (a deep recursion repeats
  // few: Towers pfile_18 has a million tree nodes), and a primitive's node shares its step's
  // action list when they are equal. Open addressing over the lists made so far.
  struct SharedTasks {
    std::vector<Value> lists;
    std::vector<size_t> hashes;
    std::vector<uint32_t> buckets;  // list + 1 (0: empty), power-of-two size
  };
  [[nodiscard]] size_t task_hash(uint32_t task) const;
  [[nodiscard]] bool task_is(uint32_t task, Value list) const;  // list is (name args...) of the task's values
  Value shared_task(uint32_t task, SharedTasks& shared, lisp::Heap& heap) const;
  Value step_or_task(uint32_t task, Value action, SharedTasks& shared, lisp::Heap& heap) const;
  Value add_cost(Value a, Value b);
  bool acceptable(Value cost);

  const CompiledDomain& d_;
  Evaluator& ev_;
  PlanOptions options_;
  SearchArrays arrays_;  // the domain's terms and task templates plus the problem's
  WorldState state_;
  Bindings b_;
  Prover prover_;
  TaskNetwork net_;
  LimitGuard guard_;

  std::vector<Step> steps_;
  size_t actions_ = 0;  // steps_ that are not internal (!!) operators: progress()
  std::vector<Value> step_args_;
  std::vector<TreeEvent> events_;
  Protections protections_;
  // The conses of the protection atoms this search builds. Only the protections trail holds
  // them, and the next search starts with it empty, so reset() drops them instead of leaving
  // them in the never-freed process heap (a few hundred bytes a plan on the restaurant domain).
  std::unique_ptr<lisp::Heap> protection_atoms_ = std::make_unique<lisp::Heap>(1024);
  // Effect atoms of the current operator: (kind, predicate, args...) in effect_args_.
  struct EffectAtom {
    bool protection;
    SymbolId predicate;
    uint32_t args;
    uint32_t nargs;
  };
  std::vector<EffectAtom> effect_atoms_;
  std::vector<uint32_t> variants_;  // first-task variants of the reductions being tried, a stack
  std::vector<uint32_t> dels_, adds_, effect_order_;  // apply_operator scratch
  std::vector<Value> effect_args_;
  std::vector<Value> atom_args_;  // load_state scratch
  std::vector<uint32_t> kid_stack_;  // instantiate scratch
  struct SeenReduction {
    size_t hash;
    uint32_t at, n;    // its reduction key: seen_keys_[at, at + n)
    uint32_t variant;  // first-task variant
  };
  std::vector<SeenReduction> seen_;  // reductions tried by the seek_compound calls on the stack
  std::vector<Value> seen_keys_;

  // Task-variable symbols per SHOP variable, reused from one plan() call to the next so that
  // repeated planning does not grow the symbol table; within a call each is used once.
  struct TaskVariablePool {
    std::vector<SymbolId> symbols;
    uint32_t used = 0;
  };
  std::unordered_map<SymbolId, TaskVariablePool> task_variables_;
  SymbolId fresh_task_variable(SymbolId var);

  std::vector<StepTrace>* trace_ = nullptr;  // only while replay_traced runs
  void trace_effects();
  // Plan verification (search_guide.cpp). `guide_` is null while planning, so planning only
  // pays one pointer test per primitive.
  const std::vector<Value>* guide_ = nullptr;
  uint32_t matched_ = 0;               // guide actions reproduced on the current search path
  uint32_t deepest_ = 0;               // the most any path reproduced
  std::vector<std::string> frontier_;  // why the paths that reproduced deepest_ stopped
  bool guide_internal_ = true;         // the plan lists SHOP's internal !! operators
  // With `named_`, a plan symbol it lacks is a new object: it matches a symbol SHOP made
  // (also outside `named_`), the same one wherever it occurs, and no two plan symbols match
  // one. `renaming_` holds the pairs of the current path, each with the step that made it
  // (pairs from steps at or after matched_ were made on a path since backtracked).
  const NamedSymbols* named_ = nullptr;
  struct NewObject {
    SymbolId plan;
    SymbolId shop;
    uint32_t step;
  };
  std::vector<NewObject> renaming_;
  [[nodiscard]] bool new_object(Value v) const {
    return named_ != nullptr && v.is_symbol() && !named_->count(v.as_symbol());
  }
  bool guide_arg_matches(Value got, Value want);
  [[nodiscard]] bool unguided(SymbolId name) const;  // an operator that is no plan step (!!inop)
  bool guide_admits(uint32_t task);    // before applying: the task's name is the next action's
  bool guide_matches(const Step& step);  // after applying: the step is the next action
  bool guide_used_up();                // at a plan: every action reproduced
  // Every primitive task of the network (but !!inop) must become one of the plan's steps
  // still to come: a cheap necessary condition that cuts paths early (a truncated plan).
  bool guide_feasible(uint32_t root);
  std::vector<uint32_t> steps_left_;   // per operator name: plan steps still to come
  // The same per hash of a whole ground action (equal actions share a hash; a collision only
  // makes the cut weaker), for the primitive tasks whose arguments are already ground.
  std::unordered_map<size_t, uint32_t> actions_left_, actions_seen_;
  [[nodiscard]] size_t action_hash(SymbolId name, const Value* args, uint32_t nargs) const;
  void count_guide_step(uint32_t index, int delta);
  std::vector<uint32_t> tasks_seen_;   // guide_feasible scratch, per name (kept at zero)
  std::vector<uint32_t> walk_;         // guide_feasible scratch: nodes to visit
  std::vector<Value> action_args_;     // guide_feasible scratch: a task's arguments
  void guide_no_method(uint32_t task);
  void guide_failed(uint32_t task, const std::string& why);  // its operator does not apply
  // The memo of failed situations (docs/validate.md, "Failed situations"): a node whose task
  // network, agenda, plan position, new-object pairs and state equal those of a node whose
  // whole subtree failed has the same subtree, so it fails too. guide_memo_enter looks the
  // node up (true: a failed equal node is known) and else records it as open in memo_at;
  // guide_memo_failed marks the open entry failed once its subtree is searched in vain.
  static constexpr uint32_t kNoMemo = ~0u;
  static constexpr size_t kMemoCap = size_t{1} << 25;  // key values kept (256 MB)
  [[gnu::noinline]] bool guide_memo_enter(const Node& n, uint32_t& memo_at);
  void guide_memo_failed(uint32_t memo_at) { memo_[memo_at].failed = true; }
  void memo_key(const Node& n);  // the node's situation into memo_key_
  struct MemoEntry {
    size_t hash;
    uint32_t at, n;  // its key: memo_keys_[at, at + n)
    bool failed;
  };
  bool memo_on_ = false;               // verifying, without cost bounds or depth cutoffs
  std::vector<MemoEntry> memo_;
  std::vector<Value> memo_keys_;
  std::vector<uint32_t> memo_buckets_;  // entry + 1 (0: empty), power-of-two size
  std::vector<Value> memo_key_;         // scratch: the key being built
  std::vector<uint32_t> memo_pos_;      // scratch: per node, its place in the key + 1
  uint64_t memo_hits_ = 0;
  // The plan's tree as a hint (search_hint.cpp): the order of the agenda's tasks, of a
  // task's methods, of a branch's unifiers and of a reduction's first tasks puts first the
  // ones that lead towards the hinted branch of the next step; all are still tried.
  const StepHints* hints_ = nullptr;
  [[nodiscard]] const std::vector<Value>* step_hint() const {
    return hints_ != nullptr && matched_ < hints_->size() ? &(*hints_)[matched_] : nullptr;
  }
  // The deepest place on the next step's hinted branch whose task equals the task (its
  // unbound variables and new objects match anything), -1 for none.
  [[nodiscard]] int hint_depth(uint32_t task) const;
  [[nodiscard]] bool hint_arg_matches(Value got, Value want) const;
  // Does the task list of template `templ`, read in the frame at `base`, hold a task equal
  // to `hint`? (Computed arguments match anything: they are not run for a guess.)
  [[nodiscard]] bool hint_in_template(uint32_t templ, uint32_t base, Value hint) const;
  // Statically: does some branch of the method list a task named like `hint`?
  [[nodiscard]] bool hint_names_method(const CompiledMethod& m, Value hint) const;
  bool seek_agenda_hinted(const Node& n);
  // The task the reduction of `task` should hold next on the hinted branch (NIL: no hint).
  [[nodiscard]] Value hint_next(uint32_t task) const;
  // The first of `n` alternatives for which `good` holds, else 0 (tried first, the others after in order).
  template <class Good>
  static uint32_t hinted_first(uint32_t n, Good good) {
    for (uint32_t i = 0; i < n; ++i)
      if (good(i)) return i;
    return 0;
  }
  // The k-th alternative to try when `first` goes first and the others keep their order.
  static uint32_t hinted_order(uint32_t k, uint32_t first) { return k == 0 ? first : (k <= first ? k - 1 : k); }
  std::vector<std::pair<int, uint32_t>> hint_order_;  // seek_agenda_hinted's stack: (depth, agenda place)
  // Records a reason (built only when needed) for the deepest paths, the first few only.
  template <class Reason>
  void note_frontier(Reason reason) {
    if (matched_ < deepest_) return;
    if (matched_ > deepest_) {
      deepest_ = matched_;
      frontier_.clear();
    }
    if (frontier_.size() >= 6) return;
    std::string why = reason();
    if (std::find(frontier_.begin(), frontier_.end(), why) == frontier_.end()) frontier_.push_back(std::move(why));
  }
  // The first goal of an operator's precondition that fails, with the bindings so far.
  std::string failed_precondition(const CompiledOperator& op, uint32_t frame);

  // What one plan() call accumulates besides the checkpointed search state.
  struct PlanRun {
    PlanResult result;
    std::shared_ptr<lisp::Heap> arena;  // the found plans' conses (see FoundPlan::arena)
    std::exception_ptr stopped;  // the LimitReached that ended the search, rethrown by run()
    bool has_cutoff = false;
    uint32_t depth_cutoff = 0;
    int64_t old_depth = -1;
    bool have_optimal = false;
    Value optimal_cost = lisp::NIL;
    // The first plan, which ends the search, waits for the recursion to return (plan_found).
    bool pending = false;
    Value pending_cost = lisp::NIL;
    uint32_t pending_depth = 0;
  };
  PlanRun run_;
  SymbolId inop_;
};

}  // namespace sc::shop::engine
