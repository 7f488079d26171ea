#include "chimp/model/build_problem.hpp"

#include <fmt/format.h>

#include <map>
#include <set>
#include <string>

#include "chimp/model/build_support.hpp"
#include "support/diagnostic.hpp"

namespace sc::chimp {
namespace {

namespace syntax = sc::parsers::chimp;

class ProblemBuilder {
 public:
  ProblemBuilder(const syntax::ProblemFile& file, const Domain& domain)
      : file_(file), domain_(domain) {
    problem_.domain = &domain;
    problem_.symbols = domain.symbols;
    problem_.loc = file.loc;
  }

  Problem build() {
    build_symbols();
    for (const auto& f : file_.fluents) add(f, ProblemRef::Kind::Fluent);
    for (const auto& t : file_.tasks) add(t, ProblemRef::Kind::Task);
    for (const auto& c : file_.constraints) build_constraint(c);
    for (const auto& o : file_.orderings) build_ordering(o);
    check_types();
    return std::move(problem_);
  }

 private:
  SymbolId intern(const std::string& text) { return problem_.symbols->intern(text); }
  void warn(SourceLoc loc, std::string message) {
    problem_.warnings.push_back({loc, std::move(message)});
  }

  void build_symbols() {
    std::set<SymbolId> seen;
    for (const auto& name : file_.argument_symbols) {
      SymbolId id = intern(name.text);
      if (seen.insert(id).second)
        problem_.argument_symbols.push_back(id);
      else
        warn(name.loc, fmt::format("argument symbol '{}' is listed twice", name.text));
    }
    problem_.index();
    for (const auto& inst : file_.instances) {
      auto& objects = problem_.instances[intern(inst.type.text)];
      for (const auto& object : inst.objects) {
        SymbolId id = intern(object.text);
        if (!problem_.is_argument_symbol(id))
          warn(object.loc, fmt::format("instance '{}' of {} is not an argument symbol",
                                       object.text, inst.type.text));
        objects.push_back(id);
      }
    }
  }

  // A repeated label of the same kind replaces the earlier definition (the original CHIMP
  // keeps problem elements in a map, so the last one wins); constraints are resolved after
  // all elements are read and so refer to the final definition.
  void add(const syntax::Labeled& element, ProblemRef::Kind kind) {
    auto& list = kind == ProblemRef::Kind::Fluent ? problem_.fluents : problem_.tasks;
    GroundFluent fluent = ground(element, kind);
    auto [it, added] = labels_.emplace(element.label.text,
                                       ProblemRef{kind, static_cast<uint32_t>(list.size())});
    if (added) {
      list.push_back(std::move(fluent));
      return;
    }
    if (it->second.kind != kind)
      throw Error(fmt::format("label '{}' names both a Fluent and a Task", element.label.text),
                  element.label.loc);
    warn(element.label.loc,
         fmt::format("label '{}' is defined again; this definition replaces the one at {}",
                     element.label.text,
                     SourceManager::global().describe(list[it->second.index].loc)));
    list[it->second.index] = std::move(fluent);
  }

