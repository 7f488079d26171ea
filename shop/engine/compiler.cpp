#include "shop/engine/compiler.hpp"

#include <algorithm>

#include "lisp/list_access.hpp"
#include "lisp/printer.hpp"
#include "shop/model/pddl_effect.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::engine {

namespace {

using lisp::car;
using lisp::cdr;
using lisp::NIL;

bool is_var(Value v) { return v.is_symbol() && lisp::symbol_info(v).variable; }
SourceLoc where(Value form, SourceLoc fallback) {
  SourceLoc l = lisp::loc_of(form);
  return l.known() ? l : fallback;
}

// The variables of one schema: name -> slot. Slots referenced while a collector is open are
// recorded in it (the answer tuple of a sub-query).
class Frame {
 public:
  uint32_t slot(Value var) {
    uint32_t s;
    if (lisp::symbol_info(var).anonymous) {
      s = fresh(var);
    } else {
      auto [it, added] = slots_.try_emplace(var.as_symbol(), static_cast<uint32_t>(names_.size()));
      if (added) names_.push_back(var);
      s = it->second;
    }
    for (auto* c : collectors_) {
      if (std::find(c->begin(), c->end(), s) == c->end()) c->push_back(s);
    }
    return s;
  }
  uint32_t fresh(Value var) {
    names_.push_back(var);
    return static_cast<uint32_t>(names_.size() - 1);
  }
  void open(std::vector<uint32_t>* c) { collectors_.push_back(c); }
  void close() { collectors_.pop_back(); }
  [[nodiscard]] uint32_t size() const { return static_cast<uint32_t>(names_.size()); }
  [[nodiscard]] const std::vector<Value>& names() const { return names_; }

 private:
  std::unordered_map<SymbolId, uint32_t> slots_;
  std::vector<Value> names_;
  std::vector<std::vector<uint32_t>*> collectors_;
};

class Compiler {
 public:
  // `d` null: compiles only task lists (a problem's) into a search's own arrays. Otherwise
  // `a` continues the (still empty) arrays of `d`, which take them over at the end.
  Compiler(CompiledDomain* d, SearchArrays& a, Evaluator& ev)
      : d_(d), terms_(a.terms), templates_(a.task_templates), forms_(a.forms), ev_(ev) {}

  Term term(Value v, Frame& f) {
    Term t;
    if (is_var(v)) {
      t.kind = Term::Var;
      t.slot = f.slot(v);
      t.value = v;
      return t;
    }
    if (v.is_cons() && contains_var(v)) {
      std::vector<Term> items;
      Value cell = v;
      for (; cell.is_cons(); cell = cdr(cell)) items.push_back(term(car(cell), f));
      t.kind = Term::List;
      t.count = static_cast<uint32_t>(items.size());
      if (!cell.is_nil()) {
        t.dotted = true;
        items.push_back(term(cell, f));
      }
      t.first = static_cast<uint32_t>(terms_.size());
      terms_.append(items.begin(), items.end());
      return t;
    }
    t.value = v;
    return t;
  }

  TermRange terms(Value list, Frame& f, SourceLoc loc) {
    std::vector<Term> items;
    Value cell = list;
    for (; cell.is_cons(); cell = cdr(cell)) items.push_back(term(car(cell), f));
    if (!cell.is_nil()) throw Error("expected a proper list of terms, found " + lisp::brief(list), loc);
    TermRange r{static_cast<uint32_t>(terms_.size()), static_cast<uint32_t>(items.size())};
    terms_.append(items.begin(), items.end());
    return r;
  }

  uint32_t form(Value v, Frame& f, SourceLoc loc) {
    FormInfo info;
    uint32_t handle = ev_.compile(v, [&f, &info](SymbolId s) {
      uint32_t slot = f.slot(Value::symbol(s));
      bool seen = false;
      for (auto& [used, name] : info.slots) seen = seen || used == slot;
      if (!seen) info.slots.emplace_back(slot, Value::symbol(s));
      info.width = std::max(info.width, slot + 1);
      return static_cast<int>(slot);
    }, loc);
    forms_.set(handle, std::move(info));
    return handle;
  }

