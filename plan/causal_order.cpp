#include "plan/causal_order.hpp"

#include <algorithm>
#include <map>

namespace sc::plan {

namespace {

struct AtomChanges {
  const TracedAtom* atom = nullptr;
  std::vector<int> steps;  // the steps that change it, ascending
};

bool matches(const TracedPattern& p, const TracedAtom& a) {
  if (p.predicate != a.predicate) return false;
  if (p.any_arity) return true;
  if (p.args.size() != a.args.size()) return false;
  for (size_t i = 0; i < a.args.size(); ++i)
    if (p.args[i] && *p.args[i] != a.args[i]) return false;
  return true;
}

std::string text_of(const TracedAtom& a) {
  std::string text = "(" + a.predicate;
  for (const auto& arg : a.args) text += " " + arg;
  return text + ")";
}

std::string key_of(const TracedAtom& a) {
  std::string key = a.predicate;
  for (const auto& arg : a.args) key += '\x1f' + arg;
  return key;
}

// Steps whose fresh symbols (in no earlier atom or action) a later action names.
std::vector<int> pinned_steps(const CausalTrace& trace) {
  std::set<std::string> known;
  for (const auto& atom : trace.initial) known.insert(atom.args.begin(), atom.args.end());
  std::map<std::string, int> created_by;
  std::set<int> pinned;
  for (size_t i = 0; i < trace.steps.size(); ++i) {
    const TracedStep& step = trace.steps[i];
    for (const auto& arg : step.action_args) {
      auto it = created_by.find(arg);
      if (it != created_by.end() && it->second != static_cast<int>(i)) pinned.insert(it->second);
      known.insert(arg);
    }
    for (const auto& atom : step.changes)
      for (const auto& arg : atom.args)
        if (known.insert(arg).second) created_by[arg] = static_cast<int>(i);
  }
  return {pinned.begin(), pinned.end()};
}

}  // namespace

CausalOrder causal_order(const CausalTrace& trace, const std::set<std::string>& bookkeeping) {
  const size_t n = trace.steps.size();
  CausalOrder out;
  std::map<std::string, AtomChanges> atoms;
  std::map<std::string, std::vector<int>> bookkeeping_steps;  // predicate -> steps changing it
  for (size_t i = 0; i < n; ++i) {
    for (const auto& atom : trace.steps[i].changes) {
      const int me = static_cast<int>(i);
      if (bookkeeping.count(atom.predicate) != 0) {
        auto& steps = bookkeeping_steps[atom.predicate];
        if (steps.empty() || steps.back() != me) steps.push_back(me);
        continue;
      }
      AtomChanges& changes = atoms[key_of(atom)];
      changes.atom = &atom;
      if (changes.steps.empty() || changes.steps.back() != me) changes.steps.push_back(me);
    }
  }
  std::map<std::string, std::vector<const AtomChanges*>> by_predicate;
  for (const auto& [key, changes] : atoms) by_predicate[changes.atom->predicate].push_back(&changes);

  std::map<std::pair<int, int>, std::string> why;  // the first reason found per edge
  auto order = [&](int from, int to, const std::string& reason) { why.try_emplace({from, to}, reason); };
  for (const auto& [key, changes] : atoms)
    for (size_t k = 1; k < changes.steps.size(); ++k) order(changes.steps[k - 1], changes.steps[k], text_of(*changes.atom));
  std::map<const AtomChanges*, int> seen_by;  // the last step that placed itself around the atom
  for (size_t j = 0; j < n; ++j) {
    const int me = static_cast<int>(j);
    for (const auto& read : trace.steps[j].reads) {
      if (bookkeeping.count(read.predicate) != 0) continue;
      auto candidates = by_predicate.find(read.predicate);
      if (candidates == by_predicate.end()) continue;  // nothing changes it: always the same
      for (const AtomChanges* changes : candidates->second) {
        if (!matches(read, *changes->atom)) continue;
        auto [it, fresh] = seen_by.try_emplace(changes, me);
        if (!fresh && it->second == me) continue;
        it->second = me;
        const auto& steps = changes->steps;
        auto after = std::upper_bound(steps.begin(), steps.end(), me);
        auto before = std::lower_bound(steps.begin(), steps.end(), me);
        if (before != steps.begin()) order(*(before - 1), me, text_of(*changes->atom));
        if (after != steps.end()) order(me, *after, text_of(*changes->atom));
      }
    }
  }
  out.pinned = pinned_steps(trace);
  for (int i : out.pinned) {
    for (const auto& [predicate, steps] : bookkeeping_steps) {
      if (!std::binary_search(steps.begin(), steps.end(), i)) continue;
      for (int k : steps)
        if (k != i) order(std::min(i, k), std::max(i, k), "counter");
    }
  }
  Edges edges;
  for (const auto& [edge, reason] : why) edges.push_back(edge);
  out.dependencies = edges.size();
  out.edges = transitive_reduction(n, edges);
  for (const auto& edge : out.edges) out.reasons.push_back(why.at(edge));
  return out;
}

}  // namespace sc::plan
