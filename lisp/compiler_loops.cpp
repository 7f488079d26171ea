// Iteration: DOLIST, DOTIMES, DO, DO* and LOOP (the simple form, and the FOR-IN / FOR-FROM
// / REPEAT / WHILE / UNTIL / DO / COLLECT / SUM / COUNT / APPEND clauses). Each establishes
// the block NIL for RETURN.
#include "lisp/forms.hpp"
#include "lisp/nodes.hpp"
#include "lisp/numbers.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

namespace {

void store(Value* frame, const VarInfo* v, Value x) { frame[v->slot] = v->boxed ? Heap::global().cons(x, NIL) : x; }
Value load(const Value* frame, const VarInfo* v) { return v->boxed ? as_cons(frame[v->slot]).car : frame[v->slot]; }
void assign(Value* frame, const VarInfo* v, Value x) {
  if (v->boxed) as_cons_mut(frame[v->slot]).car = x;
  else frame[v->slot] = x;
}

struct DolistNode final : Node {
  DolistNode(const VarInfo* v, NodePtr l, NodePtr r, NodePtr b, SourceLoc lc)
      : Node(lc), var(v), list_form(std::move(l)), result(std::move(r)), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value l = list_form->eval(st, cx);
    if (!l.is_list()) type_error(l, "LIST", loc);
    for (; l.is_cons(); l = as_cons(l).cdr) {
      st.tick();
      store(cx.frame, var, as_cons(l).car);  // a fresh binding per iteration, as in SBCL's DOLIST
      body->eval(st, cx);
    }
    store(cx.frame, var, NIL);
    return result->eval(st, cx);
  }
  const VarInfo* var;
  NodePtr list_form, result, body;
};

struct DotimesNode final : Node {
  DotimesNode(const VarInfo* v, NodePtr c, NodePtr r, NodePtr b, SourceLoc lc)
      : Node(lc), var(v), count(std::move(c)), result(std::move(r)), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value n = count->eval(st, cx);
    if (!n.is_fixnum()) type_error(n, "INTEGER", loc);
    // One binding stepped in place, as SBCL's DOTIMES (a DO loop) does.
    store(cx.frame, var, Value::fixnum(0));
    for (int64_t i = 0; i < n.as_fixnum(); ++i) {
      st.tick();
      assign(cx.frame, var, Value::fixnum(i));
      body->eval(st, cx);
    }
    assign(cx.frame, var, n);
    return result->eval(st, cx);
  }
  const VarInfo* var;
  NodePtr count, result, body;
};

struct DoNode final : Node {
  struct Var {
    const VarInfo* var;
    NodePtr init;
    NodePtr step;  // may be null
  };
  DoNode(std::vector<Var> v, bool seq, NodePtr e, NodePtr r, NodePtr b, SourceLoc l)
      : Node(l), vars(std::move(v)), sequential(seq), end_test(std::move(e)), result(std::move(r)), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    StackMark mark(st);
    Value* tmp = st.push(vars.size(), loc);
    if (sequential) {
      for (const auto& v : vars) store(cx.frame, v.var, v.init->eval(st, cx));
    } else {
      for (size_t i = 0; i < vars.size(); ++i) tmp[i] = vars[i].init->eval(st, cx);
      for (size_t i = 0; i < vars.size(); ++i) store(cx.frame, vars[i].var, tmp[i]);
    }
    while (!truthy(end_test->eval(st, cx))) {
      st.tick();
      body->eval(st, cx);
      if (sequential) {
        for (const auto& v : vars)
          if (v.step) assign(cx.frame, v.var, v.step->eval(st, cx));
      } else {
        for (size_t i = 0; i < vars.size(); ++i) tmp[i] = vars[i].step ? vars[i].step->eval(st, cx) : load(cx.frame, vars[i].var);
        for (size_t i = 0; i < vars.size(); ++i) assign(cx.frame, vars[i].var, tmp[i]);
      }
    }
    return result->eval(st, cx);
  }
  std::vector<Var> vars;
  bool sequential;
  NodePtr end_test, result, body;
};

