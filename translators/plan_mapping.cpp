#include "translators/plan_mapping.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "lisp/printer.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

bool is_translation_helper(std::string_view name) {
  if (name == kNewObjectHelper) return true;
  if (name.substr(0, kCheckPrefix.size()) != kCheckPrefix || name.size() == kCheckPrefix.size()) return false;
  return std::all_of(name.begin() + static_cast<long>(kCheckPrefix.size()), name.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

plan::Plan to_shop_plan(const plan::Plan& chimp_plan, const shop::Domain& domain) {
  std::map<std::string, size_t> arity;
  for (const shop::Operator& op : domain.operators) arity[predicate_text(op.head)] = lisp::length(op.head) - 1;
  plan::Plan out = chimp_plan;
  out.actions.clear();
  out.tree.clear();  // the tree names helper tasks; the actions are what SHOP2 checks
  out.timelines.clear();
  std::vector<int> index(chimp_plan.actions.size(), -1);
  for (size_t i = 0; i < chimp_plan.actions.size(); ++i) {
    plan::Action a = chimp_plan.actions[i];
    if (is_translation_helper(a.name)) continue;
    std::string upper = a.name;  // CHIMP names are read as SHOP symbols: case does not matter
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    auto it = arity.find(upper);
    if (it != arity.end() && a.args.size() > it->second) a.args.resize(it->second);
    a.task = -1;
    index[i] = static_cast<int>(out.actions.size());
    out.actions.push_back(std::move(a));
  }
  // Precedences through removed helpers are bridged: a -> helper -> b gives a -> b.
  std::map<int, std::vector<int>> succ;
  for (auto [a, b] : chimp_plan.precedences) succ[a].push_back(b);
  std::set<std::pair<int, int>> edges;
  for (size_t i = 0; i < index.size(); ++i) {
    if (index[i] < 0) continue;
    std::vector<int> stack = succ[static_cast<int>(i)];
    std::set<int> seen;
    while (!stack.empty()) {
      int b = stack.back();
      stack.pop_back();
      if (!seen.insert(b).second) continue;
      if (index[b] >= 0) edges.insert({index[i], index[b]});
      else for (int c : succ[b]) stack.push_back(c);
    }
  }
  out.precedences.assign(edges.begin(), edges.end());
  return out;
}

}  // namespace sc::translators