  uint32_t new_seq(std::vector<uint32_t> goals) {
    d_->seqs.push_back(GoalSeq{std::move(goals)});
    return static_cast<uint32_t>(d_->seqs.size() - 1);
  }
  uint32_t new_goal(Goal g) {
    d_->goals.push_back(std::move(g));
    return static_cast<uint32_t>(d_->goals.size() - 1);
  }

  // A "goals" argument of find-satisfiers / seek-satisfiers: a list of goals when its car is
  // a list, else one goal.
  uint32_t goals(Value gs, Frame& f, SourceLoc loc) {
    if (gs.is_nil()) return d_->true_seq;
    if (!gs.is_cons()) throw Error("expected a goal or a list of goals, found " + lisp::brief(gs), loc);
    // A leading variable is a goal that substitution will fill in (and ?g (all-true ?rest)).
    if (car(gs).is_list() || is_var(car(gs))) return list_of_goals(gs, f, loc);
    return new_seq({goal(gs, f, loc)});
  }

  uint32_t list_of_goals(Value list, Frame& f, SourceLoc loc) {
    std::vector<uint32_t> out;
    for (Value cell = list; cell.is_cons(); cell = cdr(cell)) {
      // SHOP3 reads a goal list whose next element is a symbol as one atom made of the rest:
      // ((different ?a ?b) hoist ?h) is (different ?a ?b) followed by (hoist ?h).
      Value e = car(cell);
      if (e.is_symbol() && !e.is_nil() && !is_var(e)) {
        out.push_back(goal(cell, f, where(cell, loc)));
        break;
      }
      out.push_back(element(e, f, where(cell, loc)));
    }
    return new_seq(std::move(out));
  }

  // One element of a goal list: a list of goals stands for their conjunction.
  uint32_t element(Value e, Frame& f, SourceLoc loc) {
    if (e.is_cons() && car(e).is_list()) {
      if (lisp::length(e) == 1) return goal(car(e), f, loc);
      std::vector<uint32_t> slots;
      uint32_t body = collecting(f, slots, [&] { return list_of_goals(e, f, loc); });
      return sub_query(body, e, f, loc, std::move(slots));
    }
    if (e.is_nil()) return sub_query(d_->true_seq, e, f, loc);
    return goal(e, f, loc);
  }

  uint32_t sub_query(uint32_t seq, Value source, Frame&, SourceLoc loc, std::vector<uint32_t> slots = {}) {
    Goal g;
    g.kind = GoalKind::SubQuery;
    g.seqs = {seq};
    g.query_slots = std::move(slots);
    g.source = source;
    g.loc = loc;
    return new_goal(std::move(g));
  }

  // Compiles `fn` while collecting the slots it references.
  template <class Fn>
  uint32_t collecting(Frame& f, std::vector<uint32_t>& slots, Fn fn) {
    f.open(&slots);
    uint32_t r = fn();
    f.close();
    return r;
  }

