#include "shop/engine/search.hpp"

#include <algorithm>

#include "lisp/printer.hpp"
#include "shop/engine/stack_room.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::engine {

namespace {
bool is_number(Value v) {
  return v.is_fixnum() || v.is_single() || v.is_kind(lisp::Kind::Double) || v.is_kind(lisp::Kind::Ratio) ||
         v.is_kind(lisp::Kind::Bignum);
}
}  // namespace

bool internal_operator(SymbolId name) {
  const std::string& text = lisp::SymbolTable::global().name(name);
  return text.size() >= 2 && text[0] == '!' && text[1] == '!';
}

Search::Search(const CompiledDomain& domain, Evaluator& evaluator, const PlanOptions& options)
    : d_(domain),
      ev_(evaluator),
      options_(options),
      arrays_(domain),
      prover_(domain, arrays_, state_, b_, evaluator),
      guard_(options.limits),
      inop_(lisp::intern("!!INOP")) {
  prover_.set_guard(&guard_);
  net_.set_guard(&guard_);
}

Search::~Search() { ev_.set_state_view(nullptr); }

void Search::reset(const PlanOptions& options) {
  rollback(Checkpoint{});
  options_ = options;
  prover_.reset();
  guard_ = LimitGuard(options.limits);
  run_ = PlanRun{};
  arrays_.restore();
  // Stacks that every call pops again; a search that ended by an exception left them full.
  variants_.clear();
  kid_stack_.clear();
  seen_.clear();
  seen_keys_.clear();
  hint_order_.clear();
  for (auto& pool : task_variables_) pool.second.used = 0;
  protection_atoms_ = std::make_unique<lisp::Heap>(1024);  // the rollback above emptied the trail
}

Search::Checkpoint Search::checkpoint() const {
  const size_t largest = std::max({b_.mark(), state_.mark(), net_.largest(), protections_.mark(), steps_.size(),
                                   step_args_.size(), events_.size(), actions_});
  if (largest > UINT32_MAX) throw LimitReached("the search's arrays reached 2^32 entries");
  return {static_cast<uint32_t>(b_.mark()),       b_.top(),
          static_cast<uint32_t>(state_.mark()),   net_.mark(),
          static_cast<uint32_t>(protections_.mark()), static_cast<uint32_t>(steps_.size()),
          static_cast<uint32_t>(step_args_.size()),   static_cast<uint32_t>(events_.size()),
          matched_,                               static_cast<uint32_t>(actions_)};
}

Search::BindingMark Search::binding_mark() const {
  if (b_.mark() > UINT32_MAX) throw LimitReached("the search's arrays reached 2^32 entries");
  return {static_cast<uint32_t>(b_.mark()), b_.top()};
}

void Search::rollback(const Checkpoint& c, BindingMark m) {
  Checkpoint at = c;
  at.bindings = m.bindings;
  at.frames = m.frames;
  rollback(at);
}

void Search::task_error(uint32_t task, const char* what, uint32_t arity, SourceLoc loc) const {
  const TaskInst& inst = net_.tasks[task];
  if (what == nullptr) throw Error("No method definition for task " + lisp::brief(task_value(task)), inst.loc);
  throw Error(fmt::format("task {} has {} arguments but the method for it takes {}", lisp::brief(task_value(task)),
                          inst.nargs, arity),
              inst.loc.known() ? inst.loc : loc);
}

void Search::rollback(const Checkpoint& c) {
  if (guide_ != nullptr && matched_ != c.matched) count_guide_step(c.matched, +1);
  matched_ = c.matched;
  state_.undo_to(c.state);
  b_.undo_to(c.bindings);
  b_.pop_to(c.frames);
  net_.release(c.net);
  protections_.undo_to(c.protections);
  truncate(steps_, c.steps);
  actions_ = c.actions;
  truncate(step_args_, c.step_args);
  truncate(events_, c.events);
}

CompiledTasks Search::add_problem_tasks(const Problem& problem) {
  return compile_problem_tasks(arrays_, problem.tasks, problem.loc, ev_);
}

void Search::load_state(const Problem& problem) {
  for (size_t i = 0; i < problem.state.size(); ++i) {
    Value atom = problem.state[i];
    SourceLoc loc = i < problem.state_locs.size() ? problem.state_locs[i] : problem.loc;
    if (!atom.is_cons() || !lisp::car(atom).is_symbol() || lisp::car(atom).is_nil()) {
      throw Error("expected a ground atom (predicate args...) in the initial state, found " + lisp::brief(atom), loc);
    }
    atom_args_.clear();
    for (Value a : lisp::ListRange(lisp::cdr(atom))) atom_args_.push_back(a);
    state_.insert(lisp::car(atom).as_symbol(), atom_args_.data(), static_cast<uint32_t>(atom_args_.size()));
  }
}

Value Search::add_cost(Value a, Value b) {
  if (a.is_fixnum() && b.is_fixnum()) return lisp::make_integer(a.as_fixnum() + b.as_fixnum());
  if (a.is_single() && b.is_single()) return Value::single(a.as_single() + b.as_single());
  if (a.is_single() && b.is_fixnum()) return Value::single(a.as_single() + static_cast<float>(b.as_fixnum()));
  if (a.is_fixnum() && b.is_single()) return Value::single(static_cast<float>(a.as_fixnum()) + b.as_single());
  Value args[2] = {a, b};
  return ev_.funcall(lisp::sym("+"), args, {});
}

bool Search::acceptable(Value cost) {
  if (!options_.optimize_cost || !run_.have_optimal) return true;
  Value args[2] = {cost, run_.optimal_cost};
  return !ev_.funcall(lisp::sym("<="), args, {}).is_nil();
}