// (do ((v init (+ v 1))) ((>= v limit)) body...), the counting loop of numeric helpers: the
// test and the step run in place on fixnums, and through their nodes otherwise (both are
// free of effects, so evaluating the test's nodes after reading the limit is the same).
struct CountingDoNode final : Node {
  CountingDoNode(DoNode::Var v, NodePtr e, const Operand* lim, NodePtr r, NodePtr b, SourceLoc l)
      : Node(l), var(std::move(v)), end_test(std::move(e)), limit(lim), result(std::move(r)), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    store(cx.frame, var.var, var.init->eval(st, cx));
    while (true) {
      const Value v = load(cx.frame, var.var), bound = limit->eval(st, cx);
      const bool done = v.is_fixnum() && bound.is_fixnum() ? v.as_fixnum() >= bound.as_fixnum()
                                                           : truthy(end_test->eval(st, cx));
      if (done) break;
      st.tick();
      body->eval(st, cx);
      const Value now = load(cx.frame, var.var);
      assign(cx.frame, var.var,
             now.is_fixnum() && now.as_fixnum() < Value::kFixnumMax ? Value::fixnum(now.as_fixnum() + 1)
                                                                    : var.step->eval(st, cx));
    }
    return result->eval(st, cx);
  }
  DoNode::Var var;
  NodePtr end_test;
  const Operand* limit;  // inside end_test
  NodePtr result, body;
};

// (var init [result]) header of DOLIST / DOTIMES.
struct Header {
  const VarInfo* var;
  NodePtr init;
  Value result;
};
Header loop_header(Compiler& c, Value f, SourceLoc loc) {
  Value h = nth_elem(f, 1);
  if (!h.is_cons() || !car(h).is_symbol() || car(h).is_nil() || length(h) < 2 || length(h) > 3)
    syntax_error(f, "((var form [result]) body...)", loc);
  NodePtr init = c.form(nth_elem(h, 1), elem_loc(h, 1, loc));
  return {c.new_var(car(h).as_symbol()), std::move(init), nth_elem(h, 2)};
}

template <typename N>
NodePtr c_dolist_like(Compiler& c, Value f, SourceLoc loc) {
  Header h = loop_header(c, f, loc);
  size_t mark = c.visible_mark();
  c.bind_visible(h.var->name, h.var);
  const BlockTag* tag = c.push_block(S::NIL);
  NodePtr body = c.body(cdr(cdr(f)), loc);
  NodePtr result = c.form(h.result, loc);
  c.pop_block();
  c.restore_visible(mark);
  auto node = std::make_unique<N>(h.var, std::move(h.init), std::move(result), std::move(body), loc);
  return std::make_unique<BlockNode>(tag, std::move(node), loc);
}
NodePtr c_dolist(Compiler& c, Value f, SourceLoc loc) { return c_dolist_like<DolistNode>(c, f, loc); }
NodePtr c_dotimes(Compiler& c, Value f, SourceLoc loc) { return c_dolist_like<DotimesNode>(c, f, loc); }

NodePtr c_do_impl(Compiler& c, Value f, SourceLoc loc, bool sequential) {
  Value specs = nth_elem(f, 1), end = nth_elem(f, 2);
  if (length(f) < 3 || !specs.is_list() || !end.is_cons()) syntax_error(f, "((var init [step])...) (end-test result...) body...", loc);
  size_t mark = c.visible_mark();
  std::vector<DoNode::Var> vars;
  std::vector<std::pair<SymbolId, const VarInfo*>> pending;
  for (Value s : ListRange(specs)) {
    Value v = s.is_cons() ? car(s) : s;
    if (!v.is_symbol() || v.is_nil()) syntax_error(f, "variable specs (var [init [step]])", loc);
    NodePtr init = s.is_cons() ? c.form(nth_elem(s, 1), loc) : make_const(NIL, loc);
    const VarInfo* vi = c.new_var(v.as_symbol());
    if (sequential) c.bind_visible(v.as_symbol(), vi);
    else pending.emplace_back(v.as_symbol(), vi);
    vars.push_back({vi, std::move(init), nullptr});
  }
  for (auto& [id, vi] : pending) c.bind_visible(id, vi);
  size_t i = 0;
  for (Value s : ListRange(specs)) {
    if (s.is_cons() && length(s) >= 3) vars[i].step = c.form(nth_elem(s, 2), loc);
    ++i;
  }
  const BlockTag* tag = c.push_block(S::NIL);
  NodePtr test = c.form(car(end), loc);
  NodePtr result = c.body(cdr(end), loc);
  NodePtr body = c.body(cdr(cdr(cdr(f))), loc);
  c.pop_block();
  c.restore_visible(mark);
  NodePtr node;
  const Operand* limit = vars.size() == 1 && vars[0].step ? counting_loop_limit(test.get(), vars[0].step.get(), vars[0].var) : nullptr;
  if (limit != nullptr) {
    node = std::make_unique<CountingDoNode>(std::move(vars[0]), std::move(test), limit, std::move(result), std::move(body), loc);
  } else {
    node = std::make_unique<DoNode>(std::move(vars), sequential, std::move(test), std::move(result), std::move(body), loc);
  }
  return std::make_unique<BlockNode>(tag, std::move(node), loc);
}
NodePtr c_do(Compiler& c, Value f, SourceLoc loc) { return c_do_impl(c, f, loc, false); }
NodePtr c_do_star(Compiler& c, Value f, SourceLoc loc) { return c_do_impl(c, f, loc, true); }

