#include "shop/loader/loader.hpp"

#include <cstdlib>
#include <filesystem>
#include <map>

#include "lisp/interpreter.hpp"
#include "shop/loader/domain_parser.hpp"
#include "shop/loader/forms.hpp"
#include "shop/loader/include_search.hpp"
#include "shop/loader/problem_parser.hpp"

namespace sc::shop {

using loader::Elem;
using loader::elements;
using loader::fail;
using lisp::NIL;

struct Loader::Impl {
  lisp::Interpreter* interp = nullptr;
  std::vector<Domain> domains;  // definition order, a redefinition replaces in place
  lisp::SymbolId current_domain = 0;
  std::vector<Problem> problems;
  std::map<lisp::SymbolId, std::vector<Elem>> problem_sets;
  std::vector<parsers::LispForm> helpers;
  std::map<lisp::SymbolId, Value> functions;  // defun bodies, walked when the file calls them
  loader::DomainClasses classes;
  std::vector<std::string> file_stack;  // files being loaded (for relative includes)

  void load_forms(const std::vector<parsers::LispForm>& forms) {
    for (const auto& f : forms) toplevel(f.value, f.loc, 0);
  }

  parsers::LispReaderOptions reader_options() {
    parsers::LispReaderOptions o;
    o.read_eval = [this](Value form, SourceLoc loc) { return read_eval(form, loc); };
    return o;
  }

  // Absolute, as Lisp's *load-truename* is: a relative include found through it must not
  // depend on the working directory (nor be prefixed with the directory twice).
  [[nodiscard]] std::string current_dir() const {
    std::error_code ec;
    const auto here = std::filesystem::current_path(ec);
    if (file_stack.empty()) return ec ? std::string(".") : here.string();
    auto dir = std::filesystem::absolute(file_stack.back(), ec).parent_path();
    return dir.empty() ? std::string(".") : dir.lexically_normal().string();
  }

  // #.form: the corpora use (make-problem ...) at top level and (merge-pathnames "file" <load path>).
  Value read_eval(Value form, SourceLoc loc) {
    if (form.is_cons() && loader::is_symbol_named(lisp::car(form), "MERGE-PATHNAMES")) {
      Value file = loader::second(form);
      if (!file.is_string()) fail(loc, "merge-pathnames: expected a file name string");
      return lisp::Heap::global().string((std::filesystem::path(current_dir()) / lisp::as_string(file)).string());
    }
    // The file is read before its forms run; handing the form back lets it run in its place
    // among the top-level forms, as Lisp's read-eval-read-eval `load` would.
    if (form.is_cons() && loader::is_symbol_named(lisp::car(form), "MAKE-PROBLEM")) return form;
    if (interp != nullptr) return interp->eval(form, loc);
    fail(loc, fmt::format("unsupported read-time evaluation #.{}: only (make-problem ...) and (merge-pathnames ...) are "
                          "supported",
                          lisp::brief(form)));
  }

  // Evaluates a make-problem argument: quoted data, NIL/T, keywords and strings.
  static Elem literal_argument(const Elem& e) {
    Value v = e.value;
    if (v.is_cons() && lisp::car(v).is_symbol() && lisp::car(v).as_symbol() == lisp::S::QUOTE) return {loader::second(v), e.loc};
    if (v.is_nil() || v == lisp::T || loader::is_keyword(v) || v.is_string() || v.is_number()) return e;
    fail(e.loc, fmt::format("unsupported argument {}: expected a quoted datum", lisp::brief(v)));
  }

  void call_make_problem(Value form, SourceLoc loc) {
    auto el = elements(form, loc, "make-problem");
    std::vector<Elem> args;
    for (size_t i = 1; i < el.size(); ++i) args.push_back(literal_argument(el[i]));
    add_problem(loader::make_problem(args, loc));
  }

  void add_problem(Problem p) {
    std::erase_if(problems, [&](const Problem& q) { return q.name == p.name; });
    problems.push_back(std::move(p));
  }

  void add_domain(Domain d, bool set_current) {
    if (set_current) current_domain = d.name;
    for (auto& existing : domains)
      if (existing.name == d.name) {
        existing = std::move(d);
        return;
      }
    domains.push_back(std::move(d));
  }

  void define_domain(Value form, SourceLoc loc) {
    auto include = [this](Value name, Value path, SourceLoc at) { return loader::include_items(name, path, at, current_dir()); };
    Domain d = loader::parse_defdomain(form, loc, classes, include);
    bool noset = false;
    Value spec = loader::second(form);
    if (spec.is_cons()) {
      for (Value c = lisp::cdr(spec); c.is_cons() && lisp::cdr(c).is_cons(); c = lisp::cdr(lisp::cdr(c)))
        if (loader::is_symbol_named(lisp::car(c), ":NOSET") && !loader::second(c).is_nil()) noset = true;
    }
    add_domain(std::move(d), !noset);
  }