bool Search::done() const {
  if (run_.result.plans.empty() || options_.which != PlanOptions::Which::First) return false;
  if (!options_.optimize_cost) return true;
  // optimize-continue-p: stop early only when the optimum found costs zero.
  Value c = run_.optimal_cost;
  bool zero = (c.is_fixnum() && c.as_fixnum() == 0) || (c.is_single() && c.as_single() == 0.0f) ||
              (c.is_kind(lisp::Kind::Double) && lisp::as_double(c) == 0.0);
  return zero;
}

Value Search::task_value(uint32_t t, lisp::Heap& heap) const {
  const TaskInst& task = net_.tasks[t];
  Value args = lisp::NIL;
  for (uint32_t i = task.nargs; i-- > 0;) args = heap.cons(prover_.terms().value_of(net_.args[task.args + i]), args);
  return heap.cons(Value::symbol(task.name), args);
}

// A task's hash from its name and argument values (equal tasks hash alike).
size_t Search::task_hash(uint32_t t) const {
  const TaskInst& task = net_.tasks[t];
  size_t h = std::hash<uint32_t>{}(task.name) * 0x9e3779b97f4a7c15ULL;
  for (uint32_t i = 0; i < task.nargs; ++i) h = (h ^ lisp::hash_equal(prover_.terms().value_of(net_.args[task.args + i]))) * 1000003u;
  return h;
}

bool Search::task_is(uint32_t t, Value list) const {
  const TaskInst& task = net_.tasks[t];
  if (!list.is_cons() || lisp::car(list) != Value::symbol(task.name)) return false;
  Value rest = lisp::cdr(list);
  for (uint32_t i = 0; i < task.nargs; ++i, rest = lisp::cdr(rest)) {
    if (!rest.is_cons() || !same_datum(lisp::car(rest), prover_.terms().value_of(net_.args[task.args + i]))) return false;
  }
  return rest.is_nil();
}

Value Search::shared_task(uint32_t t, SharedTasks& shared, lisp::Heap& heap) const {
  const size_t h = task_hash(t);
  if ((shared.lists.size() + 1) * 2 > shared.buckets.size()) {
    std::vector<uint32_t> old = std::move(shared.buckets);
    shared.buckets.assign(std::max<size_t>(64, old.size() * 2), 0u);
    for (uint32_t e : old) {
      if (e == 0) continue;
      size_t b = shared.hashes[e - 1] & (shared.buckets.size() - 1);
      while (shared.buckets[b] != 0) b = (b + 1) & (shared.buckets.size() - 1);
      shared.buckets[b] = e;
    }
  }
  size_t b = h & (shared.buckets.size() - 1);
  for (; shared.buckets[b] != 0; b = (b + 1) & (shared.buckets.size() - 1)) {
    const uint32_t i = shared.buckets[b] - 1;
    if (shared.hashes[i] == h && task_is(t, shared.lists[i])) return shared.lists[i];
  }
  Value v = task_value(t, heap);
  shared.lists.push_back(v);
  shared.hashes.push_back(h);
  shared.buckets[b] = static_cast<uint32_t>(shared.lists.size());
  return v;
}

Value Search::step_or_task(uint32_t t, Value action, SharedTasks& shared, lisp::Heap& heap) const {
  return task_is(t, action) ? action : shared_task(t, shared, heap);
}

namespace {
// While a search or a replay runs, Lisp helpers see its state (query-current-state), and
// long evaluations poll its time and memory limits; both are withdrawn however it ends.
class EvaluatorScope {
 public:
  EvaluatorScope(Evaluator& ev, const StateView& view, const LimitGuard& guard) : ev_(ev) {
    ev_.set_state_view(&view);
    ev_.set_poll([&guard] { guard.check_clock_and_memory(); });
  }
  ~EvaluatorScope() {
    ev_.set_state_view(nullptr);
    ev_.set_poll(nullptr);
  }
  EvaluatorScope(const EvaluatorScope&) = delete;
  EvaluatorScope& operator=(const EvaluatorScope&) = delete;

 private:
  Evaluator& ev_;
};
}  // namespace

// ---------------------------------------------------------------------------- the search

PlanResult Search::run(const CompiledTasks& tasks, SourceLoc loc) {
  EvaluatorScope scope(ev_, *this, guard_);
  uint32_t frame = b_.push_frame(tasks.nslots);
  uint32_t root = instantiate(TemplateId(tasks.root), FrameBase(frame), TemplateId{}, TaskId{}).value;
  (void)loc;
  // The problem's tasks are not forced immediate; the agenda is their top tasks.
  TaskNetwork::Slice agenda{static_cast<uint32_t>(net_.agenda.size()), 0};
  net_.top_tasks(root, net_.agenda);
  agenda.n = static_cast<uint32_t>(net_.agenda.size()) - agenda.at;
  Node top{root, agenda, 0, Value::fixnum(0)};
  // seek leaves what it applied in its own frame (forced primitives) to its caller's rollback.
  const Checkpoint at_top = checkpoint();
  using W = PlanOptions::Which;
  if (options_.which == W::IdFirst || options_.which == W::IdAll) {
    uint64_t old_expansions = 0, old_inferences = 0;
    uint64_t expansions_before = 0, inferences_before = 0;
    for (uint32_t cutoff = 0;; ++cutoff) {
      bool continuing = options_.which == W::IdAll || (options_.optimize_cost && !done());
      if (!run_.result.plans.empty() && !continuing) break;
      run_.has_cutoff = true;
      run_.depth_cutoff = cutoff;
      expansions_before = run_.result.stats.expansions;
      inferences_before = prover_.inferences();
      if (!seek(top)) rollback(at_top);
      if (run_.stopped) break;
      uint64_t expansions = run_.result.stats.expansions - expansions_before;
      uint64_t inferences = prover_.inferences() - inferences_before;
      if (expansions == old_expansions && inferences == old_inferences) break;
      old_expansions = expansions;
      old_inferences = inferences;
      run_.old_depth = cutoff;
    }
  } else if (!seek(top)) {
    rollback(at_top);
  }
  if (run_.stopped) std::rethrow_exception(run_.stopped);
  if (run_.pending) {
    run_.pending = false;
    run_.result.plans.push_back(found_plan(run_.pending_cost, run_.pending_depth));
  }
  run_.result.stats.inferences = prover_.inferences();
  // Elapsed time by the limit guard's steady clock, started when this plan's search was
  // set up (a clock read costs about as much as a small problem's whole search step; a CPU
  // clock would be a system call).
  run_.result.stats.seconds = guard_.elapsed_seconds();
  return std::move(run_.result);
}