  GroundFluent ground(const syntax::Labeled& element, ProblemRef::Kind kind) {
    const auto& atom = element.atom;
    if (atom.args.size() > domain_.max_args)
      throw Error(fmt::format("{} has {} arguments but MaxArgs is {}", atom.predicate.text,
                              atom.args.size(), domain_.max_args),
                  atom.loc);
    GroundFluent result;
    result.label = intern(element.label.text);
    result.predicate = intern(atom.predicate.text);
    result.loc = element.loc;
    for (const auto& arg : atom.args) {
      if (arg.kind == syntax::Term::Kind::Variable) {
        if (kind == ProblemRef::Kind::Fluent)
          throw Error(fmt::format("(Fluent ...) must be ground: expected a constant but found "
                                  "?{}",
                                  arg.text),
                      arg.loc);
        result.variable_args.push_back(static_cast<uint32_t>(result.args.size()));
        result.args.push_back(intern("?" + arg.text));
        continue;
      }
      SymbolId id = intern(arg.text);
      if (!problem_.is_argument_symbol(id))
        throw Error(fmt::format("expected an argument symbol (ArgumentSymbols) but found '{}'",
                                arg.text),
                    arg.loc);
      result.args.push_back(id);
    }
    if (atom.integer_args) {
      if (atom.integer_args->size() > domain_.max_integer_args)
        throw Error(fmt::format("{} has {} integer arguments but MaxIntegerArgs is {}",
                                atom.predicate.text, atom.integer_args->size(),
                                domain_.max_integer_args),
                    atom.loc);
      for (const auto& arg : *atom.integer_args) {
        if (arg.kind != syntax::Term::Kind::Integer)
          throw Error(fmt::format("expected an integer but found {}", detail::spelled(arg)),
                      arg.loc);
        result.integer_args.push_back(arg.value);
      }
    }
    check_predicate(atom.predicate, result.predicate, kind);
    return result;
  }

  void check_predicate(const syntax::Name& name, SymbolId id, ProblemRef::Kind kind) {
    if (kind == ProblemRef::Kind::Task) {
      if (domain_.operators_for(id).empty() && domain_.methods_for(id).empty())
        warn(name.loc, fmt::format("no operator or method of the domain has the head '{}'",
                                   name.text));
    } else if (!domain_.is_declared_predicate(id) && warned_.insert(id).second) {
      warn(name.loc, fmt::format("predicate '{}' is not declared in the domain's "
                                 "PredicateSymbols (reported at its first use only)",
                                 name.text));
    }
  }

  ProblemRef label(const syntax::Name& name) const {
    auto it = labels_.find(name.text);
    if (it == labels_.end())
      throw Error(fmt::format("expected the label of a Fluent or Task but found unknown label "
                              "'{}'",
                              name.text),
                  name.loc);
    return it->second;
  }

  void build_constraint(const syntax::Constraint& constraint) {
    auto checked = detail::check_relation(constraint);
    ProblemRef from = label(constraint.args.front());
    ProblemRef to = label(constraint.args.back());
    problem_.constraints.push_back(
        {checked.relation, std::move(checked.bounds), from, to, constraint.loc});
  }

  void build_ordering(const syntax::Ordering& ordering) {
    uint32_t ends[2];
    const syntax::Name* names[2] = {&ordering.first, &ordering.second};
    for (int i = 0; i < 2; ++i) {
      ProblemRef ref = label(*names[i]);
      if (ref.kind != ProblemRef::Kind::Task)
        throw Error(fmt::format("(Ordering ...) orders tasks; expected the label of a Task but "
                                "found Fluent '{}'",
                                names[i]->text),
                    names[i]->loc);
      ends[i] = ref.index;
    }
    problem_.orderings.push_back({ends[0], ends[1], ordering.loc});
  }

  // Type restrictions of the domain name types this problem should declare.
  void check_types() {
    std::set<SymbolId> reported;
    auto check = [&](const Schema& schema) {
      for (const auto& r : schema.restrictions) {
        if (!r.by_type()) continue;
        for (SymbolId type : r.symbols) {
          if (problem_.instances.contains(type) || !reported.insert(type).second) continue;
          warn(file_.loc, fmt::format("the domain restricts variables to type '{}' ({}) but "
                                      "the problem has no (Instances {} ...)",
                                      problem_.text(type), SourceManager::global().describe(r.loc),
                                      problem_.text(type)));
        }
      }
    };
    for (const Schema& op : domain_.operators) check(op);
    for (const Schema& method : domain_.methods) check(method);
  }

  const syntax::ProblemFile& file_;
  const Domain& domain_;
  Problem problem_;
  std::map<std::string, ProblemRef> labels_;
  std::set<SymbolId> warned_;
};

}  // namespace

Problem build_problem(const syntax::ProblemFile& file, const Domain& domain) {
  return ProblemBuilder(file, domain).build();
}

}  // namespace sc::chimp
