#include "shop/engine/prover.hpp"

#include <algorithm>
#include <numeric>

#include "lisp/printer.hpp"
#include "shop/engine/stack_room.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::engine {

namespace {
size_t hash_tuple(const Value* t, uint32_t n) {
  size_t h = n;
  for (uint32_t i = 0; i < n; ++i) h = h * 1000003u ^ (is_unbound(t[i]) ? 7u : lisp::hash_equal(t[i]));
  return h;
}
bool same_value(Value a, Value b) {
  if (is_unbound(a) || is_unbound(b)) return a == b;
  return same_datum(a, b);
}
}  // namespace

// ---------------------------------------------------------------------------- AnswerSet

bool AnswerSet::same_tuple(uint32_t i, const Value* tuple) const {
  const Value* old = (*this)[i];
  for (uint32_t k = 0; k < width_; ++k) {
    if (!same_value(old[k], tuple[k])) return false;
  }
  return true;
}

void AnswerSet::index_one(uint32_t i) {
  auto mask = static_cast<uint32_t>(table_.size() - 1);
  for (auto b = static_cast<uint32_t>(hashes_[i]) & mask;; b = (b + 1) & mask) {
    if (table_[b] == 0) {
      table_[b] = i + 1;
      return;
    }
  }
}

void AnswerSet::index_all() {
  size_t buckets = 16;
  while (buckets < size_t{count_} * 2 + 2) buckets *= 2;
  table_.assign(buckets, 0);
  for (uint32_t i = static_cast<uint32_t>(hashes_.size()); i < count_; ++i) hashes_.push_back(hash_tuple((*this)[i], width_));
  for (uint32_t i = 0; i < count_; ++i) index_one(i);
}

void AnswerSet::add(const Value* tuple) {
  if (count_ < kLinear) {
    for (uint32_t i = 0; i < count_; ++i) {
      if (same_tuple(i, tuple)) return;
    }
    values_.insert(values_.end(), tuple, tuple + width_);
    ++count_;
    return;
  }
  if (table_.empty()) index_all();
  size_t h = hash_tuple(tuple, width_);
  auto mask = static_cast<uint32_t>(table_.size() - 1);
  for (auto b = static_cast<uint32_t>(h) & mask; table_[b] != 0; b = (b + 1) & mask) {
    uint32_t i = table_[b] - 1;
    if (hashes_[i] == h && same_tuple(i, tuple)) return;
  }
  values_.insert(values_.end(), tuple, tuple + width_);
  hashes_.push_back(h);
  ++count_;
  if (size_t{count_} * 2 > table_.size()) index_all();
  else index_one(count_ - 1);
}

void AnswerSet::reorder(const std::vector<uint32_t>& order) {
  std::vector<Value> out;
  out.reserve(values_.size());
  for (uint32_t i : order) out.insert(out.end(), (*this)[i], (*this)[i] + width_);
  values_ = std::move(out);
  hashes_.clear();
  table_.clear();
}

// -------------------------------------------------------------------------------- Terms

bool Terms::unify_cell(uint32_t cell, Value v) {
  uint32_t c = b_.deref(cell);
  if (b_.cell(c).term != ~0u) return unify(terms_[b_.cell(c).term], b_.cell(c).term_base, v);
  Value cur = b_.value(c);
  if (!is_unbound(cur)) return same_datum(cur, v);
  if (v.is_symbol() && b_.has_task_vars()) {
    uint32_t other = b_.cell_named(v.as_symbol());
    if (other != ~0u) {
      uint32_t o = b_.deref(other);
      Value ov = b_.value(o);
      if (is_unbound(ov)) {
        b_.alias(c, o);
        return true;
      }
      v = ov;
    }
  }
  b_.bind(c, v);
  return true;
}