bool Search::seek_on_fresh_stack(const Node& n) {
  bool found = false;
  run_on_fresh_stack([&] { found = seek(n); });
  return found;
}

bool Search::seek(const Node& start) {
  if (stack_room_low()) return seek_on_fresh_stack(start);
  // A limit reached in this node's work is caught here and the search returns through the
  // recursion (each caller checks run_.stopped): unwinding an exception through every
  // level of a deep descent cost about 3 microseconds a level, 50 ms at depth 15000.
  try {
    const Node* n = &start;
    Node next{};
    for (;;) {
      guard_.check();
      ++run_.result.stats.expansions;
      if (n->agenda.n == 0) return plan_found(*n);
      if (guide_ != nullptr && !guide_feasible(n->root)) return false;
      if (run_.has_cutoff && n->depth >= run_.depth_cutoff) return false;
      uint32_t memo_at = kNoMemo;  // stays so without the verifier's memo
      if (memo_on_ && n->stepped && guide_memo_enter(*n, memo_at)) return false;
      // A primitive that is the node's only candidate has no alternative here: it is applied
      // in this frame and the loop goes on with its successor, instead of a seek_primitive
      // and a seek frame per step (a quarter of a million steps on Towers pfile_18). When it
      // does not apply, or the rest fails, the caller's rollback (every caller of seek rolls
      // back to a mark taken before this node) undoes what the loop did. The verifier's memo
      // marks every node it enters, so it keeps one node per call.
      const uint32_t forced = memo_on_ ? kNone : forced_primitive(*n);
      if (forced == kNone) {
        const bool found = seek_agenda(*n);
        if (!found && !run_.stopped && memo_at != kNoMemo) guide_memo_failed(memo_at);
        return found;
      }
      if (!take_forced_primitive(*n, forced, next)) return false;
      n = &next;
    }
  } catch (const LimitReached&) {
    run_.stopped = std::current_exception();
    return false;
  }
}

uint32_t Search::forced_primitive(const Node& n) const {
  // seek_agenda's candidates: the first :immediate task (or !!inop) alone, else every task.
  uint32_t only = kNone;
  for (uint32_t i = 0; i < n.agenda.n; ++i) {
    const uint32_t t = net_.agenda[n.agenda.at + i];
    const TaskInst& task = net_.tasks[net_.nodes[t].task];
    if (task.immediate || task.name == inop_) {
      only = t;
      break;
    }
  }
  if (only == kNone && n.agenda.n == 1) only = net_.agenda[n.agenda.at];
  if (only == kNone || !lisp::SymbolTable::global().info(net_.tasks[net_.nodes[only].task].name).primitive) return kNone;
  return only;
}

bool Search::take_forced_primitive(const Node& n, uint32_t task_node, Node& next) {
  Checkpoint before;  // take_primitive's own rollback when the step does not apply
  Node child{};
  if (!take_primitive(n, task_node, before, child)) return false;
  next = child;
  return true;
}

// Called within seek's try: a limit reached here is caught there.
bool Search::seek_agenda(const Node& n) {
  // The immediate rule: the first :immediate task (or !!inop) is the only candidate.
  for (uint32_t i = 0; i < n.agenda.n; ++i) {
    uint32_t t = net_.agenda[n.agenda.at + i];
    const TaskInst& task = net_.tasks[net_.nodes[t].task];
    if (task.immediate || task.name == inop_) return seek_task(n, t);
  }
  if (step_hint() != nullptr) return seek_agenda_hinted(n);
  for (uint32_t i = 0; i < n.agenda.n; ++i) {
    if (seek_task(n, net_.agenda[n.agenda.at + i])) return true;
    if (run_.stopped) return false;
  }
  return false;
}

bool Search::seek_task(const Node& n, uint32_t task_node) {
  const TaskInst& task = net_.tasks[net_.nodes[task_node].task];
  if (lisp::SymbolTable::global().info(task.name).primitive) return seek_primitive(n, task_node);
  return seek_compound(n, task_node);
}

bool Search::seek_task_out_of_line(const Node& n, uint32_t task_node) { return seek_task(n, task_node); }

bool Search::seek_primitive(const Node& n, uint32_t task_node) {
  Checkpoint before;
  Node child{};
  if (!take_primitive(n, task_node, before, child)) return false;
  bool r = seek(child);
  if (!r) rollback(before);  // a plan ends the search: its steps stay for found_plan (run())
  return r;
}

