// Backquote: `(a ,b ,@c . ,d) builds fresh list structure around the unquoted values.
#include "lisp/forms.hpp"
#include "lisp/nodes.hpp"

namespace sc::lisp {

namespace {

bool is_unquote(Value v, SymbolId which) {
  return v.is_cons() && as_cons(v).car == Value::symbol(which) && as_cons(v).cdr.is_cons() &&
         as_cons(as_cons(v).cdr).cdr.is_nil();
}

bool has_unquote(Value v) {
  if (!v.is_cons()) return false;
  if (as_cons(v).car == Value::symbol(S::UNQUOTE) || as_cons(v).car == Value::symbol(S::UNQUOTE_SPLICING)) return true;
  return has_unquote(as_cons(v).car) || has_unquote(as_cons(v).cdr);
}

struct ListBuildNode final : Node {
  struct Part {
    NodePtr node;
    bool splice;
  };
  ListBuildNode(std::vector<Part> p, NodePtr t, SourceLoc l) : Node(l), parts(std::move(p)), tail(std::move(t)) {}
  Value eval(State& st, Ctx& cx) const override {
    StackMark mark(st);
    Value* values = st.push(parts.size(), loc);
    for (size_t i = 0; i < parts.size(); ++i) values[i] = parts[i].node->eval(st, cx);
    Value result = tail ? tail->eval(st, cx) : NIL;
    for (size_t i = parts.size(); i-- > 0;) {
      if (!parts[i].splice) {
        result = Heap::global().cons(values[i], result);
        continue;
      }
      std::vector<Value> items;
      Value v = values[i];
      for (; v.is_cons(); v = as_cons(v).cdr) items.push_back(as_cons(v).car);
      if (!v.is_nil()) type_error(values[i], "LIST", loc);
      result = list_from(items, result);
    }
    return result;
  }
  std::vector<Part> parts;
  NodePtr tail;
};

NodePtr expand(Compiler& c, Value x, SourceLoc loc) {
  if (is_unquote(x, S::UNQUOTE)) return c.form(nth_elem(x, 1), loc);
  if (!has_unquote(x)) return make_const(x, loc);
  if (is_unquote(x, S::UNQUOTE_SPLICING) || (x.is_cons() && as_cons(x).car == Value::symbol(S::QUASIQUOTE)))
    return compile_unsupported(x, ": nested backquote or ,@ outside a list", loc);
  std::vector<ListBuildNode::Part> parts;
  Value cur = x;
  size_t i = 0;
  while (cur.is_cons() && !is_unquote(cur, S::UNQUOTE)) {
    Value item = as_cons(cur).car;
    SourceLoc il = elem_loc(x, i++, loc);
    if (is_unquote(item, S::UNQUOTE_SPLICING)) parts.push_back({c.form(nth_elem(item, 1), il), true});
    else parts.push_back({expand(c, item, il), false});
    cur = as_cons(cur).cdr;
  }
  NodePtr tail = cur.is_nil() ? nullptr : expand(c, cur, loc);  // `(a . ,b) reads as (a unquote b)
  return std::make_unique<ListBuildNode>(std::move(parts), std::move(tail), loc);
}

}  // namespace

NodePtr compile_quasiquote(Compiler& c, Value form, SourceLoc loc) {
  if (length(form) != 2) syntax_error(form, "(QUASIQUOTE datum)", loc);
  return expand(c, nth_elem(form, 1), elem_loc(form, 1, loc));
}

}  // namespace sc::lisp