bool Terms::unify(const Term& t, uint32_t base, Value v) {
  switch (t.kind) {
    case Term::Const:
      if (v.is_symbol() && b_.has_task_vars()) {
        uint32_t cell = b_.cell_named(v.as_symbol());
        if (cell != ~0u) return unify_cell(cell, t.value);
      }
      return same_datum(t.value, v);
    case Term::Var:
      return unify_cell(base + t.slot, v);
    case Term::List: {
      if (v.is_symbol() && b_.has_task_vars() && b_.cell_named(v.as_symbol()) != ~0u) {
        return unify_cell(b_.cell_named(v.as_symbol()), materialize(t, base));
      }
      Value cell = v;
      for (uint32_t i = 0; i < t.count; ++i) {
        if (!cell.is_cons()) return false;
        if (!unify(terms_[t.first + i], base, lisp::car(cell))) return false;
        cell = lisp::cdr(cell);
      }
      if (t.dotted) return unify(terms_[t.first + t.count], base, cell);
      return cell.is_nil();
    }
  }
  return false;
}

bool Terms::unify(const Term& a, uint32_t base_a, const Term& b, uint32_t base_b) {
  if (a.kind == Term::Var && b_.cell(b_.deref(base_a + a.slot)).term != ~0u) {
    const auto& cell = b_.cell(b_.deref(base_a + a.slot));
    return unify(terms_[cell.term], cell.term_base, b, base_b);
  }
  if (b.kind == Term::Var && b_.cell(b_.deref(base_b + b.slot)).term != ~0u) {
    const auto& cell = b_.cell(b_.deref(base_b + b.slot));
    return unify(a, base_a, terms_[cell.term], cell.term_base);
  }
  if (a.kind == Term::Var && b.kind == Term::Var) {
    uint32_t ca = b_.deref(base_a + a.slot);
    uint32_t cb = b_.deref(base_b + b.slot);
    Value va = b_.value(ca);
    Value vb = b_.value(cb);
    if (is_unbound(va) && is_unbound(vb)) {
      b_.alias(ca, cb);
      return true;
    }
    if (is_unbound(va)) {
      b_.bind(ca, vb);
      return true;
    }
    if (is_unbound(vb)) {
      b_.bind(cb, va);
      return true;
    }
    return same_datum(va, vb);
  }
  if (a.kind == Term::List && b.kind == Term::List && !a.dotted && !b.dotted) {
    if (a.count != b.count) return false;
    for (uint32_t i = 0; i < a.count; ++i) {
      if (!unify(terms_[a.first + i], base_a, terms_[b.first + i], base_b)) return false;
    }
    return true;
  }
  if (a.kind == Term::List && b.kind == Term::List) return unify(a, base_a, materialize(b, base_b));
  if (b.kind == Term::Var || b.kind == Term::Const) {
    if (b.kind == Term::Var) {
      Value vb = b_.value(base_b + b.slot);
      if (is_unbound(vb)) {
        // a is a compound pattern: share it instead of copying, so that its variables stay live
        if (ground(a, base_a)) return unify(b, base_b, materialize(a, base_a));
        b_.bind_structure(b_.deref(base_b + b.slot), term_index(a), base_a);
        return true;
      }
      return unify(a, base_a, vb);
    }
    return unify(a, base_a, b.value);
  }
  // a is Var or Const, b is a List
  if (a.kind == Term::Var) {
    Value va = b_.value(base_a + a.slot);
    if (is_unbound(va)) {
      if (ground(b, base_b)) return unify(a, base_a, materialize(b, base_b));
      b_.bind_structure(b_.deref(base_a + a.slot), term_index(b), base_b);
      return true;
    }
    return unify(b, base_b, va);
  }
  return unify(b, base_b, a.value);
}

Value Terms::materialize(const Term& t, uint32_t base) const {
  switch (t.kind) {
    case Term::Const:
      return t.value;
    case Term::Var: {
      uint32_t c = b_.deref(base + t.slot);
      Value v = b_.value(c);
      return is_unbound(v) ? t.value : v;
    }
    case Term::List: {
      std::vector<Value> items;
      items.reserve(t.count);
      for (uint32_t i = 0; i < t.count; ++i) items.push_back(materialize(terms_[t.first + i], base));
      return lisp::list_from(items, t.dotted ? materialize(terms_[t.first + t.count], base) : lisp::NIL);
    }
  }
  return t.value;
}