bool Search::take_primitive(const Node& n, uint32_t task_node, Checkpoint& before, Node& child) {
  uint32_t task = net_.nodes[task_node].task;
  TaskInst inst = net_.tasks[task];
  const uint32_t* op_index = d_.operator_of.find(inst.name);
  if (op_index == nullptr) throw Error("No operator for task " + lisp::brief(task_value(task)), inst.loc);
  const CompiledOperator& op = d_.operators[*op_index];
  if (guide_ != nullptr && !guide_admits(task)) return false;

  before = checkpoint();
  uint32_t frame = b_.top();
  std::string why;
  Applied a = apply_operator(op, task, inst.loc, guide_ != nullptr ? &why : nullptr);
  if (!a.ok) {
    if (guide_ != nullptr) guide_failed(task, why);
    rollback(before);
    return false;
  }
  Value new_cost = add_cost(a.cost, n.cost);
  if (options_.optimize_cost && !acceptable(new_cost)) {
    rollback(before);
    return false;
  }
  Step step{op.name, static_cast<uint32_t>(step_args_.size()), op.head.count, a.cost, task};
  for (uint32_t i = 0; i < op.head.count; ++i) {
    step_args_.push_back(prover_.terms().materialize(arrays_.terms[op.head.first + i], frame));
  }
  steps_.push_back(step);
  if (!internal_operator(op.name)) ++actions_;
  if (guide_ != nullptr && !guide_matches(step)) {
    rollback(before);
    return false;
  }
  if (options_.record_tree) events_.push_back({task, lisp::NIL, static_cast<int>(steps_.size() - 1)});
  // The operator's frame was read to apply it and to write its step; nothing else reads it
  // unless a cell below it was bound to one of its patterns, so it goes now instead of
  // staying for the rest of the path (a quarter of a million frames on Towers pfile_18).
  // Its trail entries stay: undoing them past this step resets cells the later frames
  // reuse, which that rollback then truncates anyway (frames mark <= this frame).
  if (!b_.refers_into(frame, before.bindings)) b_.pop_to(frame);
  child.root = net_.remove(n.root, task_node, n.agenda, child.agenda);
  child.depth = n.depth + 1;
  child.stepped = true;
  child.cost = new_cost;
  return true;
}

Search::Applied Search::apply_operator(const CompiledOperator& op, uint32_t task, SourceLoc loc, std::string* why) {
  Applied out;
  const TaskInst inst = net_.tasks[task];
  if (op.head.count != inst.nargs) {
    throw Error(fmt::format("task {} has {} arguments but operator {} takes {}", lisp::brief(task_value(task)),
                            inst.nargs, lisp::symbol_name(Value::symbol(op.name)), op.head.count),
                loc.known() ? loc : op.loc);
  }
  uint32_t frame = b_.push_frame(op.nslots);
  for (uint32_t i = 0; i < op.head.count; ++i) {
    if (!prover_.terms().unify(arrays_.terms[op.head.first + i], frame, net_.args[inst.args + i])) {
      if (why != nullptr) *why = "the action does not match the operator's head";
      return out;
    }
  }
  if (!op.pre.empty) {
    AnswerPool::Lease lease(prover_.answer_pool());
    AnswerSet& answers = *lease;
    prover_.find_satisfiers(op.pre, frame, op.nslots, true, answers);
    if (answers.size() == 0) {
      if (why != nullptr) *why = failed_precondition(op, frame);
      return out;
    }
    prover_.apply_frame(answers[0], frame, op.nslots);
  }
  if (op.constant_cost) {
    out.cost = op.cost;
  } else {
    Value c = prover_.run_form(op.cost_form, frame, op.loc);
    // SHOP3 adds the cost to the plan's: anything but a number is an error there too.
    if (!is_number(c))
      throw Error(fmt::format("the cost of operator {} is {}, not a number", lisp::SymbolTable::global().name(op.name), lisp::brief(c)),
                  op.loc);
    out.cost = c;
  }
  std::vector<uint32_t>& dels = dels_;
  std::vector<uint32_t>& adds = adds_;
  effect_atoms_.clear();
  effect_args_.clear();
  compute_effects(op.deletes, frame, op.written_order, dels);
  compute_effects(op.adds, frame, op.written_order, adds);
  if (trace_ != nullptr) trace_effects();
  for (uint32_t e : dels) {
    const EffectAtom& ea = effect_atoms_[e];
    if (ea.protection) {
      protections_.remove(protection_atom(ea.predicate, std::span<const Value>(effect_args_.data() + ea.args, ea.nargs)));
    } else {
      state_.remove(ea.predicate, effect_args_.data() + ea.args, ea.nargs);
    }
  }
  for (uint32_t e : adds) {
    const EffectAtom& ea = effect_atoms_[e];
    if (ea.protection) continue;
    for (uint32_t i = 0; i < ea.nargs; ++i) {
      Value v = effect_args_[ea.args + i];
      if (v.is_symbol() && lisp::symbol_info(v).variable) {
        throw Error(fmt::format("Attempting to add non-ground literal ({} ...) to state (unbound {})",
                                lisp::symbol_name(Value::symbol(ea.predicate)), lisp::symbol_name(v)),
                    op.loc);
      }
    }
    state_.insert(ea.predicate, effect_args_.data() + ea.args, ea.nargs);
  }
  for (const Protections::Entry& p : protections_.entries()) {
    if (!prover_.holds(p.atom)) {
      if (why != nullptr) *why = "violates the protected condition " + lisp::print(p.atom);
      return out;
    }
  }
  for (uint32_t e : adds) {
    const EffectAtom& ea = effect_atoms_[e];
    if (!ea.protection) continue;
    Value atom = protection_atom(ea.predicate, std::span<const Value>(effect_args_.data() + ea.args, ea.nargs));
    if (!prover_.holds(atom)) throw Error("Adding a protection " + lisp::brief(atom) + " that is violated in state", op.loc);
    protections_.add(atom);
  }
  out.ok = true;
  return out;
}

Value Search::protection_atom(SymbolId predicate, std::span<const Value> args) {
  const lisp::HeapScope scope(*protection_atoms_);
  return lisp::Heap::global().cons(Value::symbol(predicate), lisp::list_from(args));
}

