// Special forms and standard macros of the subset: quoting, conditionals, bindings,
// blocks, iteration, definitions and the file-level forms SHOP files contain.
#include "lisp/forms.hpp"

#include "lisp/nodes.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

namespace {

SymbolId sid(const char* name) { return well_known(name); }

// ------------------------------------------------------------------------ nodes
struct IfNode final : Node {
  IfNode(NodePtr c, NodePtr t, NodePtr e, SourceLoc l) : Node(l), test(std::move(c)), then(std::move(t)), otherwise(std::move(e)) {}
  Value eval(State& st, Ctx& cx) const override {
    return truthy(test->eval(st, cx)) ? then->eval(st, cx) : otherwise->eval(st, cx);
  }
  NodePtr test, then, otherwise;
};

struct AndOrNode final : Node {
  AndOrNode(bool a, std::vector<NodePtr> f, SourceLoc l) : Node(l), is_and(a), forms(std::move(f)) {}
  Value eval(State& st, Ctx& cx) const override {
    Value v = boolean(is_and);
    for (const auto& f : forms) {
      v = f->eval(st, cx);
      if (truthy(v) != is_and) return v;
    }
    return v;
  }
  bool is_and;
  std::vector<NodePtr> forms;
};

struct CondNode final : Node {
  struct Clause {
    NodePtr test;
    NodePtr body;  // null: the clause returns the test value
  };
  CondNode(std::vector<Clause> c, SourceLoc l) : Node(l), clauses(std::move(c)) {}
  Value eval(State& st, Ctx& cx) const override {
    for (const auto& c : clauses) {
      Value v = c.test->eval(st, cx);
      if (truthy(v)) return c.body ? c.body->eval(st, cx) : v;
    }
    return NIL;
  }
  std::vector<Clause> clauses;
};

struct CaseNode final : Node {
  struct Clause {
    std::vector<Value> keys;
    bool otherwise;
    NodePtr body;
  };
  CaseNode(NodePtr k, std::vector<Clause> c, bool e, Value f, SourceLoc l)
      : Node(l), key(std::move(k)), clauses(std::move(c)), exhaustive(e), form(f) {}
  Value eval(State& st, Ctx& cx) const override {
    Value k = key->eval(st, cx);
    for (const auto& c : clauses) {
      bool hit = c.otherwise;
      for (Value v : c.keys) hit = hit || eql(v, k);
      if (hit) return c.body->eval(st, cx);
    }
    if (exhaustive) throw Error(fmt::format("{} fell through ECASE expression", print(k)), loc);
    return NIL;
  }
  NodePtr key;
  std::vector<Clause> clauses;
  bool exhaustive;
  Value form;
};

struct Prog1Node final : Node {
  Prog1Node(std::vector<NodePtr> f, size_t w, SourceLoc l) : Node(l), forms(std::move(f)), which(w) {}
  Value eval(State& st, Ctx& cx) const override {
    Value result = NIL;
    for (size_t i = 0; i < forms.size(); ++i) {
      Value v = forms[i]->eval(st, cx);
      if (i == which) result = v;
    }
    return result;
  }
  std::vector<NodePtr> forms;
  size_t which;
};

struct ReturnNode final : Node {
  ReturnNode(const BlockTag* t, NodePtr v, SourceLoc l) : Node(l), tag(t), value(std::move(v)) {}
  Value eval(State& st, Ctx& cx) const override { throw ReturnFrom{tag, value->eval(st, cx)}; }
  const BlockTag* tag;
  NodePtr value;
};

struct UnsupportedNode final : Node {
  UnsupportedNode(Value f, std::string w, SourceLoc l) : Node(l), form(f), why(std::move(w)) {}
  Value eval(State&, Ctx&) const override {
    throw Error(fmt::format("unsupported Lisp form {}{}", describe_form(form), why), loc);
  }
  Value form;
  std::string why;
};

// DEFUN / DEFMACRO at run time: installs the closure made by `maker` in the function cell.
struct DefunNode final : Node {
  DefunNode(SymbolId n, NodePtr m, bool macro, SourceLoc l) : Node(l), name(n), maker(std::move(m)), is_macro(macro) {}
  Value eval(State& st, Ctx& cx) const override {
    Value f = maker->eval(st, cx);
    State::FunctionCell& c = st.cell(name);
    if (c.standard)
      throw Error(fmt::format("cannot redefine the Common Lisp function {}", SymbolTable::global().name(name)), loc);
    c = {};
    c.kind = is_macro ? State::FunctionCell::Kind::Macro : State::FunctionCell::Kind::Lambda;
    c.lambda = static_cast<const Lambda*>(as_function(f).code);
    c.closure = &as_function(f);
    return Value::symbol(name);
  }
  SymbolId name;
  NodePtr maker;
  bool is_macro;
};

struct DefvarNode final : Node {
  DefvarNode(SymbolId n, NodePtr v, bool always, SourceLoc l) : Node(l), name(n), value(std::move(v)), always_set(always) {}
  Value eval(State& st, Ctx& cx) const override {
    // The cell is looked up again after the init form ran: the form may set globals of new
    // names, which grows the table of global values and moves this cell.
    if (value && (always_set || st.global_cell(name) == kUnbound)) {
      const Value v = value->eval(st, cx);
      st.global_cell(name) = v;
    }
    return Value::symbol(name);
  }
  SymbolId name;
  NodePtr value;
  bool always_set;
};

// ------------------------------------------------------------------------ compilers
NodePtr c_quote(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) != 2) syntax_error(f, "(QUOTE datum)", loc);
  return c.quoted(nth_elem(f, 1), loc);
}