Value Terms::value_of(Value datum) const {
  if (!b_.has_task_vars()) return datum;
  if (datum.is_symbol()) {
    uint32_t c = b_.cell_named(datum.as_symbol());
    if (c == ~0u) return datum;
    Value v = b_.value(c);
    return is_unbound(v) ? datum : v;
  }
  return datum;
}

bool Terms::ground(const Term& t, uint32_t base) const {
  switch (t.kind) {
    case Term::Const:
      return true;
    case Term::Var: {
      const auto& cell = b_.cell(b_.deref(base + t.slot));
      if (cell.term != ~0u) return ground(terms_[cell.term], cell.term_base);
      return !is_unbound(cell.value);
    }
    case Term::List:
      for (uint32_t i = 0; i < t.count + (t.dotted ? 1u : 0u); ++i) {
        if (!ground(terms_[t.first + i], base)) return false;
      }
      return true;
  }
  return true;
}

// ------------------------------------------------------------------------------- Prover

Value Prover::run_form(uint32_t handle, uint32_t base, SourceLoc) {
  const FormInfo& info = arrays_.forms[handle];
  // The frame as the form sees it: bound cells give their value, unbound ones the symbol.
  // Lisp code never re-enters the prover, so one scratch buffer serves every call.
  if (scratch_.size() < info.width) scratch_.resize(info.width);
  for (const auto& [slot, name] : info.slots) {
    Value v = b_.value(base + slot);
    scratch_[slot] = is_unbound(v) ? name : v;
  }
  return ev_.run(handle, scratch_.data());
}

void Prover::emit(Scope& sc) {
  if (sc.answers == nullptr) return;
  // Lisp code never re-enters the prover, and add() copies the tuple: one buffer serves all.
  if (tuple_.size() < sc.width) tuple_.resize(sc.width);
  Value* t = tuple_.data();
  for (uint32_t i = 0; i < sc.width; ++i) {
    uint32_t slot = sc.slots == nullptr ? i : sc.slots[i];
    t[i] = b_.value(sc.base + slot);
  }
  sc.answers->add(t);
}

void Prover::apply(const Value* tuple, uint32_t base, const uint32_t* slots, uint32_t n) {
  for (uint32_t i = 0; i < n; ++i) {
    if (is_unbound(tuple[i])) continue;
    uint32_t c = b_.deref(base + (slots == nullptr ? i : slots[i]));
    if (is_unbound(b_.value(c))) b_.bind(c, tuple[i]);
  }
}

void Prover::apply_frame(const Value* tuple, uint32_t base, uint32_t n) { apply(tuple, base, nullptr, n); }

void Prover::collect(uint32_t seq, uint32_t base, const uint32_t* slots, uint32_t width, AnswerSet& out, bool just1) {
  out.reset(width);
  Scope inner{base, slots, width, &out};
  const GoalSeq& s = d_.seqs[seq];
  Cont body{s.goals.data(), static_cast<uint32_t>(s.goals.size()), base, nullptr, nullptr};
  size_t mark = b_.mark();
  solve(&body, inner, just1);
  b_.undo_to(mark);
}

void Prover::find_all(uint32_t seq, uint32_t base, const std::vector<uint32_t>& slots, AnswerSet& out) {
  collect(seq, base, slots.data(), static_cast<uint32_t>(slots.size()), out, false);
}

void Prover::find_satisfiers(const Precondition& pre, uint32_t base, uint32_t nslots, bool just1, AnswerSet& out) {
  bool one = just1 || pre.mode == Precondition::First;
  collect(pre.seq, base, nullptr, nslots, out, one);
  if (pre.mode != Precondition::SortBy || out.size() < 2) return;
  // :sort-by -- keys evaluated per answer, CL's stable list sort with pred (default #'<).
  // Errors of the key or predicate (an undefined function) point at the :sort-by form.
  try {
    sort_answers(pre, base, nslots, out);
  } catch (const Error& e) {
    if (e.where().known() || !pre.loc.known()) throw;
    throw Error(e.what(), pre.loc);
  }
}