  uint32_t goal(Value g, Frame& f, SourceLoc outer) {
    SourceLoc loc = where(g, outer);
    if (g.is_nil()) return sub_query(d_->true_seq, g, f, loc);
    if (is_var(g)) {
      Goal meta;
      meta.kind = GoalKind::Meta;
      meta.var_slot = f.slot(g);
      meta.source = g;
      meta.loc = loc;
      return new_goal(std::move(meta));
    }
    if (!g.is_cons() || !car(g).is_symbol() || is_var(car(g))) {
      Goal bad;  // SHOP3 rejects it only when a branch actually tries it
      bad.kind = GoalKind::Malformed;
      bad.source = g;
      bad.loc = loc;
      return new_goal(std::move(bad));
    }
    Value head = car(g);
    Goal out;
    out.source = g;
    out.loc = loc;
    const std::string& name = lisp::symbol_name(head);
    size_t n = lisp::length(g);
    auto need = [&](size_t min, size_t max) {
      if (n < min || n > max) throw Error(fmt::format("wrong number of arguments in {}", lisp::brief(g)), loc);
    };
    if (name == "AND") {
      std::vector<uint32_t> slots;
      uint32_t body = collecting(f, slots, [&] { return goals(cdr(g), f, loc); });
      return sub_query(body, g, f, loc, std::move(slots));
    }
    if (name == "OR") {
      out.kind = GoalKind::Or;
      for (Value cell = cdr(g); cell.is_cons(); cell = cdr(cell)) {
        std::vector<uint32_t> slots;
        out.seqs.push_back(collecting(f, slots, [&] { return goals(car(cell), f, where(cell, loc)); }));
        // one query tuple per disjunct: store them consecutively, separated by a marker count
        out.query_slots.push_back(static_cast<uint32_t>(slots.size()));
        out.query_slots.insert(out.query_slots.end(), slots.begin(), slots.end());
      }
      return new_goal(std::move(out));
    }
    if (name == "NOT") {
      need(2, 2);
      out.kind = GoalKind::Not;
      out.seqs = {goals(cdr(g), f, loc)};
      return new_goal(std::move(out));
    }
    if (name == "IMPLY") {
      need(3, 3);
      std::vector<uint32_t> slots;
      uint32_t body = collecting(f, slots, [&] {
        Goal neg;
        neg.kind = GoalKind::Not;
        neg.seqs = {goals(lisp::list({lisp::nth_or_nil(g, 1)}), f, loc)};  // (not A) seeks (A)
        neg.source = lisp::nth_or_nil(g, 1);
        neg.loc = loc;
        uint32_t antecedent = neg.seqs[0];
        Goal disj;
        disj.kind = GoalKind::Or;
        std::vector<uint32_t> s1;
        disj.seqs.push_back(collecting(f, s1, [&] { return new_seq({new_goal(std::move(neg))}); }));
        std::vector<uint32_t> s2;
        disj.seqs.push_back(collecting(f, s2, [&] { return goals(lisp::nth_or_nil(g, 2), f, loc); }));
        disj.query_slots.push_back(static_cast<uint32_t>(s1.size()));
        disj.query_slots.insert(disj.query_slots.end(), s1.begin(), s1.end());
        disj.query_slots.push_back(static_cast<uint32_t>(s2.size()));
        disj.query_slots.insert(disj.query_slots.end(), s2.begin(), s2.end());
        disj.source = g;
        disj.loc = loc;
        imply_antecedent_ = antecedent;
        return new_seq({new_goal(std::move(disj))});
      });
      uint32_t id = sub_query(body, g, f, loc, std::move(slots));
      d_->goals[id].imply = true;
      d_->goals[id].imply_antecedent = imply_antecedent_;
      return id;
    }
    if (name == "FORALL" || name == "EXISTS") {
      need(4, 4);
      out.kind = name == "FORALL" ? GoalKind::Forall : GoalKind::Exists;
      std::vector<uint32_t> slots;
      uint32_t bounds = collecting(f, slots, [&] { return goals(lisp::nth_or_nil(g, 2), f, loc); });
      out.seqs = {bounds, goals(lisp::nth_or_nil(g, 3), f, loc)};
      out.query_slots = std::move(slots);
      return new_goal(std::move(out));
    }
    if (name == "EVAL") {
      need(2, 2);
      out.kind = GoalKind::Eval;
      out.form = form(lisp::nth_or_nil(g, 1), f, loc);
      return new_goal(std::move(out));
    }
    if (name == "CALL") {
      need(2, ~size_t{0});
      out.kind = GoalKind::Eval;
      out.form = form(cdr(g), f, loc);
      return new_goal(std::move(out));
    }
    if (name == "ASSIGN" || name == "ASSIGN*") {
      need(3, 3);
      out.kind = name == "ASSIGN" ? GoalKind::Assign : GoalKind::AssignStar;
      Value var = lisp::nth_or_nil(g, 1);
      if (is_var(var)) out.var_slot = f.slot(var);
      else {
        out.var_is_slot = false;
        out.var_value = var;
      }
      out.form = form(lisp::nth_or_nil(g, 2), f, loc);
      return new_goal(std::move(out));
    }
    if (name == "SETOF" || name == "BAGOF") {
      need(4, 4);
      out.kind = name == "SETOF" ? GoalKind::Setof : GoalKind::Bagof;
      std::vector<uint32_t> slots;
      out.seqs = {collecting(f, slots, [&] { return new_seq({element(lisp::nth_or_nil(g, 2), f, loc)}); })};
      out.query_slots = std::move(slots);
      out.args = terms(lisp::list({lisp::nth_or_nil(g, 1)}), f, loc);
      Value outvar = lisp::nth_or_nil(g, 3);
      if (!is_var(outvar)) throw Error("setof/bagof output must be a variable: " + lisp::brief(g), loc);
      out.var_slot = f.slot(outvar);
      return new_goal(std::move(out));
    }
    if (name == "ENFORCE") {
      need(2, ~size_t{0});
      out.kind = GoalKind::Enforce;
      std::vector<uint32_t> slots;
      out.seqs = {collecting(f, slots, [&] { return new_seq({element(lisp::nth_or_nil(g, 1), f, loc)}); })};
      out.query_slots = std::move(slots);
      out.args = terms(cdr(cdr(g)), f, loc);
      return new_goal(std::move(out));
    }
    out.kind = GoalKind::Atom;
    out.predicate = head.as_symbol();
    out.args = terms(cdr(g), f, loc);
    return new_goal(std::move(out));
  }

