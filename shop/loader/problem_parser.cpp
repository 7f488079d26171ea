#include "shop/loader/problem_parser.hpp"

namespace sc::shop::loader {

Problem make_problem(const std::vector<Elem>& args, SourceLoc loc) {
  if (args.size() < 3)
    fail(loc, fmt::format("malformed problem: expected (name [domain] state tasks) but found {} arguments", args.size()));
  Problem p;
  p.loc = loc;
  Elem name = args[0], state = args[1], tasks = args[2];
  size_t next = 3;
  // SHOP3: a non-NIL extra argument that is not a keyword makes the form (name domain state
  // tasks); a NIL fourth argument is dropped (docs/shop3-semantics.md §8).
  if (args.size() > 3 && !is_keyword(args[3].value) && !args[3].value.is_nil()) {
    if (!args[1].value.is_symbol() || args[1].value.is_nil())
      fail(args[1].loc, fmt::format("expected a domain name but found {}", lisp::brief(args[1].value)));
    p.domain = args[1].value.as_symbol();
    state = args[2];
    tasks = args[3];
    next = 4;
  }
  if (next == 3 && args.size() > 3 && args[3].value.is_nil()) next = 4;
  if (next < args.size()) fail(args[next].loc, fmt::format("unexpected extra problem argument {}", lisp::brief(args[next].value)));
  if (name.value.is_cons()) {
    auto opts = elements(name.value, name.loc, "a problem name with options");
    if (!opts[0].value.is_symbol()) fail(opts[0].loc, fmt::format("expected a problem name but found {}", lisp::brief(opts[0].value)));
    p.name = opts[0].value.as_symbol();
    auto keys = keyword_args(opts, 1, name.loc, "problem options");
    if (auto* d = keys.find(":DOMAIN")) {
      if (!d->value.is_symbol()) fail(d->loc, fmt::format("expected a domain name but found {}", lisp::brief(d->value)));
      p.domain = d->value.as_symbol();
    }
  } else if (name.value.is_symbol() && !name.value.is_nil()) {
    p.name = name.value.as_symbol();
  } else {
    fail(name.loc, fmt::format("expected a problem name but found {}", lisp::brief(name.value)));
  }
  if (!state.value.is_list())
    fail(state.loc, fmt::format("expected the initial state as a list of atoms but found {}{}", lisp::brief(state.value),
                                (args.size() > 3 && args[3].value.is_nil()) ? " (SHOP3 drops a NIL task list in the 4-argument form, so the "
                                                       "domain name is read as the state)"
                                                     : ""));
  for (const auto& atom : elements(state.value, state.loc, "the initial state")) {
    if (!atom.value.is_cons() || !lisp::car(atom.value).is_symbol())
      fail(atom.loc, fmt::format("expected an atom (predicate args...) in the initial state but found {}", lisp::brief(atom.value)));
    p.state.push_back(atom.value);
    p.state_locs.push_back(atom.loc);
  }
  if (!tasks.value.is_list()) fail(tasks.loc, fmt::format("expected a task list but found {}", lisp::brief(tasks.value)));
  p.tasks = tasks.value;
  p.tasks_loc = tasks.loc;
  return p;
}

Problem parse_defproblem(Value form, SourceLoc loc) {
  auto el = elements(form, loc, "defproblem");
  if (el.size() != 4 && el.size() != 5)
    fail(loc, "malformed defproblem: expected (defproblem name [domain] state tasks)");
  std::vector<Elem> args(el.begin() + 1, el.end());
  return make_problem(args, loc);
}

}  // namespace sc::shop::loader