NodePtr c_lambda(Compiler& c, Value f, SourceLoc loc) {
  return c.lambda(intern("LAMBDA"), nth_elem(f, 1), cdr(cdr(f)), loc, false);
}

NodePtr c_if(Compiler& c, Value f, SourceLoc loc) {
  size_t n = length(f);
  if (n < 3 || n > 4) syntax_error(f, "(IF test then [else])", loc);
  return std::make_unique<IfNode>(c.form(nth_elem(f, 1), elem_loc(f, 1, loc)), c.form(nth_elem(f, 2), elem_loc(f, 2, loc)),
                                  n == 4 ? c.form(nth_elem(f, 3), elem_loc(f, 3, loc)) : make_const(NIL, loc), loc);
}

NodePtr c_when_unless(Compiler& c, Value f, SourceLoc loc, bool when) {
  if (length(f) < 2) syntax_error(f, "a test form", loc);
  NodePtr test = c.form(nth_elem(f, 1), elem_loc(f, 1, loc));
  NodePtr body = c.body(cdr(cdr(f)), loc);
  if (when) return std::make_unique<IfNode>(std::move(test), std::move(body), make_const(NIL, loc), loc);
  return std::make_unique<IfNode>(std::move(test), make_const(NIL, loc), std::move(body), loc);
}
NodePtr c_when(Compiler& c, Value f, SourceLoc loc) { return c_when_unless(c, f, loc, true); }
NodePtr c_unless(Compiler& c, Value f, SourceLoc loc) { return c_when_unless(c, f, loc, false); }

NodePtr c_and(Compiler& c, Value f, SourceLoc loc) { return std::make_unique<AndOrNode>(true, c.forms(cdr(f), loc), loc); }
NodePtr c_or(Compiler& c, Value f, SourceLoc loc) { return std::make_unique<AndOrNode>(false, c.forms(cdr(f), loc), loc); }

NodePtr c_cond(Compiler& c, Value f, SourceLoc loc) {
  std::vector<CondNode::Clause> clauses;
  size_t i = 1;
  for (Value clause : ListRange(cdr(f))) {
    SourceLoc cl = elem_loc(f, i++, loc);
    if (!clause.is_cons()) syntax_error(f, "clauses (test form...)", cl);
    NodePtr test = c.form(as_cons(clause).car, cl);
    NodePtr body = as_cons(clause).cdr.is_nil() ? nullptr : c.body(as_cons(clause).cdr, cl);
    clauses.push_back({std::move(test), std::move(body)});
  }
  return std::make_unique<CondNode>(std::move(clauses), loc);
}

