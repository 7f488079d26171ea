#include "tests/shop_engine/test_support.hpp"

#include <stdexcept>

#include "lisp/printer.hpp"
#include "parsers/lisp_reader.hpp"
#include "support/diagnostic.hpp"

namespace sc::shop::testing {

using lisp::car;
using lisp::cdr;

struct TinyEvaluator::Node {
  enum Kind { Const, Slot, Call } kind = Const;
  Value value;
  int slot = 0;
  std::string fn;
  std::vector<std::unique_ptr<Node>> args;
};

TinyEvaluator::TinyEvaluator() = default;
TinyEvaluator::~TinyEvaluator() = default;

namespace {
using N = TinyEvaluator::Node;

std::unique_ptr<N> build(Value form, const std::function<int(SymbolId)>& slot_of) {
  auto n = std::make_unique<N>();
  if (form.is_symbol() && !form.is_nil() && lisp::symbol_info(form).variable) {
    n->kind = N::Slot;
    n->slot = slot_of(form.as_symbol());
    return n;
  }
  if (!form.is_cons()) {
    n->value = form;
    return n;
  }
  std::string head = lisp::symbol_name(car(form));
  if (head == "QUOTE" || head == "FUNCTION") {
    Value d = car(cdr(form));
    if (d.is_symbol() && lisp::symbol_info(d).variable) {
      n->kind = N::Slot;
      n->slot = slot_of(d.as_symbol());
    } else {
      n->value = d;
    }
    return n;
  }
  n->kind = N::Call;
  n->fn = head;
  for (Value cell = cdr(form); cell.is_cons(); cell = cdr(cell)) n->args.push_back(build(car(cell), slot_of));
  return n;
}

double num(Value v) {
  if (v.is_fixnum()) return static_cast<double>(v.as_fixnum());
  if (v.is_single()) return v.as_single();
  throw Error("TinyEvaluator: not a number: " + lisp::print(v));
}

Value apply_fn(const std::string& fn, const std::vector<Value>& a) {
  auto all_fix = [&] {
    for (Value v : a) if (!v.is_fixnum()) return false;
    return true;
  };
  if (fn == "+" || fn == "-" || fn == "*") {
    if (all_fix()) {
      int64_t r = fn == "*" ? 1 : (a.empty() ? 0 : a[0].as_fixnum());
      for (size_t i = fn == "*" ? 0 : 1; i < a.size(); ++i) {
        if (fn == "+") r += a[i].as_fixnum();
        else if (fn == "-") r -= a[i].as_fixnum();
        else r *= a[i].as_fixnum();
      }
      if (fn == "-" && a.size() == 1) r = -r;
      return Value::fixnum(r);
    }
    float r = fn == "*" ? 1.0f : static_cast<float>(num(a[0]));
    for (size_t i = fn == "*" ? 0 : 1; i < a.size(); ++i) {
      if (fn == "+") r += static_cast<float>(num(a[i]));
      else if (fn == "-") r -= static_cast<float>(num(a[i]));
      else r *= static_cast<float>(num(a[i]));
    }
    return Value::single(r);
  }
  if (fn == "1+") return a[0].is_fixnum() ? Value::fixnum(a[0].as_fixnum() + 1) : Value::single(static_cast<float>(num(a[0]) + 1));
  if (fn == "<") return lisp::boolean(num(a[0]) < num(a[1]));
  if (fn == ">") return lisp::boolean(num(a[0]) > num(a[1]));
  if (fn == "<=") return lisp::boolean(num(a[0]) <= num(a[1]));
  if (fn == ">=") return lisp::boolean(num(a[0]) >= num(a[1]));
  if (fn == "=") return lisp::boolean(num(a[0]) == num(a[1]));
  if (fn == "EQL" || fn == "EQ") return lisp::boolean(lisp::eql(a[0], a[1]));
  if (fn == "EQUAL") return lisp::boolean(lisp::equal(a[0], a[1]));
  if (fn == "NOT" || fn == "NULL") return lisp::boolean(a[0].is_nil());
  if (fn == "LIST") return lisp::list_from(a);
  if (fn == "FORMAT") return lisp::Heap::global().string(a.size() > 1 && a[1].is_string() ? lisp::as_string(a[1]) : "");
  if (fn == "ERROR") throw Error("error called");
  throw Error("TinyEvaluator: unsupported function " + fn);
}
}  // namespace

uint32_t TinyEvaluator::compile(Value form, const std::function<int(SymbolId)>& slot_of, SourceLoc) {
  forms_.push_back(build(form, slot_of));
  return static_cast<uint32_t>(forms_.size() - 1);
}

Value TinyEvaluator::eval(const Node& n, const Value* slots) {
  switch (n.kind) {
    case Node::Const:
      return n.value;
    case Node::Slot:
      return slots[n.slot];
    case Node::Call: {
      if (n.fn == "AND") {
        Value v = lisp::T;
        for (const auto& a : n.args) if ((v = eval(*a, slots)).is_nil()) return v;
        return v;
      }
      if (n.fn == "OR") {
        for (const auto& a : n.args) {
          Value v = eval(*a, slots);
          if (!v.is_nil()) return v;
        }
        return lisp::NIL;
      }
      std::vector<Value> args;
      for (const auto& a : n.args) args.push_back(eval(*a, slots));
      return apply_fn(n.fn, args);
    }
  }
  return lisp::NIL;
}

Value TinyEvaluator::run(uint32_t handle, const Value* slots) { return eval(*forms_[handle], slots); }

Value TinyEvaluator::funcall(Value function, std::span<const Value> args, SourceLoc) {
  Value f = function.is_kind(lisp::Kind::Function) ? Value::symbol(lisp::as_function(function).name) : function;
  return apply_fn(lisp::symbol_name(f), std::vector<Value>(args.begin(), args.end()));
}

// ------------------------------------------------------------------------------ loading

namespace {
bool is_name(Value v) { return v.is_symbol() && !v.is_nil() && !lisp::symbol_info(v).variable; }

std::vector<Branch> branches(Value rest, bool with_tasks) {
  std::vector<Branch> out;
  int generated = 0;
  while (rest.is_cons()) {
    Branch b;
    if (is_name(car(rest))) {
      b.name = car(rest);
      rest = cdr(rest);
    } else {
      b.name = lisp::sym("BRANCH" + std::to_string(generated++));
    }
    b.precondition = car(rest);
    rest = cdr(rest);
    if (with_tasks) {
      b.task_list = car(rest);
      rest = cdr(rest);
    }
    out.push_back(b);
  }
  return out;
}
}  // namespace

Loaded load(const std::string& text) {
  Loaded out;
  for (const auto& form : parsers::read_lisp_string("test.lisp", text)) {
    Value f = form.value;
    std::string head = lisp::symbol_name(car(f));
    if (head == "DEFDOMAIN") {
      out.domain.name = car(cdr(f)).as_symbol();
      for (Value item : lisp::ListRange(car(cdr(cdr(f))))) {
        std::string kind = lisp::symbol_name(car(item));
        std::vector<Value> e = lisp::to_vector(item);
        if (kind == ":OPERATOR") {
          Operator o;
          o.head = e[1];
          o.precondition = e[2];
          o.delete_list = e[3];
          o.add_list = e[4];
          o.cost = e.size() > 5 ? e[5] : lisp::NIL;
          out.domain.operators.push_back(o);
        } else if (kind == ":METHOD") {
          Method m;
          m.head = e[1];
          m.branches = branches(cdr(cdr(item)), true);
          out.domain.methods.push_back(m);
        } else if (kind == ":-") {
          Axiom a;
          a.head = e[1];
          a.branches = branches(cdr(cdr(item)), false);
          out.domain.axioms.push_back(a);
        }
      }
    } else if (head == "DEFPROBLEM") {
      std::vector<Value> e = lisp::to_vector(f);
      Problem p;
      p.name = e[1].as_symbol();
      p.domain = e[2].as_symbol();
      p.state = lisp::to_vector(e[3]);
      p.tasks = e[4];
      out.problems.push_back(p);
    }
  }
  return out;
}

std::vector<std::string> plans(const std::string& text, PlanOptions::Which which, PlanResult* result,
                               PlanOptions options) {
  Loaded l = load(text);
  TinyEvaluator ev;
  Planner planner(l.domain, ev);
  options.which = which;
  PlanResult r = planner.plan(l.problems.at(0), options);
  std::vector<std::string> out;
  for (const FoundPlan& p : r.plans) {
    std::string s;
    for (const PlanStep& step : p.steps) {
      if (!s.empty()) s += ' ';
      s += lisp::print(step.action);
    }
    out.push_back(s);
  }
  if (result != nullptr) *result = std::move(r);
  return out;
}

std::string guarded_jobs(const std::string& note) {
  return R"(
(defdomain d (
  (:- (safe ?x) ((clear ?x)))
  (:operator (!guard ?x) () () ((:protection (safe ?x))))
  (:operator (!cover ?x ?y) ((clear ?y)) ((clear ?y)) ((on ?x ?y)))
  (:operator (!note ?n) () () ())
  (:method (place ?x) ((clear ?y)) ((!cover ?x ?y)))
  (:method (job ?x ?n) () ((!guard ?x) (place ?x) (!note )" +
         note + R"()))))
(defproblem p1 d ((clear a) (clear b)) ((job a (call + 1 2))))
(defproblem p2 d ((clear b) (clear c) (clear d)) ((job b 7) (job b 8))))";
}

std::string first_plan_and_tree(Planner& planner, const Problem& problem) {
  PlanOptions options;
  options.record_tree = true;
  PlanResult r = planner.plan(problem, options);
  if (r.plans.empty()) return "no plan";
  std::string s;
  for (const PlanStep& step : r.plans[0].steps) s += lisp::print(step.action) + " ";
  for (const PlanTreeNode& n : r.plans[0].tree.nodes) s += lisp::print(n.task) + " ";
  return s;
}

}  // namespace sc::shop::testing