// ------------------------------------------------------------------------ LOOP
struct LoopNode final : Node {
  struct Iter {
    enum class Kind : uint8_t { In, On, From, Repeat } kind;
    const VarInfo* var;  // null for REPEAT
    const VarInfo* cursor;
    NodePtr start, limit, step;
    bool inclusive = true;   // TO vs BELOW
    bool descending = false;  // DOWNTO / ABOVE
  };
  struct Clause {
    enum class Kind : uint8_t { Do, While, Until, Collect, Append, Sum, Count, When, Unless } kind;
    NodePtr form;
    std::vector<Clause> sub;  // WHEN / UNLESS: the conditional clauses
  };
  std::vector<Iter> iters;
  std::vector<Clause> clauses;
  const VarInfo* acc;  // the accumulation
  const VarInfo* tail;
  bool summing = false;
  NodePtr finally;

  explicit LoopNode(SourceLoc l) : Node(l) {}

  // Returns false when the loop must stop.
  bool run_clause(State& st, Ctx& cx, const Clause& c) const {
    switch (c.kind) {
      case Clause::Kind::Do: c.form->eval(st, cx); return true;
      case Clause::Kind::While: return truthy(c.form->eval(st, cx));
      case Clause::Kind::Until: return !truthy(c.form->eval(st, cx));
      case Clause::Kind::Collect:
      case Clause::Kind::Append: {
        Value v = c.form->eval(st, cx);
        Value items = c.kind == Clause::Kind::Collect ? Heap::global().cons(v, NIL) : copy_list(v);
        if (!items.is_cons()) return true;
        Value last = load(cx.frame, tail);
        if (last.is_nil()) assign(cx.frame, acc, items);
        else as_cons_mut(last).cdr = items;
        while (as_cons(items).cdr.is_cons()) items = as_cons(items).cdr;
        assign(cx.frame, tail, items);
        return true;
      }
      case Clause::Kind::Sum: assign(cx.frame, acc, num::add(load(cx.frame, acc), c.form->eval(st, cx), loc)); return true;
      case Clause::Kind::Count:
        if (truthy(c.form->eval(st, cx))) assign(cx.frame, acc, num::add(load(cx.frame, acc), Value::fixnum(1), loc));
        return true;
      case Clause::Kind::When:
      case Clause::Kind::Unless: {
        bool test = truthy(c.form->eval(st, cx));
        if (test == (c.kind == Clause::Kind::When))
          for (const auto& s : c.sub)
            if (!run_clause(st, cx, s)) return false;
        return true;
      }
    }
    return true;
  }
  static Value copy_list(Value v) {
    std::vector<Value> items = to_vector(v);
    return list_from(items);
  }

