#include "shop/hddl/settled_goals.hpp"

#include <map>
#include <set>
#include <string>

#include "parsers/hddl/reader.hpp"

namespace sc::shop::hddl {
namespace {

namespace h = parsers::hddl;
using h::folded;

// One place of an atom a task may change: a parameter of the task (its index), a constant
// (its folded name), or anything (neither).
struct Place {
  int param = -1;
  std::string constant;
  auto operator<=>(const Place&) const = default;
};
struct Pattern {
  bool add = true;  // else delete
  std::string predicate;
  std::vector<Place> places;
  auto operator<=>(const Pattern&) const = default;
};
// What one action or task may change: the set, and its patterns in the order they were
// added (std::set nodes stay put), so that the fixpoint below passes each pattern on once.
struct Patterns {
  std::set<Pattern> set;
  std::vector<const Pattern*> added;
  bool insert(Pattern p) {
    auto [it, fresh] = set.insert(std::move(p));
    if (fresh) added.push_back(&*it);
    return fresh;
  }
};

class Changes {
 public:
  explicit Changes(const h::Domain& d) {
    for (const auto& a : d.actions) {
      std::map<std::string, int> params;
      for (size_t i = 0; i < a.parameters.size(); ++i) params.emplace(folded(a.parameters[i].name.text), static_cast<int>(i));
      effect(a.effect, params, of_[folded(a.name.text)]);
    }
    // A method's task may change what its subtasks may change, with the subtasks'
    // parameters renamed to the method's task arguments; repeated until nothing is added
    // (the patterns of a task are finitely many, so this ends). Each method's names are
    // folded once, before the rounds, and each edge passes on only the patterns its subtask
    // gained since the edge's last round (the fixpoint is the same set).
    struct Edge {
      const std::vector<h::Name>* args;
      const Patterns* from;  // the subtask's patterns
      size_t done = 0;       // how many of from->added were passed on
    };
    struct Rule {
      std::map<std::string, int> head;
      Patterns* into;
      std::vector<Edge> edges;
    };
    std::vector<Rule> rules;
    rules.reserve(d.methods.size());
    for (const auto& m : d.methods) {
      Rule r;
      for (size_t i = 0; i < m.task.args.size(); ++i)
        if (m.task.args[i].is_variable()) r.head.emplace(folded(m.task.args[i].text), static_cast<int>(i));
      r.into = &of_[folded(m.task.name.text)];  // std::map: the address stays
      rules.push_back(std::move(r));
    }
    for (size_t k = 0; k < d.methods.size(); ++k) {
      for (const auto& s : d.methods[k].subtasks) {
        auto it = of_.find(folded(s.name.text));
        if (it != of_.end()) rules[k].edges.push_back({&s.args, &it->second});
      }
    }
    for (bool grew = true; grew;) {
      grew = false;
      for (Rule& r : rules) {
        for (Edge& e : r.edges) {
          // `into` may be `from` (recursion): what it gains now is passed on next round.
          const size_t n = e.from->added.size();
          for (; e.done < n; ++e.done) {
            Pattern p = *e.from->added[e.done];
            for (Place& place : p.places) place = renamed(place, *e.args, r.head);
            grew |= r.into->insert(std::move(p));
          }
        }
      }
    }
  }

  // May a decomposition of the task call (name args) make the atom true (`add`) or false?
  [[nodiscard]] bool may_change(const h::TaskCall& call, const h::Formula& atom, bool add) const {
    auto it = of_.find(folded(call.name.text));
    if (it == of_.end()) return false;
    const std::string predicate = folded(atom.predicate.text);
    for (const Pattern& p : it->second.set) {
      if (p.add != add || p.predicate != predicate || p.places.size() != atom.args.size()) continue;
      bool fits = true;
      for (size_t i = 0; i < p.places.size() && fits; ++i) {
        const Place& place = p.places[i];
        std::string value = place.constant;
        if (place.param >= 0) {
          const h::Name& arg = call.args[static_cast<size_t>(place.param)];
          if (arg.is_variable()) continue;  // an :htn parameter: any object
          value = folded(arg.text);
        }
        fits = value.empty() || value == folded(atom.args[i].text);
      }
      if (fits) return true;
    }
    return false;
  }

 private:
  static void effect(const h::Effect& e, const std::map<std::string, int>& params, Patterns& out) {
    if (e.kind == h::Effect::Add || e.kind == h::Effect::Delete) {
      Pattern p{e.kind == h::Effect::Add, folded(e.predicate.text), {}};
      for (const auto& a : e.args) {
        if (!a.is_variable()) {
          p.places.push_back(Place{-1, folded(a.text)});
          continue;
        }
        auto it = params.find(folded(a.text));
        p.places.push_back(Place{it == params.end() ? -1 : it->second, {}});  // quantified: anything
      }
      out.insert(std::move(p));
      return;
    }
    std::map<std::string, int> inner = params;
    for (const auto& v : e.variables) inner.erase(folded(v.name.text));  // forall shadows
    for (const auto& c : e.children) effect(c, inner, out);
  }
  // A subtask's place in terms of the method's task: the task parameter its argument is,
  // the constant it is, or anything (a method variable the task does not pass in).
  static Place renamed(const Place& place, const std::vector<h::Name>& args, const std::map<std::string, int>& head) {
    if (place.param < 0) return place;
    const h::Name& arg = args[static_cast<size_t>(place.param)];
    if (!arg.is_variable()) return Place{-1, folded(arg.text)};
    auto it = head.find(folded(arg.text));
    return Place{it == head.end() ? -1 : it->second, {}};
  }

  std::map<std::string, Patterns> of_;  // action or abstract task -> what it may change
};

void goal_literals(const h::Formula& f, std::vector<const h::Formula*>& out) {
  if (f.kind == h::Formula::Kind::And) {
    for (const auto& c : f.children) goal_literals(c, out);
  } else if (f.kind == h::Formula::Kind::Atom ||
             (f.kind == h::Formula::Kind::Not && f.children[0].kind == h::Formula::Kind::Atom)) {
    out.push_back(&f);
  }
}

}  // namespace

std::vector<std::vector<const h::Formula*>> settled_goal_literals(const h::Domain& domain, const h::Problem& problem) {
  std::vector<std::vector<const h::Formula*>> out(problem.htn.size());
  if (!problem.goal || problem.htn.empty()) return out;
  const Changes changes(domain);
  std::vector<const h::Formula*> literals;
  goal_literals(*problem.goal, literals);
  for (const h::Formula* f : literals) {
    const bool positive = f->kind == h::Formula::Kind::Atom;
    const h::Formula& atom = positive ? *f : f->children[0];
    // Settled after the last task that may change it towards the goal's value; from there
    // on it is checked again after each task that may change it away from that value
    // (after the last task, the goal check itself checks it).
    size_t from = problem.htn.size();
    while (from > 0 && !changes.may_change(problem.htn[from - 1], atom, positive)) --from;
    for (size_t k = from; k < problem.htn.size(); ++k)
      if (k == from || changes.may_change(problem.htn[k - 1], atom, !positive)) out[k].push_back(f);
  }
  return out;
}

}  // namespace sc::shop::hddl