  Precondition precondition(Value pre, Frame& f, SourceLoc loc) {
    Precondition p;
    p.empty = pre.is_nil();
    if (pre.is_cons() && lisp::is_symbol_named(car(pre), ":FIRST")) {
      p.mode = Precondition::First;
      p.seq = goals(cdr(pre), f, loc);
    } else if (pre.is_cons() && lisp::is_symbol_named(car(pre), ":SORT-BY")) {
      p.mode = Precondition::SortBy;
      p.loc = loc;
      size_t n = lisp::length(pre);
      if (n != 3 && n != 4) throw Error("expected (:sort-by key [pred] goals), found " + lisp::brief(pre), loc);
      p.sort_key = form(lisp::nth_or_nil(pre, 1), f, loc);
      if (n == 4) {
        p.has_pred = true;
        p.sort_pred = lisp::nth_or_nil(pre, 2);
        p.sort_pred_form = form(lisp::nth_or_nil(pre, 2), f, loc);
      }
      p.seq = goals(lisp::nth_or_nil(pre, n == 3 ? 2 : 3), f, loc);
    } else {
      p.seq = goals(pre, f, loc);
    }
    return p;
  }

  uint32_t task_list(Value tl, Frame& f, SourceLoc outer) {
    // Interned once: problem task lists are compiled on every plan() call.
    static const Value kOrdered = lisp::well_known_sym(":ORDERED"), kUnordered = lisp::well_known_sym(":UNORDERED"),
                       kTask = lisp::well_known_sym(":TASK"), kImmediate = lisp::well_known_sym(":IMMEDIATE"), kCall = lisp::well_known_sym("CALL");
    SourceLoc loc = where(tl, outer);
    TaskTemplate t;
    t.loc = loc;
    if (tl.is_nil()) {
      TaskTemplate inop;
      inop.name = lisp::intern("!!INOP");
      inop.loc = loc;
      t.kind = TaskTemplate::Ordered;
      t.children = {add_template(std::move(inop))};
      return add_template(std::move(t));
    }
    if (!tl.is_cons()) throw Error("expected a task or a task list, found " + lisp::brief(tl), loc);
    Value head = car(tl);
    if (head == kOrdered || head == kUnordered) {
      t.kind = head == kOrdered ? TaskTemplate::Ordered : TaskTemplate::Unordered;
      for (Value cell = cdr(tl); cell.is_cons(); cell = cdr(cell)) {
        t.children.push_back(task_list(car(cell), f, where(cell, loc)));
      }
      return add_template(std::move(t));
    }
    if (head.is_symbol()) {
      Value body = tl;
      if (head == kTask) body = cdr(body);
      if (car(body) == kImmediate) {
        t.immediate = true;
        body = cdr(body);
      }
      Value name = car(body);
      if (!name.is_symbol() || name.is_nil() || is_var(name)) {
        throw Error("expected a task name, found " + lisp::brief(tl), loc);
      }
      t.kind = TaskTemplate::Task;
      t.name = name.as_symbol();
      // Atomic arguments (the usual case) go straight to terms_; otherwise the argument
      // terms collect on a scratch stack first, as a compound argument's own elements go to
      // terms_ while it is compiled.
      bool atomic = true;
      for (Value cell = cdr(body); cell.is_cons() && atomic; cell = cdr(cell)) atomic = !car(cell).is_cons();
      if (atomic) {
        t.args.first = static_cast<uint32_t>(terms_.size());
        for (Value cell = cdr(body); cell.is_cons(); cell = cdr(cell)) {
          Term a = term(car(cell), f);
          terms_.push_back(a);
        }
        t.args.count = static_cast<uint32_t>(terms_.size()) - t.args.first;
        return add_template(std::move(t));
      }
      const size_t at = arg_terms_.size();
      uint32_t n = 0;
      for (Value cell = cdr(body); cell.is_cons(); cell = cdr(cell), ++n) {
        Value arg = car(cell);
        if (arg.is_cons() && car(arg) == kCall) {
          t.arg_forms.resize(n, 0);
          t.arg_forms.push_back(static_cast<int32_t>(form(cdr(arg), f, where(cell, loc)) + 1));
          arg_terms_.push_back(Term{});
        } else {
          if (!t.arg_forms.empty()) t.arg_forms.push_back(0);
          Term a = term(arg, f);
          arg_terms_.push_back(a);
        }
      }
      t.args = TermRange{static_cast<uint32_t>(terms_.size()), n};
      terms_.append(arg_terms_.begin() + static_cast<std::ptrdiff_t>(at), arg_terms_.end());
      arg_terms_.resize(at);
      return add_template(std::move(t));
    }
    t.kind = TaskTemplate::Ordered;
    for (Value cell = tl; cell.is_cons(); cell = cdr(cell)) {
      t.children.push_back(task_list(car(cell), f, where(cell, loc)));
    }
    return add_template(std::move(t));
  }