void Prover::sort_answers(const Precondition& pre, uint32_t base, uint32_t nslots, AnswerSet& out) {
  std::vector<Value> keys(out.size());
  for (uint32_t i = 0; i < out.size(); ++i) {
    size_t mark = b_.mark();
    apply_frame(out[i], base, nslots);
    keys[i] = run_form(pre.sort_key, base, pre.loc);
    b_.undo_to(mark);
  }
  Value pred = lisp::sym("<");
  if (pre.has_pred) pred = run_form(pre.sort_pred_form, base, pre.loc);
  std::vector<uint32_t> order(out.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    Value args[2] = {keys[a], keys[b]};
    return !ev_.funcall(pred, args, pre.loc).is_nil();
  });
  out.reorder(order);
}

void Prover::trace_lookup(SymbolId predicate, const Value* values, const bool* bound, uint32_t arity) {
  AtomPattern p{predicate, std::vector<Value>(values, values + arity), std::vector<bool>(bound, bound + arity), false};
  trace_->push_back(std::move(p));
}

const Goal* Prover::first_failing_goal(const Precondition& pre, uint32_t base) {
  const GoalSeq* seq = &d_.seqs[pre.seq];
  while (seq->goals.size() == 1) {
    const Goal& g = d_.goals[seq->goals[0]];
    if (g.kind != GoalKind::SubQuery || g.imply) break;
    seq = &d_.seqs[g.seqs[0]];
  }
  for (uint32_t k = 1; k <= seq->goals.size(); ++k) {
    Scope sc{base, nullptr, 0, nullptr};
    Cont prefix{seq->goals.data(), k, base, nullptr, nullptr};
    size_t mark = b_.mark();
    bool ok = solve(&prefix, sc, true);
    b_.undo_to(mark);
    if (!ok) return &d_.goals[seq->goals[k - 1]];
  }
  return nullptr;
}

bool Prover::holds(Value atom) {
  // A ground atom: state membership first, then the axioms (just1, as protection-ok does).
  SymbolId pred = lisp::car(atom).as_symbol();
  std::vector<Value> args = lisp::to_vector(lisp::cdr(atom));
  if (trace_ != nullptr) {
    trace_->push_back(AtomPattern{pred, args, std::vector<bool>(args.size(), true), false});
  }
  if (state_.find_present(pred, args.data(), static_cast<uint32_t>(args.size())) != kNone) return true;
  if (d_.axioms_of.count(pred) == 0) return false;
  // Build a throw-away goal: constants only.
  Goal g;
  g.kind = GoalKind::Atom;
  g.predicate = pred;
  std::vector<Term> consts;
  for (Value a : args) {
    Term t;
    t.value = a;
    consts.push_back(t);
  }
  Overlay<Term>& terms = arrays_.terms;
  auto first = static_cast<uint32_t>(terms.size());
  terms.append(consts.begin(), consts.end());
  g.args = TermRange{first, static_cast<uint32_t>(consts.size())};
  Scope sc{b_.top(), nullptr, 0, nullptr};
  Cont rest{nullptr, 0, 0, nullptr, nullptr};
  size_t mark = b_.mark();
  bool ok = solve_axioms(g, b_.top(), rest, sc, true);
  b_.undo_to(mark);
  terms.truncate(first);
  return ok;
}

bool Prover::continue_with(const AnswerSet& u, uint32_t base, const uint32_t* slots, const Cont& rest,
                           Scope& sc, bool just1) {
  // incorporate-unifiers: just1 walks the answers forward and stops at the first success;
  // the all-solutions union puts each later answer's results in front (reverse walk).
  bool any = false;
  for (uint32_t k = 0; k < u.size(); ++k) {
    uint32_t i = just1 ? k : u.size() - 1 - k;
    size_t mark = b_.mark();
    apply(u[i], base, slots, u.width());
    bool r = solve(&rest, sc, just1);
    b_.undo_to(mark);
    if (r && just1) return true;
    any = any || r;
  }
  return any;
}