NodePtr c_case_impl(Compiler& c, Value f, SourceLoc loc, bool exhaustive) {
  if (length(f) < 2) syntax_error(f, "(CASE key clauses...)", loc);
  std::vector<CaseNode::Clause> clauses;
  size_t i = 2;
  for (Value clause : ListRange(cdr(cdr(f)))) {
    SourceLoc cl = elem_loc(f, i++, loc);
    if (!clause.is_cons()) syntax_error(f, "clauses (keys form...)", cl);
    Value keys = as_cons(clause).car;
    CaseNode::Clause out{{}, false, c.body(as_cons(clause).cdr, cl)};
    if (keys == T || keys == sym("OTHERWISE")) out.otherwise = true;
    else if (keys.is_cons()) out.keys = to_vector(keys);
    else if (!keys.is_nil()) out.keys.push_back(keys);
    clauses.push_back(std::move(out));
  }
  return std::make_unique<CaseNode>(c.form(nth_elem(f, 1), elem_loc(f, 1, loc)), std::move(clauses), exhaustive, f, loc);
}
NodePtr c_case(Compiler& c, Value f, SourceLoc loc) { return c_case_impl(c, f, loc, false); }
NodePtr c_ecase(Compiler& c, Value f, SourceLoc loc) { return c_case_impl(c, f, loc, true); }

NodePtr c_progn(Compiler& c, Value f, SourceLoc loc) { return c.body(cdr(f), loc); }
NodePtr c_prog1(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 2) syntax_error(f, "at least one form", loc);
  return std::make_unique<Prog1Node>(c.forms(cdr(f), loc), 0, loc);
}
NodePtr c_prog2(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 3) syntax_error(f, "at least two forms", loc);
  return std::make_unique<Prog1Node>(c.forms(cdr(f), loc), 1, loc);
}
NodePtr c_the(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) != 3) syntax_error(f, "(THE type form)", loc);
  return c.form(nth_elem(f, 2), elem_loc(f, 2, loc));
}

NodePtr c_setq(Compiler& c, Value f, SourceLoc loc) {
  std::vector<NodePtr> steps;
  Value rest = cdr(f);
  size_t i = 1;
  if (length(rest) % 2 != 0) syntax_error(f, "an even number of arguments", loc);
  while (rest.is_cons()) {
    Value var = as_cons(rest).car;
    SourceLoc vl = elem_loc(f, i, loc);
    if (!var.is_symbol() || var.is_nil() || var == T) syntax_error(f, "variables to assign", vl);
    steps.push_back(c.set_node(c.resolve(var.as_symbol()), c.form(nth_elem(rest, 1), elem_loc(f, i + 1, loc)), vl));
    rest = cdr(cdr(rest));
    i += 2;
  }
  if (steps.size() == 1) return std::move(steps.front());
  return std::make_unique<PrognNode>(std::move(steps), loc);
}

NodePtr c_block(Compiler& c, Value f, SourceLoc loc) {
  Value name = nth_elem(f, 1);
  if (!name.is_symbol()) syntax_error(f, "(BLOCK name form...)", loc);
  const BlockTag* tag = c.push_block(name.as_symbol());
  NodePtr body = c.body(cdr(cdr(f)), loc);
  c.pop_block();
  return std::make_unique<BlockNode>(tag, std::move(body), loc);
}

NodePtr return_to(Compiler& c, Value f, SymbolId name, Value value_form, SourceLoc loc) {
  const BlockTag* tag = c.find_block(name);
  if (!tag) throw Error(fmt::format("return for unknown block {} in {}", SymbolTable::global().name(name), describe_form(f)), loc);
  return std::make_unique<ReturnNode>(tag, c.form(value_form, loc), loc);
}
NodePtr c_return_from(Compiler& c, Value f, SourceLoc loc) {
  Value name = nth_elem(f, 1);
  if (!name.is_symbol() || length(f) > 3) syntax_error(f, "(RETURN-FROM name [value])", loc);
  return return_to(c, f, name.as_symbol(), nth_elem(f, 2), loc);
}
NodePtr c_return(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) > 2) syntax_error(f, "(RETURN [value])", loc);
  return return_to(c, f, S::NIL, nth_elem(f, 1), loc);
}