namespace {
// The value of an effect item written as a variable: SHOP3 adds or deletes it as is, and
// refuses one that is not a ground atom.
Value bound_atom(Value v, SourceLoc loc) {
  if (!v.is_cons() || !lisp::car(v).is_symbol()) {
    throw Error("Attempting to add non-ground literal " + lisp::brief(v) + " to state", loc);
  }
  return v;
}
}  // namespace

void Search::compute_effects(const std::vector<uint32_t>& items, uint32_t base, bool written_order,
                             std::vector<uint32_t>& out) {
  if (items.empty()) {
    out.clear();
    return;
  }
  // shop-union of (list d) with the set so far: the newest item goes to the front, an equal
  // earlier item is dropped. `order` keeps the list back to front.
  std::vector<uint32_t>& order = effect_order_;
  order.clear();
  auto dedup_push = [&](const EffectAtom& ea) {
    for (size_t k = 0; k < order.size(); ++k) {
      const EffectAtom& o = effect_atoms_[order[k]];
      if (o.protection != ea.protection || o.predicate != ea.predicate || o.nargs != ea.nargs) continue;
      bool same = true;
      for (uint32_t i = 0; i < ea.nargs && same; ++i) same = same_datum(effect_args_[o.args + i], effect_args_[ea.args + i]);
      if (same) {
        order.erase(order.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
    }
    effect_atoms_.push_back(ea);
    order.push_back(static_cast<uint32_t>(effect_atoms_.size() - 1));
  };
  auto push = [&](const Effect& e, uint32_t at) {
    EffectAtom ea{e.kind == Effect::Protection, e.predicate, static_cast<uint32_t>(effect_args_.size()), e.args.count};
    for (uint32_t i = 0; i < e.args.count; ++i) {
      effect_args_.push_back(prover_.terms().materialize(arrays_.terms[e.args.first + i], at));
    }
    dedup_push(ea);
  };
  // An effect list given as a variable: its value is a list of atoms / (:protection a).
  auto push_value = [&](Value atom, SourceLoc loc) {
    EffectAtom ea{false, 0, static_cast<uint32_t>(effect_args_.size()), 0};
    if (atom.is_cons() && lisp::car(atom).is_symbol() && lisp::symbol_name(lisp::car(atom)) == ":PROTECTION") {
      ea.protection = true;
      atom = lisp::car(lisp::cdr(atom));
    }
    if (!atom.is_cons() || !lisp::car(atom).is_symbol()) {
      throw Error("expected an atom in an effect list, found " + lisp::brief(atom), loc);
    }
    ea.predicate = lisp::car(atom).as_symbol();
    for (Value a : lisp::ListRange(lisp::cdr(atom))) effect_args_.push_back(a);
    ea.nargs = static_cast<uint32_t>(effect_args_.size()) - ea.args;
    dedup_push(ea);
  };
  // Foralls nest in PDDL effects ((forall ... (when c e)) becomes a forall in a forall).
  auto collect = [&](auto& self, const Effect& e) -> void {
    if (e.kind == Effect::Splice) {
      Value v = prover_.terms().materialize(e.list, base);
      if (e.protected_atom) push_value(lisp::list({lisp::sym(":PROTECTION"), v}), e.loc);
      else if (e.single_atom) push_value(bound_atom(v, e.loc), e.loc);
      else for (Value atom : lisp::ListRange(v)) push_value(atom, e.loc);
      return;
    }
    if (e.kind != Effect::Forall) {
      push(e, base);
      return;
    }
    AnswerPool::Lease lease(prover_.answer_pool());
    AnswerSet& u = *lease;
    prover_.find_all(e.bounds, base, e.query_slots, u);
    for (uint32_t i = 0; i < u.size(); ++i) {
      size_t mark = b_.mark();
      prover_.apply(u[i], base, e.query_slots.data(), u.width());
      for (uint32_t a : e.atoms) self(self, d_.effects[a]);
      b_.undo_to(mark);
    }
  };
  for (uint32_t item : items) collect(collect, d_.effects[item]);
  if (written_order) out.assign(order.begin(), order.end());
  else out.assign(order.rbegin(), order.rend());
}

namespace {
void template_tops(const CompiledDomain& d, uint32_t t, std::vector<uint32_t>& out) {
  const TaskTemplate& tt = d.task_templates[t];
  switch (tt.kind) {
    case TaskTemplate::Task:
      out.push_back(t);
      return;
    case TaskTemplate::Ordered:
      if (!tt.children.empty()) template_tops(d, tt.children[0], out);
      return;
    case TaskTemplate::Unordered:
      for (uint32_t c : tt.children) template_tops(d, c, out);
      return;
  }
}
bool already_immediate(const CompiledDomain& d, uint32_t t) {
  const TaskTemplate& tt = d.task_templates[t];
  switch (tt.kind) {
    case TaskTemplate::Task:
      return tt.immediate;
    case TaskTemplate::Ordered:
      return !tt.children.empty() && already_immediate(d, tt.children[0]);
    case TaskTemplate::Unordered:
      return std::any_of(tt.children.begin(), tt.children.end(), [&](uint32_t c) { return already_immediate(d, c); });
  }
  return false;
}
}  // namespace

void Search::reduction_key(uint32_t templ, uint32_t base, std::vector<Value>& key) {
  const TaskTemplate& t = arrays_.task_templates[templ];
  if (t.kind != TaskTemplate::Task) {
    for (uint32_t c : t.children) reduction_key(c, base, key);
    return;
  }
  for (uint32_t i = 0; i < t.args.count; ++i) {
    if (t.arg_form(i) != 0) key.push_back(prover_.run_form(static_cast<uint32_t>(t.arg_form(i) - 1), base, t.loc));
    else key.push_back(prover_.terms().materialize(arrays_.terms[t.args.first + i], base));
  }
}

SymbolId Search::fresh_task_variable(SymbolId var) {
  TaskVariablePool& pool = task_variables_[var];
  if (pool.used == pool.symbols.size()) pool.symbols.push_back(lisp::SymbolTable::global().gensym(lisp::SymbolTable::global().name(var)));
  return pool.symbols[pool.used++];
}

TaskNodeId Search::instantiate(TemplateId templ, FrameBase frame, TemplateId immediate, TaskId parent) {
  const TaskTemplate& t = arrays_.task_templates[templ.value];
  const uint32_t base = frame.value;
  if (t.kind == TaskTemplate::Task) {
    TaskInst inst{t.name, static_cast<uint32_t>(net_.args.size()), t.args.count, t.immediate || templ == immediate,
                  parent, t.loc};
    for (uint32_t i = 0; i < t.args.count; ++i) {
      const Term& term = arrays_.terms[t.args.first + i];
      Value v;
      if (t.arg_form(i) != 0) {
        v = prover_.run_form(static_cast<uint32_t>(t.arg_form(i) - 1), base, t.loc);
      } else if (term.kind == Term::Var && is_unbound(b_.value(base + term.slot))) {
        // A variable the reduction leaves unbound becomes a task variable: a fresh symbol
        // standing for the frame cell, so that a later operator can bind it.
        uint32_t cell = b_.deref(base + term.slot);
        SymbolId s = fresh_task_variable(term.value.as_symbol());
        b_.name_cell(s, cell);
        v = Value::symbol(s);
      } else {
        v = prover_.terms().materialize(term, base);
      }
      net_.args.push_back(v);
    }
    return TaskNodeId(net_.task_node(net_.add_task(inst)));
  }
  // The children's nodes on a stack shared by the nested calls (each pops what it pushed).
  const size_t at = kid_stack_.size();
  for (uint32_t c : t.children) {
    kid_stack_.push_back(instantiate(TemplateId(c), frame, immediate, parent).value);
  }
  uint32_t node = net_.container(t.kind == TaskTemplate::Ordered ? TaskNode::Ordered : TaskNode::Unordered,
                                 kid_stack_.data() + at, static_cast<uint32_t>(kid_stack_.size() - at));
  truncate(kid_stack_, at);
  return TaskNodeId(node);
}

bool Search::seek_compound(const Node& n, uint32_t task_node) {
  const uint32_t task = net_.nodes[task_node].task;
  const std::vector<uint32_t>* methods = d_.methods_of.find(net_.tasks[task].name);
  if (methods == nullptr) task_error(task, nullptr, 0, net_.tasks[task].loc);
  bool reduced = false;  // some method had a satisfiable branch
  // With a hint, the methods, answers and first tasks that lead to its next task go first.
  const Value next = step_hint() != nullptr ? hint_next(task) : lisp::NIL;
  const auto nmethods = static_cast<uint32_t>(methods->size());
  const uint32_t first_method = next.is_nil() ? 0 : hinted_first(nmethods, [&](uint32_t i) {
    return hint_names_method(d_.methods[(*methods)[i]], next);
  });
  for (uint32_t mk = 0; mk < nmethods; ++mk) {
    const CompiledMethod& m = d_.methods[(*methods)[hinted_order(mk, first_method)]];
    if (m.arity != net_.tasks[task].nargs) task_error(task, "arity", m.arity, m.loc);
    const Checkpoint before_method = checkpoint();
    const uint32_t frame = b_.push_frame(m.nslots);
    if (unify_head(m, task, frame)) {
      for (const CompiledBranch& br : m.branches) {
        AnswerPool::Lease lease(prover_.answer_pool());
        AnswerSet& answers = *lease;
        prover_.find_satisfiers(br.pre, frame, m.nslots, false, answers);
        if (answers.size() == 0) continue;
        reduced = true;
        // The first satisfiable branch is committed: its reductions are unifier-major, then
        // one variant per possible first task; equal reductions are tried once (which only
        // needs checking when there are several candidates).
        Reductions rs{};
        begin_reductions(br, answers.size(), rs);
        const uint32_t nanswers = answers.size();
        const uint32_t first_answer = next.is_nil() || nanswers == 1 ? 0 : hinted_first(nanswers, [&](uint32_t i) {
          const BindingMark mark = binding_mark();
          prover_.apply_frame(answers[i], frame, m.nslots);
          const bool holds = hint_in_template(br.tasks, frame, next);
          rollback(before_method, mark);
          return holds;
        });
        for (uint32_t ak = 0; ak < nanswers; ++ak) {
          const BindingMark before_answer = binding_mark();
          take_answer(answers[hinted_order(ak, first_answer)], frame, m.nslots, br, task, rs);
          // The last answer is in the frame: the set is not read again, and the levels below
          // reuse it (a deep recursion of single answers then holds one set, not a million).
          if (ak + 1 == nanswers) lease.release();
          const uint32_t first_variant = next.is_nil() || rs.nvariants == 1 ? 0 : hinted_first(rs.nvariants, [&](uint32_t i) {
            return variants_[rs.vat + i] != ~0u && hint_in_template(variants_[rs.vat + i], frame, next);
          });
          for (uint32_t vk = 0; vk < rs.nvariants; ++vk) {
            const BindingMark before_variant = binding_mark();
            Node child{};
            if (!take_reduction(n, task_node, task, br, frame, variants_[rs.vat + hinted_order(vk, first_variant)], rs, child))
              continue;
            if (seek(child)) {  // the search ends with its path in place for found_plan (run())
              end_reductions(rs);
              return true;
            }
            rollback(before_method, before_variant);
            if (run_.stopped) return false;
          }
          rollback(before_method, before_answer);
        }
        end_reductions(rs);
        break;
      }
    }
    rollback(before_method);
  }
  if (guide_ != nullptr && !reduced) guide_no_method(task);
  return false;
}

bool Search::unify_head(const CompiledMethod& m, uint32_t task, uint32_t frame) {
  const TaskInst& inst = net_.tasks[task];
  for (uint32_t i = 0; i < m.head.count; ++i) {
    if (!prover_.terms().unify(arrays_.terms[m.head.first + i], frame, net_.args[inst.args + i])) return false;
  }
  return true;
}

void Search::take_answer(const Value* answer, uint32_t frame, uint32_t nslots, const CompiledBranch& br, uint32_t task,
                         Reductions& rs) {
  prover_.apply_frame(answer, frame, nslots);
  rs.base_at = static_cast<uint32_t>(seen_keys_.size());
  rs.base_hash = 0;
  if (rs.dedup) {
    reduction_key(br.tasks, frame, seen_keys_);
    // What the answer bound of the task's own variables belongs to the reduction too.
    if (d_.reductions_bind_task_variables) {
      const TaskInst& inst = net_.tasks[task];
      for (uint32_t i = 0; i < inst.nargs; ++i) seen_keys_.push_back(prover_.terms().value_of(net_.args[inst.args + i]));
    }
    for (size_t k = rs.base_at; k < seen_keys_.size(); ++k) rs.base_hash = rs.base_hash * 1000003u ^ lisp::hash_equal(seen_keys_[k]);
  }
  rs.base_n = static_cast<uint32_t>(seen_keys_.size() - rs.base_at);
}

bool Search::take_reduction(const Node& n, uint32_t task_node, uint32_t task, const CompiledBranch& br, uint32_t frame,
                            uint32_t v, const Reductions& rs, Node& child) {
  if (rs.dedup) {
    const size_t h = rs.base_hash * 1000003u ^ v;
    for (size_t k = rs.seen_at; k < seen_.size(); ++k) {
      const SeenReduction& o = seen_[k];
      if (o.hash == h && o.variant == v && o.n == rs.base_n &&
          std::equal(seen_keys_.begin() + o.at, seen_keys_.begin() + o.at + o.n, seen_keys_.begin() + rs.base_at,
                     [](Value a, Value b) { return same_datum(a, b); }))
        return false;
    }
    seen_.push_back({h, rs.base_at, rs.base_n, v});
  }
  uint32_t reduction = instantiate(TemplateId(br.tasks), FrameBase(frame), TemplateId(v), TaskId(task)).value;
  if (options_.record_tree) events_.push_back({task, br.label, -1});
  child.root = net_.replace(n.root, task_node, reduction, n.agenda, child.agenda);
  child.depth = n.depth + 1;
  child.cost = n.cost;
  return true;
}

void Search::begin_reductions(const CompiledBranch& br, uint32_t answers, Reductions& rs) {
  rs.vat = static_cast<uint32_t>(variants_.size());
  if (already_immediate(d_, br.tasks)) variants_.push_back(~0u);
  else template_tops(d_, br.tasks, variants_);
  rs.nvariants = static_cast<uint32_t>(variants_.size()) - rs.vat;
  rs.dedup = size_t{answers} * rs.nvariants > 1;
  // Reductions tried so far by this call, as spans of seen_keys_ (nested calls push
  // above these and pop what they push).
  rs.seen_at = static_cast<uint32_t>(seen_.size());
  rs.keys_at = static_cast<uint32_t>(seen_keys_.size());
}

void Search::end_reductions(const Reductions& rs) {
  variants_.resize(rs.vat);
  seen_.resize(rs.seen_at);
  seen_keys_.resize(rs.keys_at);
}

bool Search::plan_found(const Node& n) {
  if (guide_ != nullptr && !guide_used_up()) return false;
  using W = PlanOptions::Which;
  Value cost = n.cost;
  bool ok_cost = acceptable(cost);
  if (options_.optimize_cost && ok_cost && options_.which == W::First && run_.have_optimal &&
      lisp::eql(run_.optimal_cost, cost)) {
    return false;
  }
  if (options_.optimize_cost && ok_cost) {
    Value args[2] = {cost, run_.optimal_cost};
    if (!run_.have_optimal || !ev_.funcall(lisp::sym("<"), args, {}).is_nil()) {
      run_.optimal_cost = cost;
      run_.have_optimal = true;
    }
    if (options_.which == W::First || options_.which == W::Shallowest) {
      run_.result.plans.clear();
    } else {
      std::erase_if(run_.result.plans, [&](const FoundPlan& p) { return !acceptable(p.total_cost); });
    }
  }
  if (options_.which == W::AllShallowest || (options_.which == W::Shallowest && options_.optimize_cost)) {
    if (!(run_.has_cutoff && run_.depth_cutoff == n.depth)) {
      run_.result.plans.clear();
      run_.has_cutoff = true;
      run_.depth_cutoff = n.depth;
    }
  } else if (options_.which == W::IdAll) {
    if (static_cast<int64_t>(n.depth) <= run_.old_depth) return false;
  } else if (options_.which == W::Shallowest) {
    run_.has_cutoff = true;
    run_.depth_cutoff = n.depth == 0 ? 0 : n.depth - 1;
    run_.result.plans.clear();
  }
  if (ok_cost) {
    if (options_.which == W::First && !options_.optimize_cost) {
      // This plan ends the search (done()): it is built once the recursion has returned and
      // its stack is freed, from the search's arrays, which the levels leave as they are on
      // the way up. At the end of a deep descent that stack is the largest thing there is.
      run_.pending = true;
      run_.pending_cost = cost;
      run_.pending_depth = n.depth;
      return true;
    }
    run_.result.plans.push_back(found_plan(cost, n.depth));
  }
  return done();
}

FoundPlan Search::found_plan(Value cost, uint32_t depth) {
  FoundPlan plan;
  plan.total_cost = cost;
  plan.depth = depth;
  std::vector<int> step_index(options_.record_tree ? steps_.size() : 0, -1);
  plan.steps.reserve(steps_.size());
  // A toy plan needs a few hundred bytes; a first block of 1 KiB is one small malloc.
  if (!run_.arena) run_.arena = std::make_shared<lisp::Heap>(1024);
  lisp::Heap& heap = *run_.arena;
  plan.arena = run_.arena;
  for (size_t i = 0; i < steps_.size(); ++i) {
    const Step& s = steps_[i];
    if (s.name == inop_) continue;
    Value action = lisp::NIL;
    for (uint32_t k = s.nargs; k-- > 0;) action = heap.cons(prover_.terms().value_of(step_args_[s.args + k]), action);
    if (options_.record_tree) step_index[i] = static_cast<int>(plan.steps.size());
    plan.steps.push_back({heap.cons(Value::symbol(s.name), action), s.cost});
  }
  if (options_.record_tree) {
    // Task instance -> tree node (instances are dense indices of the network's tasks).
    std::vector<uint32_t> node_of(net_.tasks.size(), kNone);
    SharedTasks shared;
    plan.tree.nodes.reserve(events_.size());
    for (const TreeEvent& e : events_) {
      // !!INOP is left out of the plan, so also out of the tree (the IPC plan format has
      // no place for a step that is not in the plan).
      if (e.step >= 0 && step_index[static_cast<size_t>(e.step)] < 0) continue;
      auto id = static_cast<uint32_t>(plan.tree.nodes.size());
      PlanTreeNode node;
      node.step = e.step >= 0 ? step_index[static_cast<size_t>(e.step)] : -1;
      node.task = node.step >= 0 ? step_or_task(e.task, plan.steps[static_cast<size_t>(node.step)].action, shared, heap)
                                 : shared_task(e.task, shared, heap);
      node.method = e.label;
      plan.tree.nodes.push_back(std::move(node));
      node_of[e.task] = id;
      const TaskId parent = net_.tasks[e.task].parent;
      const uint32_t p = parent.is_none() || parent.value >= node_of.size() ? kNone : node_of[parent.value];
      if (p == kNone) plan.tree.roots.push_back(id);
      else plan.tree.nodes[p].children.push_back(id);
    }
  }
  return plan;
}

// ------------------------------------------------------------------------------- replay

std::vector<Value> Search::atoms_of(SymbolId predicate) const {
  if (trace_ != nullptr && !trace_->empty()) trace_->back().reads.push_back(AtomPattern{predicate, {}, {}, true});
  return state_.atoms_of(predicate);
}

// Records the effect atoms apply_operator just computed into the current step's trace.
void Search::trace_effects() {
  StepTrace& step = trace_->back();
  auto atom_of = [&](const EffectAtom& ea) {
    return lisp::Heap::global().cons(Value::symbol(ea.predicate),
                                     lisp::list_from(std::span<const Value>(effect_args_.data() + ea.args, ea.nargs)));
  };
  for (uint32_t e : dels_) {
    const EffectAtom& ea = effect_atoms_[e];
    (ea.protection ? step.protections_deleted : step.deletes).push_back(atom_of(ea));
  }
  for (uint32_t e : adds_) {
    const EffectAtom& ea = effect_atoms_[e];
    (ea.protection ? step.protections_added : step.adds).push_back(atom_of(ea));
  }
}

ReplayResult Search::replay(const std::vector<Value>& actions, std::vector<StepTrace>* trace) {
  ReplayResult out;
  EvaluatorScope scope(ev_, *this, guard_);
  trace_ = trace;
  struct Untrace {
    Search& s;
    ~Untrace() {
      s.trace_ = nullptr;
      s.prover_.set_trace(nullptr);
    }
  } untrace{*this};
  Value total = Value::fixnum(0);
  for (size_t i = 0; i < actions.size(); ++i) {
    Value a = actions[i];
    if (!a.is_cons() || !lisp::car(a).is_symbol()) {
      out.ok = false;
      out.failed_step = i;
      out.reason = "not an action (name args...): " + lisp::brief(a);
      break;
    }
    SymbolId name = lisp::car(a).as_symbol();
    const uint32_t* op_index = d_.operator_of.find(name);
    if (op_index == nullptr) {
      out.ok = false;
      out.failed_step = i;
      out.reason = "no operator named " + lisp::symbol_name(lisp::car(a));
      break;
    }
    const CompiledOperator& op = d_.operators[*op_index];
    std::vector<Value> args = lisp::to_vector(lisp::cdr(a));
    if (args.size() != op.head.count) {
      out.ok = false;
      out.failed_step = i;
      out.reason = fmt::format("{} takes {} arguments, the action has {}", lisp::symbol_name(lisp::car(a)),
                               op.head.count, args.size());
      break;
    }
    TaskInst inst{name, static_cast<uint32_t>(net_.args.size()), static_cast<uint32_t>(args.size()), false, TaskId{}, {}};
    net_.args.insert(net_.args.end(), args.begin(), args.end());
    uint32_t task = net_.add_task(inst);
    std::string why;
    if (trace_ != nullptr) {
      trace_->emplace_back();
      prover_.set_trace(&trace_->back().reads);
    }
    Applied r = apply_operator(op, task, op.loc, &why);
    if (!r.ok) {
      out.ok = false;
      out.failed_step = i;
      out.reason = why;
      break;
    }
    out.costs.push_back(r.cost);
    total = add_cost(r.cost, total);
  }
  out.total_cost = total;
  return out;
}

}  // namespace sc::shop::engine