  void define_problem_set(Value name, Value list, SourceLoc loc) {
    if (!name.is_symbol() || !list.is_list()) fail(loc, "malformed problem set: expected a name and a list of problem names");
    problem_sets[name.as_symbol()] = elements(list, loc, "a problem set");
  }

  void define_class(Value form, SourceLoc loc) {
    auto el = elements(form, loc, "defclass");
    if (el.size() < 3 || !el[1].value.is_symbol() || !el[2].value.is_list())
      fail(loc, "malformed defclass: expected (defclass name (superclasses...) (slots...))");
    std::vector<std::string> supers;
    for (const auto& s : elements(el[2].value, el[2].loc, "superclasses")) {
      if (!s.value.is_symbol()) fail(s.loc, "expected a superclass name");
      supers.push_back(lisp::symbol_name(s.value));
    }
    classes.define(lisp::symbol_name(el[1].value), supers, loc);
  }

  static bool loads_at_load_time(Value situations) {
    for (Value s : lisp::ListRange(situations)) {
      const std::string& n = s.is_symbol() ? lisp::symbol_name(s) : std::string();
      if (n == ":LOAD-TOPLEVEL" || n == ":EXECUTE" || n == "LOAD" || n == "EVAL") return true;
    }
    return false;
  }

  void body(Value forms, SourceLoc loc, int depth) {
    for (const auto& e : elements(forms, loc, "a body")) toplevel(e.value, e.loc, depth);
  }

  void toplevel(Value form, SourceLoc loc, int depth) {
    if (!form.is_cons()) return;  // atoms (and the NIL left by #.(make-problem ...)) have no effect
    if (depth > 50) fail(loc, "function calls nested too deeply while loading (recursive domain definition?)");
    Value head = lisp::car(form);
    if (!head.is_symbol()) fail(loc, fmt::format("unsupported top-level form {}", lisp::brief(form)));
    const std::string& name = lisp::symbol_name(head);
    if (name == "IN-PACKAGE" || name == "DEFPACKAGE" || name == "FIND-PLANS" || name == "DO-PROBLEMS" ||
        name == "DECLAIM" || name == "PROCLAIM")
      return;
    if (name == "DEFDOMAIN") return define_domain(form, loc);
    if (name == "DEFPROBLEM") return add_problem(loader::parse_defproblem(form, loc));
    if (name == "DEF-PROBLEM-SET") return define_problem_set(loader::second(form), loader::third(form), loc);
    if (name == "DEFCLASS") return define_class(form, loc);
    if (interp != nullptr && name != "EVAL-WHEN" && name != "PROGN") return interp->load_toplevel(form, loc);
    if (name == "MAKE-PROBLEM") return call_make_problem(form, loc);
    if (name == "MAKE-PROBLEM-SET") {
      Elem n = literal_argument({loader::second(form), loc});
      Elem l = literal_argument({loader::third(form), loc});
      return define_problem_set(n.value, l.value, loc);
    }
    if (name == "EVAL-WHEN") {
      if (loads_at_load_time(loader::second(form))) body(lisp::cdr(lisp::cdr(form)), loc, depth);
      return;
    }
    if (name == "PROGN") return body(lisp::cdr(form), loc, depth);
    if ((name == "LET" || name == "LET*") && depth > 0) return body(lisp::cdr(lisp::cdr(form)), loc, depth);
    if (name == "DEFUN") {
      Value fname = loader::second(form);
      if (fname.is_symbol()) functions[fname.as_symbol()] = lisp::cdr(lisp::cdr(lisp::cdr(form)));
      helpers.push_back({form, loc});
      return;
    }
    if (auto f = functions.find(head.as_symbol()); f != functions.end()) {
      if (contains_defdomain(f->second)) return body(f->second, loc, depth + 1);
      if (depth == 0) helpers.push_back({form, loc});
      return;
    }
    if (depth > 0) return;  // other forms inside a called function: evaluated by the Lisp evaluator
    helpers.push_back({form, loc});
  }

  void register_host_forms();