bool Prover::solve(const Cont* k, Scope& sc, bool just1) {
  while (k != nullptr && k->n == 0) {
    if (k->cut != nullptr) *k->cut = true;
    k = k->next;
  }
  if (k == nullptr) {
    emit(sc);
    return true;
  }
  const Goal& g = d_.goals[k->goals[0]];
  const uint32_t base = k->base;
  Cont rest{k->goals + 1, k->n - 1, base, k->next, nullptr};
  switch (g.kind) {
    case GoalKind::True:
      return solve(&rest, sc, just1);
    case GoalKind::Atom:
      return solve_atom(g, base, rest, sc, just1);
    case GoalKind::SubQuery: {
      AnswerPool::Lease lease(pool_);
      AnswerSet& u = *lease;
      collect(g.seqs[0], base, g.query_slots.data(), static_cast<uint32_t>(g.query_slots.size()), u, false);
      return continue_with(u, base, g.query_slots.data(), rest, sc, just1);
    }
    case GoalKind::Or: {
      // Each disjunct's answers in turn; all-solutions puts later disjuncts first.
      std::vector<std::pair<uint32_t, size_t>> parts;  // seq, offset of its slot list
      size_t off = 0;
      for (uint32_t seq : g.seqs) {
        parts.emplace_back(seq, off);
        off += 1 + g.query_slots[off];
      }
      bool any = false;
      for (size_t n = 0; n < parts.size(); ++n) {
        auto [seq, at] = parts[just1 ? n : parts.size() - 1 - n];
        const uint32_t* slots = g.query_slots.data() + at + 1;
        uint32_t width = g.query_slots[at];
        AnswerPool::Lease lease(pool_);
      AnswerSet& u = *lease;
        collect(seq, base, slots, width, u, false);
        bool r = continue_with(u, base, slots, rest, sc, just1);
        if (r && just1) return true;
        any = any || r;
      }
      return any;
    }
    case GoalKind::Not: {
      Scope probe{base, nullptr, 0, nullptr};
      const GoalSeq& s = d_.seqs[g.seqs[0]];
      Cont body{s.goals.data(), static_cast<uint32_t>(s.goals.size()), base, nullptr, nullptr};
      size_t mark = b_.mark();
      bool found = solve(&body, probe, true);
      b_.undo_to(mark);
      if (found) return false;
      return solve(&rest, sc, just1);
    }
    case GoalKind::Forall:
    case GoalKind::Exists: {
      AnswerPool::Lease lease(pool_);
      AnswerSet& u = *lease;
      collect(g.seqs[0], base, g.query_slots.data(), static_cast<uint32_t>(g.query_slots.size()), u, false);
      const GoalSeq& conds = d_.seqs[g.seqs[1]];
      bool forall = g.kind == GoalKind::Forall;
      bool decided = !forall;  // exists: fails unless some bound satisfies the conditions
      for (uint32_t i = 0; i < u.size(); ++i) {
        size_t mark = b_.mark();
        apply(u[i], base, g.query_slots.data(), u.width());
        Scope probe{base, nullptr, 0, nullptr};
        Cont body{conds.goals.data(), static_cast<uint32_t>(conds.goals.size()), base, nullptr, nullptr};
        bool ok = solve(&body, probe, true);
        b_.undo_to(mark);
        if (forall && !ok) return false;
        if (!forall && ok) {
          decided = false;
          break;
        }
      }
      if (!forall && decided) return false;
      return solve(&rest, sc, just1);
    }
    case GoalKind::Eval: {
      Value v = run_form(g.form, base, g.loc);
      if (v.is_nil()) return false;
      return solve(&rest, sc, just1);
    }
    case GoalKind::Assign: {
      Value v = run_form(g.form, base, g.loc);
      if (!g.var_is_slot) {
        if (!lisp::equalp(g.var_value, v)) return false;
        return solve(&rest, sc, just1);
      }
      uint32_t c = b_.deref(base + g.var_slot);
      Value cur = b_.value(c);
      if (!is_unbound(cur)) {
        if (!lisp::equalp(cur, v)) return false;
        return solve(&rest, sc, just1);
      }
      size_t mark = b_.mark();
      b_.bind(c, v);
      bool r = solve(&rest, sc, just1);
      b_.undo_to(mark);
      return r;
    }
    case GoalKind::AssignStar: {
      Value list = run_form(g.form, base, g.loc);
      std::vector<Value> items = lisp::to_vector(list);
      bool any = false;
      for (size_t n = 0; n < items.size(); ++n) {
        Value v = items[just1 ? n : items.size() - 1 - n];
        size_t mark = b_.mark();
        bool ok = true;
        if (g.var_is_slot) {
          uint32_t c = b_.deref(base + g.var_slot);
          Value cur = b_.value(c);
          if (is_unbound(cur)) b_.bind(c, v);
          else ok = lisp::equalp(cur, v);
        } else {
          ok = lisp::equalp(g.var_value, v);
        }
        bool r = ok && solve(&rest, sc, just1);
        b_.undo_to(mark);
        if (r && just1) return true;
        any = any || r;
      }
      return any;
    }
    case GoalKind::Setof:
    case GoalKind::Bagof: {
      AnswerPool::Lease lease(pool_);
      AnswerSet& u = *lease;
      collect(g.seqs[0], base, g.query_slots.data(), static_cast<uint32_t>(g.query_slots.size()), u, false);
      if (u.size() == 0) return false;
      std::vector<Value> items;
      const Term& t = arrays_.terms[g.args.first];
      for (uint32_t i = 0; i < u.size(); ++i) {
        size_t mark = b_.mark();
        apply(u[i], base, g.query_slots.data(), u.width());
        Value v = terms_.materialize(t, base);
        b_.undo_to(mark);
        if (g.kind == GoalKind::Setof &&
            std::any_of(items.begin(), items.end(), [&](Value o) { return lisp::equal(o, v); })) {
          continue;
        }
        items.push_back(v);
      }
      Value result = lisp::list_from(items);
      uint32_t c = b_.deref(base + g.var_slot);
      Value cur = b_.value(c);
      if (!is_unbound(cur)) {
        if (!lisp::equal(cur, result)) return false;
        return solve(&rest, sc, just1);
      }
      size_t mark = b_.mark();
      b_.bind(c, result);
      bool r = solve(&rest, sc, just1);
      b_.undo_to(mark);
      return r;
    }
    case GoalKind::Meta: {
      Value v = b_.value(base + g.var_slot);
      if (is_unbound(v) || !v.is_cons() || !lisp::car(v).is_symbol()) {
        throw Error("a variable used as a goal must be bound to a ground atom, found " +
                        (is_unbound(v) ? lisp::print(g.source) : lisp::print(v)),
                    g.loc);
      }
      if (!holds(v)) return false;
      return solve(&rest, sc, just1);
    }
    case GoalKind::Malformed:
      throw Error("expected a logical expression, found " + lisp::print(g.source), g.loc);
    case GoalKind::Enforce: {
      AnswerPool::Lease lease(pool_);
      AnswerSet& u = *lease;
      collect(g.seqs[0], base, g.query_slots.data(), static_cast<uint32_t>(g.query_slots.size()), u, just1);
      if (u.size() == 0) {
        std::string message;
        if (g.args.count > 0) {
          std::vector<Value> args{lisp::NIL};
          for (uint32_t i = 0; i < g.args.count; ++i) args.push_back(terms_.materialize(arrays_.terms[g.args.first + i], base));
          Value text = ev_.funcall(lisp::sym("FORMAT"), args, g.loc);
          message = text.is_string() ? lisp::as_string(text) : lisp::print(text, lisp::PrintStyle::Princ);
        } else {
          message = "enforce failed: " + lisp::print(g.source);
        }
        throw Error(message, g.loc);
      }
      return continue_with(u, base, g.query_slots.data(), rest, sc, just1);
    }
  }
  return false;
}