  Value eval(State& st, Ctx& cx) const override {
    store(cx.frame, acc, summing ? Value::fixnum(0) : NIL);
    store(cx.frame, tail, NIL);
    for (const auto& it : iters) {
      Value start = it.start->eval(st, cx);
      if (it.kind == Iter::Kind::From && !start.is_number()) type_error(start, "NUMBER", loc);
      store(cx.frame, it.cursor, start);
    }
    std::vector<Value> limits(iters.size()), steps(iters.size());
    for (size_t i = 0; i < iters.size(); ++i) {
      limits[i] = iters[i].limit ? iters[i].limit->eval(st, cx) : NIL;
      steps[i] = iters[i].step ? iters[i].step->eval(st, cx) : Value::fixnum(1);
    }
    for (bool first = true;; first = false) {
      st.tick();
      bool done = false;
      for (size_t i = 0; i < iters.size() && !done; ++i) {
        const Iter& it = iters[i];
        Value cur = load(cx.frame, it.cursor);
        switch (it.kind) {
          case Iter::Kind::In:
          case Iter::Kind::On:
            if (!first) cur = cdr(cur);
            assign(cx.frame, it.cursor, cur);
            if (!cur.is_cons()) done = true;
            else store(cx.frame, it.var, it.kind == Iter::Kind::In ? as_cons(cur).car : cur);
            break;
          case Iter::Kind::From: {
            if (!first) cur = it.descending ? num::sub(cur, steps[i], loc) : num::add(cur, steps[i], loc);
            assign(cx.frame, it.cursor, cur);
            if (!limits[i].is_nil()) {
              int cmp = num::compare(cur, limits[i], loc);
              if (it.descending ? (it.inclusive ? cmp < 0 : cmp <= 0) : (it.inclusive ? cmp > 0 : cmp >= 0)) done = true;
            }
            if (!done) store(cx.frame, it.var, cur);
            break;
          }
          case Iter::Kind::Repeat: {
            if (!cur.is_fixnum()) type_error(cur, "INTEGER", loc);
            if (cur.as_fixnum() <= 0) done = true;
            else assign(cx.frame, it.cursor, Value::fixnum(cur.as_fixnum() - 1));
            break;
          }
        }
      }
      if (done) break;
      bool go_on = true;
      for (const auto& c : clauses)
        if (!(go_on = run_clause(st, cx, c))) break;
      if (!go_on) break;
    }
    if (finally) finally->eval(st, cx);
    return load(cx.frame, acc);
  }
};

struct SimpleLoopNode final : Node {
  SimpleLoopNode(NodePtr b, SourceLoc l) : Node(l), body(std::move(b)) {}
  Value eval(State& st, Ctx& cx) const override {
    while (true) {
      st.tick();
      body->eval(st, cx);
    }
  }
  NodePtr body;
};

bool is_loop_keyword(Value v, const char* name) {
  return v.is_symbol() && SymbolTable::global().name(v.as_symbol()) == name;
}

