#include "translators/plan_mapping.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <tuple>

#include "lisp/printer.hpp"
#include "translators/atom_arguments.hpp"
#include "translators/shop_terms.hpp"

namespace sc::translators {

namespace {

// `name` is `prefix` followed by one or more digits.
bool numbered(std::string_view name, std::string_view prefix) {
  if (name.substr(0, prefix.size()) != prefix || name.size() == prefix.size()) return false;
  return std::all_of(name.begin() + static_cast<long>(prefix.size()), name.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; });
}

}  // namespace

bool is_translation_helper(std::string_view name) { return name == kNewObjectHelper || numbered(name, kCheckPrefix); }

bool is_translation_resource(std::string_view name) { return numbered(name, kExclusionResourcePrefix); }

namespace {

std::string upper_case(std::string name) {  // CHIMP names are read as SHOP symbols: case does not matter
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name;
}

// A task the translation adds: the helpers above and the compound !!EVERYn checks.
bool is_helper_task(std::string_view name) { return is_translation_helper(name) || numbered(name, kEveryPrefix); }

// The decomposition tree without the helper tasks and their subtrees, operator nodes cut to
// the SHOP2 operator's arguments like their actions, `index` mapping the kept actions.
// A step (name, args) of the CHIMP plan as SHOP2's: arguments the translation appended cut
// off, a specialisation to atom arguments read back as its operator's step.
struct StepNames {
  std::map<std::string, size_t> arity;
  std::map<std::string, AtomArgumentOperator> specialised;
  void map(std::string& name, std::vector<std::string>& args) const {
    auto it = arity.find(upper_case(name));
    if (it != arity.end() && args.size() > it->second) args.resize(it->second);
    auto s = specialised.find(upper_case(name));
    if (s != specialised.end()) std::tie(name, args) = shop_step(s->second, args);
  }
};

std::vector<plan::TaskNode> shop_tree(const plan::Plan& chimp_plan, const StepNames& names,
                                      const std::vector<int>& index, std::vector<plan::Action>& actions) {
  const std::vector<plan::TaskNode>& tree = chimp_plan.tree;
  std::vector<int> node_index(tree.size(), -1);
  std::vector<plan::TaskNode> out;
  // Parents come before their children in no particular order: keep a node when no
  // ancestor is a helper, numbering in the original order.
  auto kept = [&](size_t i) {
    for (int k = static_cast<int>(i); k >= 0; k = tree[static_cast<size_t>(k)].parent)
      if (is_helper_task(upper_case(tree[static_cast<size_t>(k)].name))) return false;
    return true;
  };
  for (size_t i = 0; i < tree.size(); ++i) {
    if (!kept(i)) continue;
    node_index[i] = static_cast<int>(out.size());
    plan::TaskNode n = tree[i];
    names.map(n.name, n.args);
    n.action = n.action >= 0 ? index[static_cast<size_t>(n.action)] : -1;
    out.push_back(std::move(n));
  }
  for (plan::TaskNode& n : out) {
    n.parent = n.parent >= 0 ? node_index[static_cast<size_t>(n.parent)] : -1;
    std::vector<int> children;
    for (int c : n.children)
      if (node_index[static_cast<size_t>(c)] >= 0) children.push_back(node_index[static_cast<size_t>(c)]);
    n.children = std::move(children);
  }
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i].action >= 0) actions[static_cast<size_t>(out[i].action)].task = static_cast<int>(i);
  return out;
}

}  // namespace

plan::Plan to_shop_plan(const plan::Plan& chimp_plan, const shop::Domain& domain) {
  StepNames names;
  for (const shop::Operator& op : domain.operators) names.arity[predicate_text(op.head)] = lisp::length(op.head) - 1;
  for (AtomArgumentOperator& s : with_atom_arguments_spread(domain, nullptr).specialised) {
    names.arity[s.name] = s.arity();
    names.specialised.emplace(s.name, std::move(s));
  }
  plan::Plan out = chimp_plan;
  out.actions.clear();
  out.timelines.clear();
  std::vector<int> index(chimp_plan.actions.size(), -1);
  for (size_t i = 0; i < chimp_plan.actions.size(); ++i) {
    plan::Action a = chimp_plan.actions[i];
    if (is_translation_helper(a.name)) continue;
    names.map(a.name, a.args);
    // The model's resources stay (the comparison draws them as lanes); the exclusions do not.
    std::erase_if(a.resources, [](const std::string& r) { return is_translation_resource(r); });
    a.task = -1;
    index[i] = static_cast<int>(out.actions.size());
    out.actions.push_back(std::move(a));
  }
  // The tree guides the decomposition check's choices (docs/validate.md, "The plan's tree as
  // a hint"); its helper tasks are not SHOP2's.
  out.tree = shop_tree(chimp_plan, names, index, out.actions);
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