  static bool contains_defdomain(Value tree) {
    if (tree.is_symbol()) return loader::is_symbol_named(tree, "DEFDOMAIN");
    while (tree.is_cons()) {
      if (contains_defdomain(lisp::car(tree))) return true;
      tree = lisp::cdr(tree);
    }
    return false;
  }
};

void Loader::Impl::register_host_forms() {
  using lisp::intern;
  auto special = [this](const char* name, std::function<void(Value, SourceLoc)> fn) {
    interp->define_special(intern(name), [fn = std::move(fn)](Value form, SourceLoc loc) {
      fn(form, loc);
      return NIL;
    });
  };
  special("DEFDOMAIN", [this](Value form, SourceLoc loc) { define_domain(form, loc); });
  special("DEFPROBLEM", [this](Value form, SourceLoc loc) { add_problem(loader::parse_defproblem(form, loc)); });
  special("DEF-PROBLEM-SET", [this](Value form, SourceLoc loc) { define_problem_set(loader::second(form), loader::third(form), loc); });
  special("FIND-PLANS", [](Value, SourceLoc) {});
  special("DO-PROBLEMS", [](Value, SourceLoc) {});
  interp->define_function(intern("MAKE-PROBLEM"), [this](std::span<const Value> args, SourceLoc loc) {
    std::vector<Elem> elems;
    for (Value a : args) elems.push_back({a, loc});
    add_problem(loader::make_problem(elems, loc));
    return NIL;
  });
  interp->define_function(intern("MAKE-PROBLEM-SET"), [this](std::span<const Value> args, SourceLoc loc) {
    if (args.size() != 2) fail(loc, "make-problem-set: expected a name and a list of problem names");
    define_problem_set(args[0], args[1], loc);
    return NIL;
  });
}

Loader::Loader(lisp::Interpreter* interpreter) : impl_(std::make_unique<Impl>()) {
  impl_->interp = interpreter;
  if (interpreter != nullptr) impl_->register_host_forms();
}
Loader::~Loader() = default;

void Loader::load_file(const std::string& path) {
  impl_->file_stack.push_back(path);
  // *LOAD-TRUENAME* is the absolute name of the file being loaded while its forms run.
  const lisp::SymbolId truename = lisp::intern("*LOAD-TRUENAME*");
  std::optional<Value> outer;
  if (impl_->interp != nullptr) {
    outer = impl_->interp->global(truename);
    std::error_code ec;
    impl_->interp->set_global(truename,
                              lisp::Heap::global().string(std::filesystem::absolute(path, ec).lexically_normal().string()));
  }
  struct Pop {
    std::vector<std::string>& s;
    lisp::Interpreter* in;
    lisp::SymbolId name;
    std::optional<Value> outer;
    ~Pop() {
      s.pop_back();
      if (in != nullptr) in->set_global(name, outer.value_or(lisp::NIL));
    }
  } pop{impl_->file_stack, impl_->interp, truename, outer};
  impl_->load_forms(parsers::read_lisp_file(path, impl_->reader_options()));
}

void Loader::load_text(const std::string& name, const std::string& text) {
  impl_->file_stack.push_back(name);
  struct Pop {
    std::vector<std::string>& s;
    ~Pop() { s.pop_back(); }
  } pop{impl_->file_stack};
  impl_->load_forms(parsers::read_lisp_string(name, text, impl_->reader_options()));
}

const std::vector<Problem>& Loader::problems() const { return impl_->problems; }

const Problem* Loader::find_problem(lisp::SymbolId name) const {
  for (const auto& p : impl_->problems)
    if (p.name == name) return &p;
  return nullptr;
}

const Domain* Loader::find_domain(lisp::SymbolId name) const {
  for (const auto& d : impl_->domains)
    if (d.name == name) return &d;
  return nullptr;
}

const Domain& Loader::domain_for(const Problem& problem, lisp::SymbolId explicit_domain) const {
  lisp::SymbolId name = explicit_domain != 0 ? explicit_domain : problem.domain != 0 ? problem.domain : impl_->current_domain;
  if (name == 0) fail(problem.loc, fmt::format("problem {} names no domain and no domain has been defined",
                                               lisp::SymbolTable::global().name(problem.name)));
  const Domain* d = find_domain(name);
  if (d == nullptr)
    fail(problem.loc, fmt::format("no domain named {} (problem {})", lisp::SymbolTable::global().name(name),
                                  lisp::SymbolTable::global().name(problem.name)));
  return *d;
}

const std::vector<parsers::LispForm>& Loader::helper_forms() const { return impl_->helpers; }

lisp::SymbolId Loader::read_symbol(std::string_view text) {
  auto forms = parsers::read_lisp_string("<command line>", std::string(text));
  if (forms.size() != 1 || !forms[0].value.is_symbol() || forms[0].value.is_nil())
    throw Error(fmt::format("expected a problem name (a Lisp symbol) but found '{}'", text));
  return forms[0].value.as_symbol();
}

}  // namespace sc::shop
