#include "translators/lisp_tests.hpp"

#include <set>
#include <string_view>

#include "lisp/interpreter.hpp"
#include "support/diagnostic.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

using lisp::ListRange;
using lisp::Value;

namespace {

// Built-ins whose value depends on their arguments only and which change nothing. Anything
// else (user functions, which may read globals the planning changes; output; random) keeps
// the test untranslated.
const std::set<std::string, std::less<>>& pure_functions() {
  static const std::set<std::string, std::less<>> names = {
      "+",      "-",       "*",       "/",       "1+",     "1-",     "ABS",     "MIN",    "MAX",
      "MOD",    "REM",     "FLOOR",   "CEILING", "ROUND",  "TRUNCATE", "=",    "/=",     "<",
      ">",      "<=",      ">=",      "EQ",      "EQL",    "EQUAL",  "EQUALP",  "NOT",    "NULL",
      "AND",    "OR",      "IF",      "WHEN",    "UNLESS", "SYMBOLP", "NUMBERP", "INTEGERP",
      "FLOATP", "REALP",   "RATIONALP", "STRINGP", "KEYWORDP", "CONSP", "LISTP", "ATOM", "ZEROP",
      "PLUSP",  "MINUSP",  "EVENP",   "ODDP",    "MEMBER", "CAR",    "CDR",     "FIRST",  "SECOND",
      "LENGTH", "LIST",    "STRING=", "STRING<", "STRING>"};
  return names;
}

// An evaluated position: a self-evaluating datum, a SHOP variable (substituted before the
// evaluation), a quoted datum, #'f of a pure function, or a call of one.
bool pure_form(Value form) {
  if (!form.is_cons()) {
    if (!form.is_symbol()) return true;  // numbers, strings, characters
    if (form.is_nil() || is_variable(form)) return true;
    std::string_view name = lisp::symbol_name(form);
    return name == "T" || name.starts_with(':');
  }
  std::string head = head_name(form);
  if (head == "QUOTE") return true;
  if (head == "FUNCTION") {
    Value f = lisp::car(lisp::cdr(form));
    return f.is_symbol() && pure_functions().count(lisp::symbol_name(f)) != 0;
  }
  if (head.empty() || pure_functions().count(head) == 0) return false;
  for (Value x : ListRange(lisp::cdr(form)))
    if (!pure_form(x)) return false;
  return true;
}

// The form SHOP evaluates for the goal: (eval f) evaluates f, (call fn args...) (fn args...).
Value evaluated_form(Value goal) {
  Value rest = lisp::cdr(goal);
  return head_is(goal, "EVAL") ? lisp::car(rest) : rest;
}

}  // namespace

LispTests::LispTests(const shop::Domain& domain, const shop::Problem& problem) {
  for (const shop::Operator& op : domain.operators)
    for (Value f : {op.head, op.precondition, op.delete_list, op.add_list}) collect_constants(f);
  for (const shop::Method& m : domain.methods) {
    collect_constants(m.head);
    for (const shop::Branch& br : m.branches) {
      collect_constants(br.precondition);
      collect_constants(br.task_list);
    }
  }
  for (const shop::Axiom& ax : domain.axioms)
    for (const shop::Branch& br : ax.branches) collect_constants(br.precondition);
  for (Value atom : problem.state) collect_constants(atom);
  collect_constants(problem.tasks);
}

LispTests::~LispTests() = default;

void LispTests::collect_constants(Value form) {
  if (form.is_cons()) {
    for (Value x : ListRange(form)) collect_constants(x);
    return;
  }
  if (form.is_nil() || is_variable(form)) return;
  auto [it, added] = constants_.emplace(term_text(form), form);
  if (!added && !it->second.is_nil() && !lisp::eql(it->second, form)) it->second = lisp::NIL;
}

bool LispTests::is_pure(Value goal) {
  if (head_is(goal, "EVAL")) return lisp::length(goal) == 2 && pure_form(evaluated_form(goal));
  if (!head_is(goal, "CALL") || lisp::length(goal) < 2) return false;
  Value fn = lisp::car(lisp::cdr(goal));
  return fn.is_symbol() && pure_functions().count(lisp::symbol_name(fn)) != 0 && pure_form(evaluated_form(goal));
}

std::optional<LispTests::Equality> LispTests::equality(Value goal) {
  if (!head_is(goal, "EVAL") || lisp::length(goal) != 2) return std::nullopt;
  Value form = evaluated_form(goal);
  bool differ = false;
  if (head_is(form, "NOT") && lisp::length(form) == 2) {
    form = lisp::car(lisp::cdr(form));
    differ = true;
  }
  if (!(head_is(form, "EQ") || head_is(form, "EQL") || head_is(form, "EQUAL")) || lisp::length(form) != 3)
    return std::nullopt;
  // A quoted symbol or variable, or a number: its value is the term itself.
  auto term = [](Value x) -> std::optional<Value> {
    if (x.is_number()) return x;
    if (!head_is(x, "QUOTE") || lisp::length(x) != 2) return std::nullopt;
    Value q = lisp::car(lisp::cdr(x));
    if (q.is_cons() || !(q.is_symbol() || q.is_number())) return std::nullopt;
    return q;
  };
  auto left = term(lisp::car(lisp::cdr(form)));
  auto right = term(lisp::car(lisp::cdr(lisp::cdr(form))));
  if (!left || !right) return std::nullopt;
  return Equality{*left, *right, differ};
}

std::optional<bool> LispTests::holds(Value goal, const std::map<std::string, std::string>& values) {
  bool unknown = false;
  Value form = map_variables(evaluated_form(goal), [&](Value v) {
    auto value = values.find(term_text(v));
    if (value == values.end()) return v;
    auto constant = constants_.find(value->second);
    if (constant != constants_.end()) {
      if (constant->second.is_nil()) unknown = true;
      return constant->second;
    }
    // Not written in the files: one of the translation's new objects, a symbol.
    return lisp::sym(value->second);
  });
  if (unknown) return std::nullopt;
  if (!interpreter_) interpreter_ = std::make_unique<lisp::Interpreter>();
  try {
    return !interpreter_->eval(form, lisp::loc_of(goal)).is_nil();
  } catch (const Error&) {
    return std::nullopt;
  }
}

}  // namespace sc::translators