  uint32_t add_template(TaskTemplate t) {
    templates_.push_back(std::move(t));
    return static_cast<uint32_t>(templates_.size() - 1);
  }

  uint32_t effect(Value item, Frame& f, SourceLoc outer) {
    SourceLoc loc = where(item, outer);
    Effect e;
    e.loc = loc;
    if (is_var(item)) {  // :add (?fact): the atom ?fact is bound to when the operator applies
      e.kind = Effect::Splice;
      e.single_atom = true;
      e.list = term(item, f);
      d_->effects.push_back(std::move(e));
      return static_cast<uint32_t>(d_->effects.size() - 1);
    }
    if (!item.is_cons() || !car(item).is_symbol()) throw Error("expected an atom in an effect list, found " + lisp::brief(item), loc);
    if (lisp::is_symbol_named(car(item), "FORALL")) {
      if (lisp::length(item) != 4) throw Error("expected (forall (vars) bounds atoms), found " + lisp::brief(item), loc);
      e.kind = Effect::Forall;
      std::vector<uint32_t> slots;
      e.bounds = collecting(f, slots, [&] { return goals(lisp::nth_or_nil(item, 2), f, loc); });
      e.query_slots = std::move(slots);
      Value atoms = lisp::nth_or_nil(item, 3);
      if (atoms.is_cons() && !car(atoms).is_list()) atoms = lisp::list({atoms});
      for (Value cell = atoms; cell.is_cons(); cell = cdr(cell)) e.atoms.push_back(effect(car(cell), f, loc));
    } else if (lisp::is_symbol_named(car(item), ":PROTECTION")) {
      Value atom = lisp::nth_or_nil(item, 1);
      if (is_var(atom)) {
        e.kind = Effect::Splice;
        e.protected_atom = true;
        e.list = term(atom, f);
        d_->effects.push_back(std::move(e));
        return static_cast<uint32_t>(d_->effects.size() - 1);
      }
      if (!atom.is_cons() || !car(atom).is_symbol()) throw Error("expected (:protection atom), found " + lisp::brief(item), loc);
      e.kind = Effect::Protection;
      e.predicate = car(atom).as_symbol();
      e.args = terms(cdr(atom), f, loc);
    } else {
      e.kind = Effect::Atom;
      e.predicate = car(item).as_symbol();
      e.args = terms(cdr(item), f, loc);
    }
    d_->effects.push_back(std::move(e));
    return static_cast<uint32_t>(d_->effects.size() - 1);
  }

