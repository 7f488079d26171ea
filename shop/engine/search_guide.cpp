// Plan verification: SHOP's search guided by a given plan (docs/validate.md). Every choice
// point of the search still backtracks; a primitive is kept only when it reproduces the next
// action of the plan, and a plan is found only when all actions were reproduced. The paths
// that got furthest leave their reasons in frontier_ for the message.
#include <fmt/format.h>

#include "lisp/printer.hpp"
#include "shop/engine/search.hpp"

namespace sc::shop::engine {

namespace {

// `form` with the variables bound in the frame replaced by their values.
Value substitute(Value form, const std::vector<Value>& slot_names, uint32_t frame, const Bindings& b, const Terms& terms) {
  if (form.is_symbol() && lisp::symbol_info(form).variable) {
    for (size_t i = 0; i < slot_names.size(); ++i) {
      if (slot_names[i] != form) continue;
      Value v = b.value(frame + static_cast<uint32_t>(i));
      return is_unbound(v) ? form : terms.value_of(v);
    }
    return form;
  }
  if (!form.is_cons()) return form;
  return lisp::Heap::global().cons(substitute(lisp::car(form), slot_names, frame, b, terms),
                                   substitute(lisp::cdr(form), slot_names, frame, b, terms));
}

}  // namespace

std::string Search::failed_precondition(const CompiledOperator& op, uint32_t frame) {
  const Goal* goal = prover_.first_failing_goal(op.pre, frame);
  Value literal = goal != nullptr ? goal->source : op.pre_source;
  if (goal != nullptr && goal->kind == GoalKind::Not) literal = lisp::list({lisp::sym("NOT"), literal});
  return "precondition not satisfied: " + lisp::print(substitute(literal, op.slot_names, frame, b_, prover_.terms()));
}

bool Search::guide_admits(uint32_t task) {
  const TaskInst& inst = net_.tasks[task];
  if (unguided(inst.name)) return true;
  if (matched_ < guide_->size() && lisp::car((*guide_)[matched_]).as_symbol() == inst.name) return true;
  note_frontier([&] {
    if (matched_ >= guide_->size())
      return fmt::format("the plan ends, but task {} remains", lisp::print(task_value(task)));
    return fmt::format("task {} cannot be step {} {}", lisp::print(task_value(task)), matched_ + 1,
                       lisp::print((*guide_)[matched_]));
  });
  return false;
}

bool Search::guide_matches(const Step& step) {
  if (unguided(step.name)) return true;
  Value expected = (*guide_)[matched_];
  Value want = lisp::cdr(expected);
  bool same = true;
  while (!renaming_.empty() && renaming_.back().step >= matched_) renaming_.pop_back();
  const size_t renamed = renaming_.size();
  for (uint32_t i = 0; i < step.nargs && same; ++i, want = lisp::cdr(want)) {
    same = want.is_cons() && guide_arg_matches(prover_.terms().value_of(step_args_[step.args + i]), lisp::car(want));
  }
  same = same && want.is_nil();
  if (!same) {
    renaming_.resize(renamed);
    note_frontier([&] {
      Value got = lisp::NIL;
      for (uint32_t k = step.nargs; k-- > 0;) got = lisp::Heap::global().cons(prover_.terms().value_of(step_args_[step.args + k]), got);
      got = lisp::Heap::global().cons(Value::symbol(step.name), got);
      return fmt::format("step {} {}: the decomposition's operator applies as {}", matched_ + 1, lisp::print(expected),
                         lisp::print(got));
    });
    return false;
  }
  count_guide_step(matched_, -1);
  ++matched_;
  return true;
}

bool Search::guide_arg_matches(Value got, Value want) {
  if (!new_object(want)) return lisp::equal(got, want);
  if (!new_object(got)) return false;
  for (const NewObject& r : renaming_) {
    if (r.plan == want.as_symbol()) return r.shop == got.as_symbol();
    if (r.shop == got.as_symbol()) return false;  // SHOP's object has another name in the plan
  }
  renaming_.push_back({want.as_symbol(), got.as_symbol(), matched_});
  return true;
}

namespace {
bool ground_datum(Value v) {
  if (v.is_symbol()) return !lisp::symbol_info(v).variable;
  if (!v.is_cons()) return true;
  return ground_datum(lisp::car(v)) && ground_datum(lisp::cdr(v));
}
}  // namespace

size_t Search::action_hash(SymbolId name, const Value* args, uint32_t nargs) const {
  size_t h = name;
  for (uint32_t i = 0; i < nargs; ++i) h = h * 1000003u ^ lisp::hash_equal(args[i]);
  return h;
}

void Search::count_guide_step(uint32_t index, int delta) {
  Value a = (*guide_)[index];
  const SymbolId name = lisp::car(a).as_symbol();
  steps_left_[name] = static_cast<uint32_t>(static_cast<int>(steps_left_[name]) + delta);
  const std::vector<Value> args = lisp::to_vector(lisp::cdr(a));
  uint32_t& n = actions_left_[action_hash(name, args.data(), static_cast<uint32_t>(args.size()))];
  n = static_cast<uint32_t>(static_cast<int>(n) + delta);
}

bool Search::guide_feasible(uint32_t root) {
  if (root == TaskNetwork::kEmpty) return true;
  walk_.assign(1, root);
  std::vector<SymbolId> touched;
  const TaskInst* short_of = nullptr;
  bool exact = false;  // short of an equal ground action, not of the operator's steps
  while (!walk_.empty() && short_of == nullptr) {
    const TaskNode& node = net_.nodes[walk_.back()];
    walk_.pop_back();
    if (node.kind != TaskNode::Task) {
      // Reversed, so that the first short task in network order is the one named.
      for (uint32_t k = node.nkids; k-- > 0;) walk_.push_back(net_.kids[node.kids + k]);
      continue;
    }
    const TaskInst& task = net_.tasks[node.task];
    if (!lisp::SymbolTable::global().info(task.name).primitive || unguided(task.name)) continue;
    if (task.name >= tasks_seen_.size()) tasks_seen_.resize(size_t{task.name} + 1, 0);
    if (tasks_seen_[task.name]++ == 0) touched.push_back(task.name);
    const uint32_t left = task.name < steps_left_.size() ? steps_left_[task.name] : 0;
    if (tasks_seen_[task.name] > left) {
      short_of = &task;
      break;
    }
    // A task with ground arguments becomes exactly that action: the plan must still hold it.
    action_args_.clear();
    bool ground = true;
    for (uint32_t i = 0; i < task.nargs && ground; ++i) {
      action_args_.push_back(prover_.terms().value_of(net_.args[task.args + i]));
      // A new object's name in the plan differs from SHOP's: no equal action to count.
      ground = ground_datum(action_args_.back()) && !new_object(action_args_.back());
    }
    if (!ground) continue;
    const size_t h = action_hash(task.name, action_args_.data(), task.nargs);
    const auto it = actions_left_.find(h);
    if (++actions_seen_[h] > (it == actions_left_.end() ? 0 : it->second)) {
      short_of = &task;
      exact = true;
    }
  }
  for (SymbolId name : touched) tasks_seen_[name] = 0;
  actions_seen_.clear();
  if (short_of == nullptr) return true;
  note_frontier([&] {
    const uint32_t task = static_cast<uint32_t>(short_of - net_.tasks.data());
    if (matched_ == guide_->size()) return fmt::format("the plan ends, but task {} remains", lisp::print(task_value(task)));
    return fmt::format("task {} has no {}step left in the plan after step {}", lisp::print(task_value(task)),
                       exact ? "equal " : "", matched_);
  });
  return false;
}

bool Search::guide_used_up() {
  if (matched_ == guide_->size()) return true;
  note_frontier([&] {
    return fmt::format("the decomposition is complete after {} steps, before step {} {}", matched_, matched_ + 1,
                       lisp::print((*guide_)[matched_]));
  });
  return false;
}

void Search::guide_failed(uint32_t task, const std::string& why) {
  note_frontier([&] {
    if (unguided(net_.tasks[task].name)) return fmt::format("task {}: {}", lisp::print(task_value(task)), why);
    return fmt::format("step {} {}: {}", matched_ + 1, lisp::print((*guide_)[matched_]), why);
  });
}

void Search::guide_no_method(uint32_t task) {
  note_frontier([&] { return fmt::format("no method of task {} is applicable", lisp::print(task_value(task))); });
}

bool Search::unguided(SymbolId name) const {
  if (name == inop_) return true;
  if (guide_internal_) return false;
  return internal_operator(name);
}

// The key is a prefix-free encoding of the situation, so equal keys mean equal situations:
// the plan position, the state's full fingerprint (two fixnums), the new-object pairs of the
// path, the network in tree order (a container: its kind as a negative fixnum and its number
// of children; a task: its name, its immediate flag, its arguments' values) and the agenda
// (the places of its tasks in that order). An unbound task variable is a symbol made for
// its one instantiation, so it can only equal itself.
void Search::memo_key(const Node& n) {
  memo_key_.clear();
  memo_key_.push_back(Value::fixnum(matched_));
  const uint64_t f = state_.full_fingerprint();
  memo_key_.push_back(Value::fixnum(static_cast<int64_t>(f >> 32)));
  memo_key_.push_back(Value::fixnum(static_cast<int64_t>(f & 0xffffffffu)));
  uint32_t pairs = 0;
  for (const NewObject& r : renaming_) pairs += r.step < matched_ ? 1 : 0;
  memo_key_.push_back(Value::fixnum(pairs));
  for (const NewObject& r : renaming_) {
    if (r.step >= matched_) continue;
    memo_key_.push_back(Value::symbol(r.plan));
    memo_key_.push_back(Value::symbol(r.shop));
  }
  if (memo_pos_.size() < net_.nodes.size()) memo_pos_.resize(net_.nodes.size(), 0);
  uint32_t place = 0;
  walk_.assign(1, n.root);
  while (!walk_.empty()) {
    const uint32_t id = walk_.back();
    walk_.pop_back();
    const TaskNode& node = net_.nodes[id];
    memo_pos_[id] = ++place;
    if (node.kind != TaskNode::Task) {
      memo_key_.push_back(Value::fixnum(node.kind == TaskNode::Ordered ? -1 : -2));
      memo_key_.push_back(Value::fixnum(node.nkids));
      for (uint32_t k = node.nkids; k-- > 0;) walk_.push_back(net_.kids[node.kids + k]);
      continue;
    }
    const TaskInst& task = net_.tasks[node.task];
    memo_key_.push_back(Value::symbol(task.name));
    memo_key_.push_back(Value::fixnum(task.immediate ? 1 : 0));
    for (uint32_t i = 0; i < task.nargs; ++i) memo_key_.push_back(prover_.terms().value_of(net_.args[task.args + i]));
  }
  memo_key_.push_back(Value::fixnum(n.agenda.n));
  for (uint32_t i = 0; i < n.agenda.n; ++i) memo_key_.push_back(Value::fixnum(memo_pos_[net_.agenda[n.agenda.at + i]]));
}

bool Search::guide_memo_enter(const Node& n, uint32_t& memo_at) {
  if (n.root == TaskNetwork::kEmpty) return false;
  memo_key(n);
  size_t h = 0;
  for (Value v : memo_key_) h = h * 1000003u ^ lisp::hash_equal(v);
  if ((memo_.size() + 1) * 2 > memo_buckets_.size()) {
    std::vector<uint32_t> old = std::move(memo_buckets_);
    memo_buckets_.assign(std::max<size_t>(1024, old.size() * 2), 0u);
    for (uint32_t e : old) {
      if (e == 0) continue;
      size_t b = memo_[e - 1].hash & (memo_buckets_.size() - 1);
      while (memo_buckets_[b] != 0) b = (b + 1) & (memo_buckets_.size() - 1);
      memo_buckets_[b] = e;
    }
  }
  size_t b = h & (memo_buckets_.size() - 1);
  for (; memo_buckets_[b] != 0; b = (b + 1) & (memo_buckets_.size() - 1)) {
    const MemoEntry& e = memo_[memo_buckets_[b] - 1];
    if (e.hash != h || e.n != memo_key_.size() ||
        !std::equal(memo_key_.begin(), memo_key_.end(), memo_keys_.begin() + e.at, [](Value a, Value c) { return same_datum(a, c); }))
      continue;
    if (!e.failed) return false;  // an equal node above is still being searched
    // Its reasons are in frontier_ already: that search got at least as far.
    ++memo_hits_;
    return true;
  }
  // Bounded: past the cap the search goes on unmemoised (exact, only slower).
  if (memo_keys_.size() + memo_key_.size() > kMemoCap) return false;
  memo_at = static_cast<uint32_t>(memo_.size());
  memo_.push_back({h, static_cast<uint32_t>(memo_keys_.size()), static_cast<uint32_t>(memo_key_.size()), false});
  memo_keys_.insert(memo_keys_.end(), memo_key_.begin(), memo_key_.end());
  memo_buckets_[b] = memo_at + 1;
  return false;
}

VerifyResult Search::verify(const CompiledTasks& tasks, SourceLoc loc, const std::vector<Value>& actions,
                            bool internal_steps, const NamedSymbols* named, const StepHints* hints) {
  struct Unguide {
    Search& s;
    ~Unguide() {
      s.guide_ = nullptr;
      s.hints_ = nullptr;
      s.named_ = nullptr;
      s.renaming_.clear();
    }
  } unguide{*this};
  guide_ = &actions;
  hints_ = hints;
  named_ = named;
  renaming_.clear();
  guide_internal_ = internal_steps;
  steps_left_.assign(steps_left_.size(), 0);
  actions_left_.clear();
  for (uint32_t i = 0; i < actions.size(); ++i) {
    const SymbolId name = lisp::car(actions[i]).as_symbol();
    if (name >= steps_left_.size()) steps_left_.resize(size_t{name} + 1, 0);
    if (!unguided(name)) count_guide_step(i, +1);
  }
  matched_ = deepest_ = 0;
  frontier_.clear();
  memo_.clear();
  memo_keys_.clear();
  memo_buckets_.clear();
  memo_hits_ = 0;
  memo_on_ = !options_.optimize_cost && options_.which == PlanOptions::Which::First;
  struct MemoOff {
    Search& s;
    ~MemoOff() {
      s.memo_on_ = false;
      s.memo_ = {};
      s.memo_keys_ = {};
      s.memo_buckets_ = {};
    }
  } memo_off{*this};
  PlanResult r = run(tasks, loc);
  VerifyResult out;
  out.stats = r.stats;
  out.ok = !r.plans.empty();
  if (out.ok) out.plan = std::move(r.plans.front());
  out.matched = deepest_;
  out.reasons = std::move(frontier_);
  frontier_.clear();
  return out;
}

}  // namespace sc::shop::engine