NodePtr c_loop(Compiler& c, Value f, SourceLoc loc) {
  Value body = cdr(f);
  const BlockTag* tag = c.push_block(S::NIL);
  struct Pop {
    Compiler& c;
    ~Pop() { c.pop_block(); }
  } pop{c};
  bool keywords = false;
  for (Value item : ListRange(body)) keywords = keywords || item.is_symbol();
  if (!keywords) return std::make_unique<BlockNode>(tag, std::make_unique<SimpleLoopNode>(c.body(body, loc), loc), loc);

  auto node = std::make_unique<LoopNode>(loc);
  size_t mark = c.visible_mark();
  node->acc = c.new_var(intern("LOOP-RESULT"));
  node->tail = c.new_var(intern("LOOP-TAIL"));
  std::vector<Value> items = to_vector(body);
  size_t i = 0;
  auto unsupported = [&](const std::string& why) -> NodePtr { return compile_unsupported(f, ": " + why, loc); };
  auto next_form = [&]() -> Value {
    if (i >= items.size()) throw Error(fmt::format("LOOP clause is missing a form in {}", describe_form(f)), loc);
    return items[i++];
  };
  std::function<bool(std::vector<LoopNode::Clause>&)> parse_clause = [&](std::vector<LoopNode::Clause>& out) -> bool {
    using K = LoopNode::Clause::Kind;
    Value kw = items[i++];
    if (is_loop_keyword(kw, "DO") || is_loop_keyword(kw, "DOING")) {
      std::vector<Value> forms;
      while (i < items.size() && items[i].is_cons()) forms.push_back(items[i++]);
      out.push_back({K::Do, c.body(list_from(forms), loc), {}});
      return true;
    }
    struct Simple {
      const char* name;
      K kind;
    };
    for (Simple s : {Simple{"WHILE", K::While}, Simple{"UNTIL", K::Until}, Simple{"COLLECT", K::Collect},
                     Simple{"COLLECTING", K::Collect}, Simple{"APPEND", K::Append}, Simple{"APPENDING", K::Append},
                     Simple{"SUM", K::Sum}, Simple{"SUMMING", K::Sum}, Simple{"COUNT", K::Count}, Simple{"COUNTING", K::Count}}) {
      if (!is_loop_keyword(kw, s.name)) continue;
      if (s.kind == K::Sum || s.kind == K::Count) node->summing = true;
      out.push_back({s.kind, c.form(next_form(), loc), {}});
      return true;
    }
    if (is_loop_keyword(kw, "WHEN") || is_loop_keyword(kw, "IF") || is_loop_keyword(kw, "UNLESS")) {
      LoopNode::Clause cond{is_loop_keyword(kw, "UNLESS") ? K::Unless : K::When, c.form(next_form(), loc), {}};
      if (i >= items.size() || !parse_clause(cond.sub)) return false;
      while (i + 1 < items.size() && is_loop_keyword(items[i], "AND")) {
        ++i;
        if (!parse_clause(cond.sub)) return false;
      }
      out.push_back(std::move(cond));
      return true;
    }
    --i;
    return false;
  };
  while (i < items.size()) {
    Value kw = items[i];
    if (is_loop_keyword(kw, "FOR") || is_loop_keyword(kw, "AS")) {
      ++i;
      Value var = next_form();
      Value how = next_form();
      if (!var.is_symbol()) return unsupported("destructuring FOR variables are not supported");
      LoopNode::Iter it{};
      it.cursor = c.new_var(intern("LOOP-CURSOR"));
      if (is_loop_keyword(how, "IN") || is_loop_keyword(how, "ON")) {
        it.kind = is_loop_keyword(how, "IN") ? LoopNode::Iter::Kind::In : LoopNode::Iter::Kind::On;
        it.start = c.form(next_form(), loc);
      } else if (is_loop_keyword(how, "FROM") || is_loop_keyword(how, "UPFROM") || is_loop_keyword(how, "DOWNFROM")) {
        it.kind = LoopNode::Iter::Kind::From;
        it.descending = is_loop_keyword(how, "DOWNFROM");
        it.start = c.form(next_form(), loc);
        while (i < items.size()) {
          Value k = items[i];
          if (is_loop_keyword(k, "TO") || is_loop_keyword(k, "UPTO") || is_loop_keyword(k, "BELOW") ||
              is_loop_keyword(k, "DOWNTO") || is_loop_keyword(k, "ABOVE")) {
            ++i;
            it.inclusive = !(is_loop_keyword(k, "BELOW") || is_loop_keyword(k, "ABOVE"));
            it.descending = it.descending || is_loop_keyword(k, "DOWNTO") || is_loop_keyword(k, "ABOVE");
            it.limit = c.form(next_form(), loc);
          } else if (is_loop_keyword(k, "BY")) {
            ++i;
            it.step = c.form(next_form(), loc);
          } else {
            break;
          }
        }
      } else {
        return unsupported("this FOR clause is not supported");
      }
      it.var = c.new_var(var.as_symbol());
      c.bind_visible(var.as_symbol(), it.var);
      node->iters.push_back(std::move(it));
      continue;
    }
    if (is_loop_keyword(kw, "REPEAT")) {
      ++i;
      LoopNode::Iter it{};
      it.kind = LoopNode::Iter::Kind::Repeat;
      it.cursor = c.new_var(intern("LOOP-CURSOR"));
      it.start = c.form(next_form(), loc);
      node->iters.push_back(std::move(it));
      continue;
    }
    if (is_loop_keyword(kw, "FINALLY")) {
      ++i;
      node->finally = c.form(next_form(), loc);
      continue;
    }
    if (!parse_clause(node->clauses)) {
      c.restore_visible(mark);
      return unsupported(fmt::format("the LOOP keyword {} is not supported", print(kw)));
    }
  }
  c.restore_visible(mark);
  return std::make_unique<BlockNode>(tag, std::move(node), loc);
}

}  // namespace

void register_loop_forms(SpecialTable& t) {
  t[well_known("DOLIST")] = c_dolist;
  t[well_known("DOTIMES")] = c_dotimes;
  t[well_known("DO")] = c_do;
  t[well_known("DO*")] = c_do_star;
  t[well_known("LOOP")] = c_loop;
}

}  // namespace sc::lisp