  std::vector<uint32_t> effects(Value list, Frame& f, SourceLoc loc) {
    std::vector<uint32_t> out;
    if (is_var(list)) {  // (:operator (!!assert ?g) () ?g 0): the effects are ?g's value
      Effect e;
      e.kind = Effect::Splice;
      e.list = term(list, f);
      e.loc = loc;
      d_->effects.push_back(std::move(e));
      return {static_cast<uint32_t>(d_->effects.size() - 1)};
    }
    if (!list.is_list()) throw Error("expected a list of effects, found " + lisp::brief(list), loc);
    for (Value cell = list; cell.is_cons(); cell = cdr(cell)) out.push_back(effect(car(cell), f, where(cell, loc)));
    return out;
  }

  void check_head(Value head, SourceLoc loc, const char* what) {
    if (!head.is_cons() || !car(head).is_symbol() || car(head).is_nil()) {
      throw Error(fmt::format("expected a {} head (name args...), found {}", what, lisp::brief(head)), loc);
    }
  }

  void op(const Operator& o) {
    check_head(o.head, o.loc, "operator");
    Frame f;
    CompiledOperator c;
    c.name = car(o.head).as_symbol();
    c.loc = o.loc;
    c.head = terms(cdr(o.head), f, o.loc);
    c.pre = precondition(o.precondition, f, o.loc);
    c.pre_source = o.precondition;
    if (o.pddl_action) {
      SplitEffect split = split_pddl_effect(o.effect);
      c.deletes = effects(lisp::list_from(split.deletes), f, o.loc);
      c.adds = effects(lisp::list_from(split.adds), f, o.loc);
      c.written_order = true;
    } else {
      c.deletes = effects(o.delete_list, f, o.loc);
      c.adds = effects(o.add_list, f, o.loc);
    }
    Value cost = o.cost;
    if (cost.is_nil()) cost = Value::single(1.0f);
    if (cost.is_fixnum() || cost.is_single() || cost.is_kind(lisp::Kind::Double) || cost.is_kind(lisp::Kind::Ratio)) {
      c.cost = cost;
    } else {
      c.constant_cost = false;
      c.cost_form = form(cost, f, where(cost, o.loc));
    }
    c.nslots = f.size();
    c.slot_names = f.names();
    auto id = static_cast<uint32_t>(d_->operators.size());
    if (d_->operator_of.count(c.name) != 0) {
      d_->operators[d_->operator_of[c.name]] = std::move(c);  // a later definition replaces
      return;
    }
    d_->operators.push_back(std::move(c));
    d_->operator_of[d_->operators.back().name] = id;
  }