NodePtr c_defun_impl(Compiler& c, Value f, SourceLoc loc, bool macro) {
  Value name = nth_elem(f, 1);
  if (!name.is_symbol() || name.is_nil() || !nth_elem(f, 2).is_list())
    syntax_error(f, macro ? "(DEFMACRO name lambda-list body...)" : "(DEFUN name lambda-list body...)", loc);
  SymbolId id = name.as_symbol();
  if (const auto* cell = c.state().find_cell(id); cell && cell->standard)
    throw Error(fmt::format("cannot redefine the Common Lisp function {}", SymbolTable::global().name(id)), loc);
  NodePtr maker = c.lambda(id, nth_elem(f, 2), cdr(cdr(cdr(f))), loc, true);
  return std::make_unique<DefunNode>(id, std::move(maker), macro, loc);
}
NodePtr c_defun(Compiler& c, Value f, SourceLoc loc) { return c_defun_impl(c, f, loc, false); }
NodePtr c_defmacro(Compiler& c, Value f, SourceLoc loc) { return c_defun_impl(c, f, loc, true); }

NodePtr c_defvar_impl(Compiler& c, Value f, SourceLoc loc, int kind) {  // 0 defvar, 1 defparameter, 2 defconstant
  Value name = nth_elem(f, 1);
  size_t n = length(f);
  if (!name.is_symbol() || n < (kind == 0 ? 2u : 3u) || n > 4) syntax_error(f, "(DEFVAR name [value [doc]])", loc);
  SymbolId id = name.as_symbol();
  c.state().declare(id, State::kSpecial);
  NodePtr value = n >= 3 ? c.form(nth_elem(f, 2), elem_loc(f, 2, loc)) : nullptr;
  if (kind == 2) {
    // The constant's value is needed when later forms are compiled, so set it now.
    c.state().global_cell(id) = c.state().eval_form(nth_elem(f, 2), elem_loc(f, 2, loc));
    c.state().declare(id, State::kConstant);
    return make_const(name, loc);
  }
  return std::make_unique<DefvarNode>(id, std::move(value), kind == 1, loc);
}
NodePtr c_defvar(Compiler& c, Value f, SourceLoc loc) { return c_defvar_impl(c, f, loc, 0); }
NodePtr c_defparameter(Compiler& c, Value f, SourceLoc loc) { return c_defvar_impl(c, f, loc, 1); }
NodePtr c_defconstant(Compiler& c, Value f, SourceLoc loc) { return c_defvar_impl(c, f, loc, 2); }

NodePtr c_eval_when(Compiler& c, Value f, SourceLoc loc) {
  Value situations = nth_elem(f, 1);
  if (!situations.is_list()) syntax_error(f, "(EVAL-WHEN (situation...) form...)", loc);
  bool run = false;
  for (Value s : ListRange(situations))
    run = run || s == sym(":EXECUTE") || s == sym(":LOAD-TOPLEVEL") || s == sym("EXECUTE") || s == sym("LOAD");
  return run ? c.body(cdr(cdr(f)), loc) : make_const(NIL, loc);
}

// Accepted and ignored: one namespace, no classes, no declarations.
NodePtr c_ignored(Compiler&, Value, SourceLoc loc) { return make_const(NIL, loc); }
NodePtr c_defclass(Compiler&, Value f, SourceLoc loc) { return make_const(nth_elem(f, 1), loc); }

NodePtr c_declare(Compiler&, Value f, SourceLoc loc) {
  return std::make_unique<UnsupportedNode>(f, ": DECLARE is only allowed at the start of a body", loc);
}