bool Prover::solve_atom(const Goal& g, uint32_t base, const Cont& rest, Scope& sc, bool just1) {
  ++inferences_;
  const uint32_t arity = g.args.count;
  Value vals[16];
  bool bound[16];
  std::vector<Value> vbig;
  std::unique_ptr<bool[]> bbig;
  Value* values = vals;
  bool* is_bound = bound;
  if (arity > 16) {
    vbig.resize(arity);
    bbig = std::make_unique<bool[]>(arity);
    values = vbig.data();
    is_bound = bbig.get();
  }
  bool all_atomic = true;
  for (uint32_t i = 0; i < arity; ++i) {
    const Term& t = arrays_.terms[g.args.first + i];
    Value v = t.kind == Term::Const ? t.value : t.kind == Term::Var ? b_.value(base + t.slot) : kUnbound;
    if (t.kind == Term::Var && !is_unbound(v) && !terms_.ground(t, base)) v = kUnbound;
    if (!is_unbound(v) && v.is_symbol() && b_.has_task_vars() && b_.cell_named(v.as_symbol()) != ~0u) v = kUnbound;
    is_bound[i] = !is_unbound(v);
    values[i] = v;
    if (!is_bound[i] || v.is_cons()) all_atomic = false;
  }
  if (trace_ != nullptr) trace_lookup(g.predicate, values, is_bound, arity);
  bool any = false;
  auto try_record = [&](uint32_t r) -> bool {
    if ((++records_tried_ & 4095u) == 0 && guard_ != nullptr) guard_->check_clock_and_memory();
    const AtomRecord& rec = state_.record(r);
    if (rec.arity != arity) return false;
    const Value* args = state_.args(r);
    size_t mark = b_.mark();
    bool ok = true;
    for (uint32_t i = 0; i < arity && ok; ++i) {
      if (is_bound[i]) ok = same_datum(values[i], args[i]);
      else ok = terms_.unify(arrays_.terms[g.args.first + i], base, args[i]);
    }
    bool r2 = ok && solve(&rest, sc, just1);
    b_.undo_to(mark);
    return r2;
  };
  if (all_atomic) {
    uint32_t r = state_.find_present(g.predicate, values, arity);
    if (r != kNone) {
      any = try_record(r);
      if (any && just1) return true;
    }
  } else {
    const Chain* chain = state_.best_chain(g.predicate, arity, values, is_bound);
    if (chain != nullptr) {
      if (just1) {
        for (uint32_t r = chain->head; r != kNone; r = state_.next_in(chain, r)) {
          if (try_record(r)) return true;
        }
      } else {
        for (uint32_t r = chain->tail; r != kNone; r = state_.prev_in(chain, r)) {
          if (try_record(r)) any = true;
        }
      }
    }
  }
  if (!g.has_axioms) return any;
  bool ax = solve_axioms(g, base, rest, sc, just1);
  return any || ax;
}