  void method(const Method& m) {
    check_head(m.head, m.loc, "method");
    Frame f;
    CompiledMethod c;
    c.name = car(m.head).as_symbol();
    c.loc = m.loc;
    c.head = terms(cdr(m.head), f, m.loc);
    c.arity = c.head.count;
    for (const Branch& b : m.branches) {
      CompiledBranch cb;
      cb.label = b.name;
      cb.loc = b.loc.known() ? b.loc : m.loc;
      cb.pre = precondition(b.precondition, f, cb.loc);
      cb.tasks = task_list(b.task_list, f, cb.loc);
      c.branches.push_back(std::move(cb));
    }
    c.nslots = f.size();
    c.slot_names = f.names();
    d_->methods_of[c.name].push_back(static_cast<uint32_t>(d_->methods.size()));
    d_->methods.push_back(std::move(c));
  }

  void axiom(const Axiom& a) {
    check_head(a.head, a.loc, "axiom");
    Frame f;
    CompiledAxiom c;
    c.name = car(a.head).as_symbol();
    c.loc = a.loc;
    c.head = terms(cdr(a.head), f, a.loc);
    for (const Branch& b : a.branches) {
      SourceLoc loc = b.loc.known() ? b.loc : a.loc;
      Value body = b.precondition;
      CompiledAxiom::Body cb;
      if (body.is_cons() && lisp::is_symbol_named(car(body), ":FIRST")) {
        cb.first = true;
        body = cdr(body);
      }
      // do-conjunct-from-axiom seeks (body %cut% rest...): the body is one goal element.
      cb.seq = new_seq({element(body, f, loc)});
      c.bodies.push_back(cb);
    }
    c.nslots = f.size();
    c.slot_names = f.names();
    d_->axioms_of[c.name].push_back(static_cast<uint32_t>(d_->axioms.size()));
    d_->axioms.push_back(std::move(c));
  }

  CompiledTasks problem_tasks(Value tasks, SourceLoc loc) {
    Frame f;
    CompiledTasks out;
    out.root = task_list(tasks, f, loc);
    out.nslots = f.size();
    return out;
  }

 private:
  static bool contains_var(Value v) {
    if (is_var(v)) return true;
    if (!v.is_cons()) return false;
    return contains_var(car(v)) || contains_var(cdr(v));
  }

  CompiledDomain* d_;  // null when compiling a problem's tasks
  Overlay<Term>& terms_;
  Overlay<TaskTemplate>& templates_;
  Overlay<FormInfo>& forms_;
  Evaluator& ev_;
  uint32_t imply_antecedent_ = 0;
  std::vector<Term> arg_terms_;  // task_list scratch
};

}  // namespace

CompiledDomain compile_domain(const Domain& domain, Evaluator& evaluator) {
  CompiledDomain d;
  d.seqs.push_back(GoalSeq{});
  d.true_seq = 0;
  SearchArrays arrays(d);
  Compiler c(&d, arrays, evaluator);
  for (const Operator& o : domain.operators) c.op(o);
  SymbolId inop = lisp::intern("!!INOP");
  if (d.operator_of.count(inop) == 0) {
    Operator o;
    o.head = lisp::list({Value::symbol(inop)});
    o.cost = Value::fixnum(0);
    o.loc = domain.loc;
    c.op(o);
  }
  for (const Method& m : domain.methods) c.method(m);
  for (const Axiom& a : domain.axioms) c.axiom(a);
  for (Goal& g : d.goals) g.has_axioms = g.kind == GoalKind::Atom && d.axioms_of.count(g.predicate) != 0;
  d.terms = arrays.terms.take_own();
  d.task_templates = arrays.task_templates.take_own();
  d.forms = arrays.forms.take_own();
  d.reductions_bind_task_variables = domain.reductions_bind_task_variables;
  return d;
}

CompiledTasks compile_problem_tasks(SearchArrays& arrays, Value tasks, SourceLoc loc, Evaluator& evaluator) {
  Compiler c(nullptr, arrays, evaluator);
  return c.problem_tasks(tasks, loc);
}

}  // namespace sc::shop::engine