// (call fn args...) is SHOP's macro for (funcall #'fn args...).
NodePtr c_call(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) < 2) syntax_error(f, "(CALL function args...)", loc);
  Value fn = nth_elem(f, 1);
  if (fn.is_symbol()) {
    if (Compiler::specials().count(fn.as_symbol()))
      throw Error(fmt::format("{} names a special operator, not a function, in {}", print(fn), describe_form(f)), loc);
    return c.form(Heap::global().cons(fn, cdr(cdr(f)), loc), loc);
  }
  std::vector<NodePtr> args = c.forms(cdr(cdr(f)), loc);
  NodePtr callee = c.form(list({Value::symbol(S::FUNCTION), fn}), loc);
  return std::make_unique<CallValue>(std::move(callee), std::move(args), loc);
}

NodePtr c_unsupported(Compiler&, Value f, SourceLoc loc) { return std::make_unique<UnsupportedNode>(f, "", loc); }

}  // namespace

NodePtr compile_unsupported(Value form, const std::string& why, SourceLoc loc) {
  return std::make_unique<UnsupportedNode>(form, why, loc);
}

const std::unordered_map<SymbolId, Compiler::SpecialCompiler>& Compiler::specials() {
  static const auto table = [] {
    std::unordered_map<SymbolId, SpecialCompiler> t;
    t[S::QUOTE] = c_quote;
    t[S::FUNCTION] = compile_function_form;
    t[S::QUASIQUOTE] = compile_quasiquote;
    t[sid("LAMBDA")] = c_lambda;
    t[sid("IF")] = c_if;
    t[sid("WHEN")] = c_when;
    t[sid("UNLESS")] = c_unless;
    t[sid("AND")] = c_and;
    t[sid("OR")] = c_or;
    t[sid("COND")] = c_cond;
    t[sid("CASE")] = c_case;
    t[sid("ECASE")] = c_ecase;
    t[sid("PROGN")] = c_progn;
    t[sid("LOCALLY")] = c_progn;
    t[sid("PROG1")] = c_prog1;
    t[sid("PROG2")] = c_prog2;
    t[sid("THE")] = c_the;
    t[sid("SETQ")] = c_setq;
    t[sid("BLOCK")] = c_block;
    t[sid("RETURN-FROM")] = c_return_from;
    t[sid("RETURN")] = c_return;
    t[sid("DEFUN")] = c_defun;
    t[sid("DEFMACRO")] = c_defmacro;
    t[sid("DEFVAR")] = c_defvar;
    t[sid("DEFPARAMETER")] = c_defparameter;
    t[sid("DEFCONSTANT")] = c_defconstant;
    t[sid("EVAL-WHEN")] = c_eval_when;
    t[sid("IN-PACKAGE")] = c_ignored;
    t[sid("DEFPACKAGE")] = c_ignored;
    t[sid("DECLAIM")] = c_ignored;
    t[sid("PROCLAIM")] = c_ignored;
    t[sid("DEFCLASS")] = c_defclass;
    t[sid("DECLARE")] = c_declare;
    t[sid("CALL")] = c_call;
    register_binding_forms(t);
    register_place_forms(t);
    register_loop_forms(t);
    for (const char* name : {"TAGBODY", "GO", "CATCH", "THROW", "HANDLER-CASE", "HANDLER-BIND", "IGNORE-ERRORS",
                             "RESTART-CASE", "MULTIPLE-VALUE-CALL", "MULTIPLE-VALUE-PROG1", "PROGV", "LOAD-TIME-VALUE",
                             "SYMBOL-MACROLET", "MACROLET", "DEFSTRUCT", "DEFGENERIC", "DEFMETHOD", "WITH-OPEN-FILE",
                             "WITH-OUTPUT-TO-STRING", "WITH-SLOTS", "WITH-ACCESSORS", "PSETQ", "PSETF", "ROTATEF",
                             "SHIFTF", "TYPECASE", "ETYPECASE", "CTYPECASE", "CCASE", "DO-SYMBOLS", "PROG", "PROG*",
                             "DEFSETF", "DEFINE-MODIFY-MACRO", "DEFTYPE", "CHECK-TYPE",
                             "NTH-VALUE", "MULTIPLE-VALUE-LIST", "MULTIPLE-VALUE-SETQ"})
      t[sid(name)] = c_unsupported;
    return t;
  }();
  return table;
}

}  // namespace sc::lisp
