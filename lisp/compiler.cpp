#include "lisp/compiler.hpp"

#include "lisp/forms.hpp"
#include "lisp/nodes.hpp"
#include "lisp/printer.hpp"

namespace sc::lisp {

// ------------------------------------------------------------------------- helpers
void syntax_error(Value form, const std::string& expected, SourceLoc loc) {
  throw Error(fmt::format("malformed {}: expected {}", describe_form(form), expected), loc);
}

NodePtr make_const(Value v, SourceLoc loc) { return std::make_unique<ConstNode>(v, loc); }

Value nth_elem(Value list, size_t i) {
  for (; i > 0 && list.is_cons(); --i) list = as_cons(list).cdr;
  return car(list);
}

SourceLoc elem_loc(Value list, size_t i, SourceLoc loc) {
  for (; i > 0 && list.is_cons(); --i) list = as_cons(list).cdr;
  SourceLoc l = loc_of(list);
  return l.known() ? l : loc;
}

// ------------------------------------------------------------------------- scopes
Compiler::Compiler(State& st, const SlotResolver* resolver, Code& top)
    : st_(st), resolver_(resolver), top_(top), scope_(&top_scope_) {
  top_scope_.vars = &top.vars;
  top_scope_.frame_size = &top.frame_size;
}

const VarInfo* Compiler::new_var(SymbolId name) {
  VarInfo& v = scope_->vars->emplace_back();
  v.owner = scope_->vars;
  v.name = name;
  v.slot = (*scope_->frame_size)++;
  return &v;
}

uint32_t Compiler::capture(Scope* s, const void* key, CaptureSource::From from, const VarInfo* var, uint32_t index) {
  for (auto& [k, i] : s->capture_keys)
    if (k == key) return i;
  auto i = static_cast<uint32_t>(s->captures->size());
  s->captures->push_back({from, var, index});
  s->capture_keys.emplace_back(key, i);
  return i;
}

// Threads a capture from `owner` (where the variable lives, or the top-level scope for
// SHOP slots) down to `user`; returns the capture index in `user`.
uint32_t Compiler::capture_chain(Scope* owner, Scope* user, const void* key, CaptureSource source) {
  std::vector<Scope*> path;  // scopes strictly below owner, outermost first
  for (Scope* s = user; s != owner; s = s->parent) path.insert(path.begin(), s);
  uint32_t index = 0;
  bool first = true;
  for (Scope* s : path) {
    if (first) {
      index = capture(s, key, source.from, source.var, source.index);
      first = false;
    } else {
      index = capture(s, key, CaptureSource::From::ParentCapture, nullptr, index);
    }
  }
  return index;
}

VarRef Compiler::resolve_var(const VarInfo* var) {
  for (Scope* s = scope_; s; s = s->parent) {
    if (var->owner == s->vars) {
      if (s == scope_) return {VarRef::Kind::Local, var, 0, var->name};
      const_cast<VarInfo*>(var)->boxed = true;
      uint32_t i = capture_chain(s, scope_, var, {CaptureSource::From::FrameVar, var, 0});
      return {VarRef::Kind::Captured, nullptr, i, var->name};
    }
  }
  return {VarRef::Kind::Global, nullptr, 0, var->name};
}

VarRef Compiler::resolve(SymbolId name) {
  if (resolver_ && SymbolTable::global().info(name).variable) {
    if (name >= slot_cached_.size()) {
      slot_cached_.resize(static_cast<size_t>(name) + 1, false);
      slot_cache_.resize(static_cast<size_t>(name) + 1);
    }
    if (!slot_cached_[name]) {
      slot_cache_[name] = (*resolver_)(name);
      slot_cached_[name] = true;
    }
    if (auto slot = slot_cache_[name]) {
      top_.slots_needed = std::max(top_.slots_needed, *slot + 1);
      if (scope_ == &top_scope_) return {VarRef::Kind::Shop, nullptr, *slot, name};
      // Inside a lambda: substitution happened when the closure was made, so capture it.
      const void* key = reinterpret_cast<const void*>(static_cast<uintptr_t>(*slot) * 2 + 1);
      uint32_t i = capture_chain(&top_scope_, scope_, key, {CaptureSource::From::ShopSlot, nullptr, *slot});
      return {VarRef::Kind::CapturedShop, nullptr, i, name};
    }
  }
  for (Scope* s = scope_; s; s = s->parent) {
    for (auto it = s->visible.rbegin(); it != s->visible.rend(); ++it) {
      if (it->first != name) continue;
      if (s == scope_) return {VarRef::Kind::Local, it->second, 0, name};
      return resolve_var(it->second);
    }
  }
  return {VarRef::Kind::Global, nullptr, 0, name};
}

NodePtr Compiler::ref_node(const VarRef& r, SourceLoc loc) {
  switch (r.kind) {
    case VarRef::Kind::Local: return std::make_unique<LocalRef>(r.var, loc);
    case VarRef::Kind::Captured: return std::make_unique<CapturedRef>(r.index, loc);
    case VarRef::Kind::Shop: return std::make_unique<ShopEval>(r.index, loc);
    case VarRef::Kind::CapturedShop:
      return std::make_unique<DatumEval>(std::make_unique<CapturedRef>(r.index, loc), loc);
    case VarRef::Kind::Global: return std::make_unique<GlobalRef>(r.name, loc);
  }
  return nullptr;
}

NodePtr Compiler::set_node(const VarRef& r, NodePtr value, SourceLoc loc) {
  switch (r.kind) {
    case VarRef::Kind::Local: return std::make_unique<LocalSet>(r.var, std::move(value), loc);
    case VarRef::Kind::Captured: return std::make_unique<CapturedSet>(r.index, std::move(value), loc);
    case VarRef::Kind::Shop:
    case VarRef::Kind::CapturedShop:
      throw Error(fmt::format("cannot assign the SHOP variable {} from Lisp code", SymbolTable::global().name(r.name)), loc);
    case VarRef::Kind::Global:
      if (st_.is_constant(r.name))
        throw Error(fmt::format("{} is a constant and cannot be set", SymbolTable::global().name(r.name)), loc);
      return std::make_unique<GlobalSet>(r.name, std::move(value), loc);
  }
  return nullptr;
}

const BlockTag* Compiler::push_block(SymbolId name) {
  st_.block_tags.push_back(std::make_unique<BlockTag>(BlockTag{name}));
  scope_->blocks.emplace_back(name, st_.block_tags.back().get());
  return st_.block_tags.back().get();
}

const BlockTag* Compiler::find_block(SymbolId name) const {
  for (const Scope* s = scope_; s; s = s->parent)
    for (auto it = s->blocks.rbegin(); it != s->blocks.rend(); ++it)
      if (it->first == name) return it->second;
  return nullptr;
}

// ------------------------------------------------------------------------- forms
NodePtr Compiler::symbol(SymbolId id, SourceLoc loc) {
  const SymbolInfo& info = SymbolTable::global().info(id);
  if (id == S::NIL || id == S::T || info.keyword) return make_const(Value::symbol(id), loc);
  return ref_node(resolve(id), loc);
}

NodePtr Compiler::form(Value f, SourceLoc loc) {
  if (f.is_symbol()) return symbol(f.as_symbol(), loc);
  if (!f.is_cons()) return make_const(f, loc);  // numbers, strings, vectors self-evaluate
  SourceLoc head_loc = loc_of(f).known() ? loc_of(f) : loc;
  return call(f, head_loc);
}

std::vector<NodePtr> Compiler::forms(Value list, SourceLoc loc) {
  std::vector<NodePtr> out;
  size_t i = 0;
  for (Value item : ListRange(list)) out.push_back(form(item, elem_loc(list, i++, loc)));
  return out;
}

NodePtr Compiler::body(Value list, SourceLoc loc, bool skip_doc) {
  static const SymbolId declare = well_known("DECLARE");
  // Leading declarations (and a docstring followed by more forms) are not evaluated.
  while (list.is_cons()) {
    Value first = as_cons(list).car;
    bool is_decl = first.is_cons() && as_cons(first).car == Value::symbol(declare);
    bool is_doc = skip_doc && first.is_string() && as_cons(list).cdr.is_cons();
    if (!is_decl && !is_doc) break;
    loc = elem_loc(list, 1, loc);
    list = as_cons(list).cdr;
  }
  auto items = forms(list, loc);
  if (items.empty()) return make_const(NIL, loc);
  if (items.size() == 1) return std::move(items.front());
  return std::make_unique<PrognNode>(std::move(items), loc);
}

NodePtr Compiler::quoted(Value datum, SourceLoc loc) {
  if (!resolver_) return make_const(datum, loc);
  auto tmpl = QuoteTemplate::build(*this, datum, loc);
  if (!tmpl) return make_const(datum, loc);
  return tmpl;
}

NodePtr Compiler::function_ref(Value designator, SourceLoc loc) {
  static const SymbolId lambda_sym = well_known("LAMBDA");
  if (designator.is_symbol()) {
    SymbolId id = designator.as_symbol();
    for (Scope* s = scope_; s; s = s->parent)
      for (auto it = s->functions.rbegin(); it != s->functions.rend(); ++it)
        if (it->first == id) return ref_node(resolve_var(it->second), loc);
    return make_const(Heap::global().function(id), loc);
  }
  if (designator.is_cons() && as_cons(designator).car == Value::symbol(lambda_sym)) {
    Value rest = as_cons(designator).cdr;
    return lambda(lambda_sym, car(rest), cdr(rest), loc, false);
  }
  throw Error(fmt::format("unsupported function designator {}", print(designator)), loc);
}

NodePtr compile_function_form(Compiler& c, Value f, SourceLoc loc) {
  if (length(f) != 2) syntax_error(f, "(FUNCTION name)", loc);
  return c.function_ref(nth_elem(f, 1), elem_loc(f, 1, loc));
}

NodePtr Compiler::call(Value f, SourceLoc loc) {
  static const SymbolId lambda_sym = well_known("LAMBDA");
  Value head = as_cons(f).car;
  Value args = as_cons(f).cdr;
  if (head.is_cons()) {
    if (as_cons(head).car == Value::symbol(lambda_sym)) {  // ((lambda (x) ...) args)
      auto fn = function_ref(head, loc);
      return std::make_unique<CallValue>(std::move(fn), forms(args, loc), loc);
    }
    throw Error(fmt::format("unsupported Lisp form {}: the operator {} is not a symbol or lambda", describe_form(f), print(head)), loc);
  }
  if (!head.is_symbol()) throw Error(fmt::format("illegal function call {}", describe_form(f)), loc);
  SymbolId id = head.as_symbol();
  // Local functions (FLET / LABELS) shadow everything.
  for (Scope* s = scope_; s; s = s->parent)
    for (auto it = s->functions.rbegin(); it != s->functions.rend(); ++it)
      if (it->first == id) return std::make_unique<CallValue>(ref_node(resolve_var(it->second), loc), forms(args, loc), loc);
  using K = State::FunctionCell::Kind;
  const auto* cell = st_.find_cell(id);
  if (cell && cell->kind == K::HostSpecial) return std::make_unique<HostSpecialNode>(id, f, loc);
  if (auto it = specials().find(id); it != specials().end()) return it->second(*this, f, loc);
  if (cell) {
    if (cell->kind == K::Macro) {
      std::vector<Value> raw = to_vector(args);
      Value expansion = st_.call_lambda(*cell->lambda, cell->closure, raw, loc);
      return form(expansion, loc);
    }
    if (cell->standard && cell->kind == K::Native) {
      if (auto fast = make_fast_call(id, *cell, forms(args, loc), loc)) return fast;
      return std::make_unique<CallNative>(id, *cell, forms(args, loc), loc);
    }
  }
  return std::make_unique<CallNamed>(id, forms(args, loc), loc);
}

NodePtr Compiler::lambda(SymbolId name, Value lambda_list, Value body_forms, SourceLoc loc, bool named_block) {
  static const SymbolId opt = well_known("&OPTIONAL"), rest = well_known("&REST"), body_kw = well_known("&BODY"),
                        key = well_known("&KEY"), aux = well_known("&AUX"), allow = well_known("&ALLOW-OTHER-KEYS");
  auto fn = std::make_unique<Lambda>();
  Lambda& l = *fn;
  l.name = name;
  l.loc = loc;
  Scope inner;
  inner.parent = scope_;
  inner.vars = &l.vars;
  inner.frame_size = &l.frame_size;
  inner.captures = &l.captures;
  scope_ = &inner;
  struct Restore {
    Compiler& c;
    Scope* s;
    ~Restore() { c.scope_ = s; }
  } restore{*this, inner.parent};

  enum { Req, Opt, Rest, Key, Aux } mode = Req;
  if (!lambda_list.is_list()) syntax_error(lambda_list, "a lambda list", loc);
  for (Value p : ListRange(lambda_list)) {
    if (p.is_symbol()) {
      SymbolId pid = p.as_symbol();
      if (pid == opt) { mode = Opt; continue; }
      if (pid == rest || pid == body_kw) { mode = Rest; continue; }
      if (pid == key) { mode = Key; l.params.has_keys = true; continue; }
      if (pid == aux) { mode = Aux; continue; }
      if (pid == allow) { l.params.allow_other_keys = true; continue; }
    }
    // (var init [supplied-p]) or ((:keyword var) init) for &optional / &key / &aux.
    Value var = p.is_cons() ? as_cons(p).car : p;
    Value init = p.is_cons() ? nth_elem(p, 1) : NIL;
    Value supplied = p.is_cons() ? nth_elem(p, 2) : NIL;
    SymbolId keyword = 0;
    if (mode == Key && var.is_cons()) {
      keyword = car(var).as_symbol();
      var = nth_elem(var, 1);
    }
    if (!var.is_symbol() || var.is_nil()) syntax_error(lambda_list, "variable names in the lambda list", loc);
    if (mode == Req && p.is_cons()) syntax_error(lambda_list, "a symbol for each required parameter", loc);
    NodePtr init_node = (mode == Opt || mode == Key || mode == Aux) && p.is_cons() ? form(init, loc) : nullptr;
    const VarInfo* v = new_var(var.as_symbol());
    bind_visible(var.as_symbol(), v);
    const VarInfo* sv = nullptr;
    if (supplied.is_symbol() && !supplied.is_nil() && mode != Aux) {
      sv = new_var(supplied.as_symbol());
      bind_visible(supplied.as_symbol(), sv);
    }
    switch (mode) {
      case Req: l.params.required.push_back(v); break;
      case Opt: l.params.optional.push_back({v, std::move(init_node), sv}); break;
      case Rest: l.params.rest = v; break;
      case Key:
        if (keyword == 0) keyword = intern(":" + SymbolTable::global().name(var.as_symbol()));
        l.params.keys.push_back({keyword, v, std::move(init_node), sv});
        break;
      case Aux: l.params.aux.emplace_back(v, std::move(init_node)); break;
    }
  }
  if (named_block) {
    const BlockTag* tag = push_block(name);
    l.body = std::make_unique<BlockNode>(tag, body(body_forms, loc, true), loc);
  } else {
    l.body = body(body_forms, loc, true);
  }
  st_.lambdas.push_back(std::move(fn));
  return std::make_unique<MakeClosure>(&l, loc);
}

}  // namespace sc::lisp