bool Prover::solve_axioms(const Goal& g, uint32_t base, const Cont& rest, Scope& sc, bool just1) {
  if (stack_room_low()) {  // recursive axioms nest as deep as their data
    bool found = false;
    run_on_fresh_stack([&] { found = solve_axioms(g, base, rest, sc, just1); });
    return found;
  }
  const std::vector<uint32_t>& list = *d_.axioms_of.find(g.predicate);
  bool any = false;
  for (size_t n = 0; n < list.size(); ++n) {
    // just1: definition order, first success wins; all: later axioms' answers first.
    const CompiledAxiom& ax = d_.axioms[list[just1 ? n : list.size() - 1 - n]];
    if (ax.head.count != g.args.count) continue;
    uint32_t top = b_.top();
    uint32_t frame = b_.push_frame(ax.nslots);
    size_t mark = b_.mark();
    bool unified = true;
    for (uint32_t i = 0; i < ax.head.count && unified; ++i) {
      unified = terms_.unify(arrays_.terms[ax.head.first + i], frame, arrays_.terms[g.args.first + i], base);
    }
    bool found = false;
    if (unified) {
      for (const CompiledAxiom::Body& body : ax.bodies) {
        bool committed = false;
        Cont cut{nullptr, 0, 0, &rest, &committed};
        const GoalSeq& s = d_.seqs[body.seq];
        Cont k{s.goals.data(), static_cast<uint32_t>(s.goals.size()), frame, &cut, nullptr};
        found = solve(&k, sc, just1 || body.first);
        if (found || committed) break;
      }
    }
    b_.undo_to(mark);
    b_.pop_to(top);
    if (found && just1) return true;
    any = any || found;
  }
  return any;
}

}  // namespace sc::shop::engine
